// For the plugin-API and console tests: an undoable command that moves the
// scene time, so that what ran (and what undo restored) can be read off the
// host. A test's command derives from it, declares its syntax and computes
// the new time in DoIt; undo restores the time it saw, not a recomputed
// one, so that undo is exact in floating point.
#pragma once

#include "keyanim/plugin/api/command.h"
#include "keyanim/plugin/api/host.h"

namespace keyanim::testing {

class MoveTimeCommand : public plugin::Command {
 public:
  Status RedoIt(plugin::Host& host) override {
    host.SetCurrentTime(next_);
    return Status::Ok();
  }
  Status UndoIt(plugin::Host& host) override {
    host.SetCurrentTime(previous_);
    return Status::Ok();
  }
  bool IsUndoable() const override { return true; }

 protected:
  // DoIt's work: remember the time now, go to `next`.
  Status MoveTo(plugin::Host& host, double next) {
    previous_ = host.CurrentTime();
    next_ = next;
    return RedoIt(host);
  }

 private:
  double previous_ = 0, next_ = 0;
};

}  // namespace keyanim::testing
