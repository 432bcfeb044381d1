// `keyanim view`: the GLFW + Dear ImGui viewer, and its headless screenshot mode.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/base/transform.h"

namespace keyanim {

struct Rig;

// The study's 10-parameter rig (fig. 5.13): a pose from the pelvis's 6 DOF
// (x, y, z in rig units, model space; XYZ Euler degrees) and 4 key weights,
// evaluated through core's key model. Local transforms, one per joint.
using TenParameterPose = std::function<std::vector<Transform>(
    const Eigen::Matrix<double, 1, 6>& pelvis, const Eigen::Vector4d& weights)>;

struct ViewerOptions {
  std::string file;              // a rig (.glb/.gltf/.fbx/.dae) with its animations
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

// Errors (one line): the file is missing or not a rig, no display / no GL 3.3,
// an unreadable video or silhouette folder, a bad size or mode.
Status RunViewer(const ViewerOptions& options);

}  // namespace keyanim
