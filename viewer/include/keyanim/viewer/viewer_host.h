// The viewer as a host of the plugin API: the in-memory scene of SceneHost
// (host.h), with its messages going to the viewer's console scrollback and a
// counter the viewer reads to know when the rig was replaced.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "keyanim/plugin/api/host.h"

namespace keyanim::viewer {

class ViewerHost : public plugin::SceneHost {
 public:
  using MessageSink = std::function<void(plugin::MessageLevel, const std::string&)>;
  explicit ViewerHost(const plugin::Registry* registry) : SceneHost(registry) {}

  // Every message goes to `sink` (the console); without one, SceneHost keeps it.
  void SetMessageSink(MessageSink sink) { sink_ = std::move(sink); }
  void Message(plugin::MessageLevel level, const std::string& text) override;

  std::unique_ptr<Rig> SwapRig(std::unique_ptr<Rig> rig) override;
  // Incremented by every SwapRig: the viewer rebuilds its GPU buffers when
  // it changes (a rig pointer alone could be reused by a new allocation).
  uint64_t rig_version() const { return rig_version_; }

 private:
  MessageSink sink_;
  uint64_t rig_version_ = 0;
};

}  // namespace keyanim::viewer
