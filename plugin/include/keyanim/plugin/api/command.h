// A command in the shape of Maya's MPxCommand. The registry creates one
// instance per invocation; DoIt() reads the parsed arguments, records what
// UndoIt() will need, and (for commands that change the scene) calls RedoIt()
// to do the change. Errors come back as a Status whose message the host shows;
// a command never throws and never leaves the scene half-changed.
#pragma once

#include <memory>
#include <string>

#include "keyanim/base/status.h"
#include "keyanim/plugin/api/arg_database.h"
#include "keyanim/plugin/api/syntax.h"

namespace keyanim::plugin {

class Host;

class Command {
 public:
  virtual ~Command() = default;
  virtual Status DoIt(const ArgDatabase& args, Host& host) = 0;
  // Repeats the change DoIt() made, from the state DoIt() recorded.
  virtual Status RedoIt(Host& /*host*/) { return Status::Ok(); }
  // Restores the scene to what it was before DoIt()/RedoIt(). Only called
  // when IsUndoable(), and only after a successful DoIt()/RedoIt().
  virtual Status UndoIt(Host& /*host*/) {
    return FailedPrecondition("this command cannot be undone");
  }
  // True for commands that change the scene (rig, keyframes, nodes, time).
  virtual bool IsUndoable() const { return false; }

  // What the command returns to its caller (MPxCommand::setResult): printed
  // by the batch host, shown by the viewer console. May be empty.
  const std::string& result() const { return result_; }

 protected:
  void SetResult(std::string text) { result_ = std::move(text); }
  void AppendResult(const std::string& line) { result_ += line + "\n"; }

 private:
  std::string result_;
};

using CommandCreator = std::unique_ptr<Command> (*)();
using SyntaxCreator = Syntax (*)();

// The CommandCreator of a default-constructible command type C:
// `entry.create = &CreateCommand<MyCommand>;`.
template <class C>
std::unique_ptr<Command> CreateCommand() {
  return std::make_unique<C>();
}

}  // namespace keyanim::plugin
