// `keyanim view`: the GLFW + Dear ImGui viewer, and its headless screenshot mode.
#pragma once

#include <string>
#include <vector>

#include "keyanim/base/status.h"

namespace keyanim {

namespace plugin {
class Registry;
}

struct ViewerOptions {
  // A rig (.glb/.gltf/.fbx/.dae) with its animations, or a 10-parameter
  // animation OUT.params.json of `keyanim predict` / `keyanim run`
  // (anim/ten_parameters.h), evaluated live on `rig`: the panel's sliders
  // edit the current frame's ten parameters (the file is never written).
  // For a params file, the video and the silhouettes default to the run
  // folder's: silhouettes.json's "source" and DIR/silhouettes/.
  // May be empty: the scene is then `rig`, or whatever the startup commands
  // load (kaLoadRig), or empty until the console loads a rig.
  std::string file;
  std::string rig;        // the rig for a params file (default: the file's "rig", as
                          // given or relative to the params file's folder)
  std::string animation;  // initial animation (default: the first)
  std::string video;      // optional clip shown in the inset, frame-synced
  // Optional, frame-synced: the folder of `keyanim silhouettes VIDEO --out
  // DIR` (its silhouettes/, and its video unless `video` is given), or any
  // folder of silhouette/mask images.
  std::string silhouettes;
  // Overlay each frame's mask (DIR/masks/, the full-frame masks of
  // `keyanim silhouettes`) and its confidence on the video inset; DIR is
  // `silhouettes`, or the params file's run folder. Also the M key and the
  // console's `masks [on|off]`.
  bool mask_overlay = false;
  std::string mode = "skinned";  // skinned | pieces | ellipsoids | skeleton
  // Headless: render frame `frame` to this PNG and exit (EGL, no window)...
  std::string screenshot;
  int frame = 0;
  std::string size = "1280x720";
  // ... or, with screenshot_window, through a real GLFW window (tests under Xvfb).
  bool screenshot_window = false;
  int exit_after_frames = 0;  // > 0: close the window after that many frames (tests)
  // Draw the panel and the console into a --screenshot-window screenshot too.
  bool ui = false;

  // The viewer is a host of the plugin API (plugin/api/host.h): its console
  // runs any command of `registry` (not owned; null: no commands) on the
  // viewer's scene, with undo/redo of the commands that change it.
  const plugin::Registry* registry = nullptr;
  // Run in the viewer's host, in this order, after the scene is loaded and
  // before the first frame: each `exec` line, then the `script` file (the
  // syntax of `keyanim script`). The first error stops the viewer with it.
  std::vector<std::string> exec;
  std::string script;
  bool quiet = false;  // else the startup commands' output is also printed on stdout
};

// Key-frame markers on the timeline: the params file's key frames, else
// keys.json ("keyanim.keys") in the file's folder.
//
// Playback evaluates the scene's keyModel node at the current time when the
// scene has one (its `time` input -> `rotations`, `pelvisTranslation`), else
// the scene's animation, else the params file, else the rig's clips.
//
// Errors (one line): a startup command's error (exec: "<command>: ...",
// script: "FILE:LINE: ..."), the file is missing or not a rig (or not a params file,
// or its rig is not found: pass --rig), no display / no GL 3.3,
// an unreadable video or silhouette folder, a bad size or mode; with
// mask_overlay: no video, no silhouettes folder, its masks/ missing
// ("DIR/masks: no masks folder ..."), or masks that do not match the video.
Status RunViewer(const ViewerOptions& options);

}  // namespace keyanim
