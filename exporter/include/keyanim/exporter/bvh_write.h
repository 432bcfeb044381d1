// Writing an animation as BVH (Biovision Hierarchy), by hand: the format is
// a few lines of text, and Assimp's exporters do not write it.
//
// File layout (docs/formats.md "BVH"):
//  * HIERARCHY: one ROOT per root joint of the skeleton (keyanim model space,
//    +Y up, rig units), JOINT per joint nested as the skeleton, in index order;
//    OFFSET = the joint's rest local translation; each leaf joint ends with an
//    "End Site" of offset a quarter of the leaf's own OFFSET (0, 0.1, 0 rig
//    units when that is zero), which only gives importers a bone length.
//  * CHANNELS: 6 (Xposition Yposition Zposition + 3 rotations) for root joints
//    and joints with Clip::has_translation set (a clip without flags: whose
//    translation leaves the rest by more than 1e-5); 3 rotations for the others.
//  * Position channels hold the joint's FULL local translation (they replace
//    OFFSET, as Blender's and Assimp's importers read them).
//  * Rotation channels: the joint's full local rotation (BVH frames carry no
//    rest rotation) as Euler degrees in the channel order, R = R_first R_second
//    R_third for column vectors: ZXY ("Zrotation Xrotation Yrotation", the
//    usual BVH order) by default, or ZYX (R = Rz Ry Rx, the rigs' gt.csv XYZ
//    Euler convention). Angles are unwrapped over time (continuous).
//  * MOTION: Frames = the clip's frames, Frame Time = 1 / fps.
#pragma once

#include <string>

#include "keyanim/anim/clip.h"
#include "keyanim/base/status.h"
#include "keyanim/rig/skeleton.h"

namespace keyanim {

enum class BvhRotationOrder { kZXY, kZYX };

struct BvhWriteOptions {
  BvhRotationOrder order = BvhRotationOrder::kZXY;
  int precision = 6;  // significant digits of every number
};

// The BVH text for `clip` on `skeleton`. InvalidArgument when the clip does
// not validate against the skeleton.
Result<std::string> BvhText(const Skeleton& skeleton, const Clip& clip,
                            const BvhWriteOptions& options = {});

// Writes BvhText atomically to `path` (nothing left there on error).
Status WriteBvh(const std::string& path, const Skeleton& skeleton, const Clip& clip,
                const BvhWriteOptions& options = {});

}  // namespace keyanim
