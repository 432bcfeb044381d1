// The cameras of the test clips (../shared/data/README.md, "clip.json"):
// Blender's Z-up camera per video frame, turned into keyanim cameras.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/render/silhouette_renderer.h"

namespace keyanim {

struct ClipCameraRecord {
  int index = 0;       // video frame
  int anim_frame = 0;  // frame of the clip's animation rendered in that video frame
  // The rig's offset in world space (= glTF axes = keyanim model space for the glb rigs).
  Eigen::Vector3d root_offset = Eigen::Vector3d::Zero();
  PinholeCamera camera;  // world = keyanim model space, before root_offset
};

struct ClipCameras {
  std::string path;        // the clip.json read
  std::string source_glb;  // e.g. "horse_breed.glb"
  std::string animation;   // e.g. "gallop"
  double fps = 30.0;
  int width = 0, height = 0;
  std::vector<ClipCameraRecord> records;  // one per video frame, by index
};

// Blender camera (position and XYZ Euler rotation, Z-up world, camera looking
// along its -Z) to a keyanim camera (Y-up world): (x, y, z)_blender = (x, -z, y)_keyanim.
Eigen::Isometry3d CameraFromBlender(const Eigen::Vector3d& position_blender,
                                    const Eigen::Vector3d& euler_xyz_rad_blender);

// Reads a clip.json. Errors (one line, naming the file): missing or unreadable
// file, not JSON, a missing field, non-pinhole camera, non-finite values.
Result<ClipCameras> ReadClipCameras(const std::string& path);

}  // namespace keyanim
