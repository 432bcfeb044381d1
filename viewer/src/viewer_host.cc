#include "keyanim/viewer/viewer_host.h"

namespace keyanim::viewer {

void ViewerHost::Message(plugin::MessageLevel level, const std::string& text) {
  if (sink_) {
    sink_(level, text);
  } else {
    SceneHost::Message(level, text);
  }
}

std::unique_ptr<Rig> ViewerHost::SwapRig(std::unique_ptr<Rig> rig) {
  ++rig_version_;
  return SceneHost::SwapRig(std::move(rig));
}

}  // namespace keyanim::viewer
