// An animation clip sampled once per frame as local joint transforms.
#pragma once

#include <string>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/base/transform.h"

namespace keyanim {

struct Skeleton;

struct Clip {
  std::string name;
  double fps = 30.0;
  // frames[f][j]: local transform of joint j at frame f (time f / fps), in the
  // same frame as Skeleton::rest_local. Joints without a channel hold their rest.
  std::vector<std::vector<Transform>> frames;
  // Joints that carry a translation channel in the source (slide against parent).
  std::vector<bool> has_translation;

  int num_frames() const { return static_cast<int>(frames.size()); }
  double duration_s() const { return num_frames() / fps; }

  // fps > 0, at least one frame, one transform per joint per frame, finite.
  Status Validate(int num_joints) const;
};

// Rotation of joint j at frame f relative to its rest rotation, the quantity
// Maya shows as `rotate` after `jointOrient`: local = rest * relative, so
// relative = rest^-1 * local.
Eigen::Quaterniond RestRelativeRotation(const Skeleton& skeleton, const Clip& clip, int frame,
                                        int joint);
// Inverse of RestRelativeRotation: the local rotation for a rest-relative one.
Eigen::Quaterniond LocalFromRestRelative(const Skeleton& skeleton, int joint,
                                         const Eigen::Quaterniond& relative);

}  // namespace keyanim
