// `keyanim view`: the GLFW + Dear ImGui viewer, and its headless screenshot mode.
#pragma once

#include <string>

#include "keyanim/base/status.h"

namespace keyanim {

struct ViewerOptions {
  // A rig (.glb/.gltf/.fbx/.dae) with its animations, or a 10-parameter
  // animation OUT.params.json of `keyanim predict` / `keyanim run`
  // (anim/ten_parameters.h), evaluated live on `rig`: the panel's sliders
  // edit the current frame's ten parameters (the file is never written).
  // For a params file, the video and the silhouettes default to the run
  // folder's: silhouettes.json's "source" and DIR/silhouettes/.
  std::string file;
  std::string rig;               // the rig for a params file (default: the file's "rig", as
                                 // given or relative to the params file's folder)
  std::string animation;         // initial animation (default: the first)
  std::string video;             // optional clip shown in the inset, frame-synced
  std::string silhouettes;       // optional folder of silhouette/mask images, frame-synced
  std::string mode = "skinned";  // skinned | pieces | ellipsoids | skeleton
  // Headless: render frame `frame` to this PNG and exit (EGL, no window)...
  std::string screenshot;
  int frame = 0;
  std::string size = "1280x720";
  // ... or, with screenshot_window, through a real GLFW window (tests under Xvfb).
  bool screenshot_window = false;
  int exit_after_frames = 0;  // > 0: close the window after that many frames (tests)
};

// Key-frame markers on the timeline: the params file's key frames, else
// keys.json ("keyanim.keys") in the file's folder.
//
// Errors (one line): the file is missing or not a rig (or not a params file,
// or its rig is not found: pass --rig), no display / no GL 3.3,
// an unreadable video or silhouette folder, a bad size or mode.
Status RunViewer(const ViewerOptions& options);

}  // namespace keyanim
