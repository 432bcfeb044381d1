// Readers for the test data's ground truth: the rigs' `<anim>.gt.csv` (every
// frame's local joint transforms) and the clips' `clip.json` frame map (video
// frame i was rendered from animation frame records[i].anim_frame).
// Formats: ../shared/data/rigs/README.md and ../shared/data/README.md.
#pragma once

#include <string>
#include <vector>

#include "keyanim/anim/clip.h"
#include "keyanim/base/status.h"
#include "keyanim/rig/skeleton.h"

namespace keyanim {

// An animation keyed by joint names, from a file that is not the rig itself.
struct NamedClip {
  std::string source_path;
  std::vector<std::string> joint_names;  // clip.frames[f][j] is joint_names[j]
  std::vector<int> parent_indices;       // as the file gives them (-1 = root)
  Clip clip;
};

// Reads `<anim>.gt.csv` (header frame,time_s,joint_index,joint,parent_index,
// qx,qy,qz,qw,euler_x_deg,euler_y_deg,euler_z_deg,tx,ty,tz). Rotations come
// from the quaternion columns; scale is 1. Frames must be 0..N-1 with every
// joint once per frame. DataLoss names the file and line on a malformed row.
Result<NamedClip> ReadGroundTruthCsv(const std::string& path);

// Reorders a named clip onto `skeleton` by joint name. Every skeleton joint
// must be in the clip and every clip joint in the skeleton; otherwise
// InvalidArgument "<clip file>: joint 'x' of the rig <rig_name> is missing
// (and N more)". has_translation is set where a translation differs from the
// rest by more than 1e-9.
Result<Clip> MatchClipToSkeleton(const NamedClip& named, const Skeleton& skeleton,
                                 const std::string& rig_name);

// The named clip of a rig's own clip (for matching a rig file's animation
// onto another rig with the same joint names).
NamedClip NameClip(const Clip& clip, const Skeleton& skeleton, const std::string& source);

// clip.json of a test clip.
struct FrameMap {
  std::string source_path;
  std::string source_glb;       // the rig file the clip was rendered from
  std::string animation;        // its animation name
  std::vector<int> anim_frame;  // per video frame
  int num_frames() const { return static_cast<int>(anim_frame.size()); }
};

// Reads clip.json's records[i].anim_frame (and source_glb, animation).
// DataLoss on malformed JSON or a record without a non-negative anim_frame.
Result<FrameMap> ReadFrameMap(const std::string& path);

// Picks the frames of `clip` that video frames 0..n-1 show: frame map entry
// i when a map is given (map may be null: identity). OutOfRange-style
// InvalidArgument when a mapped frame is beyond the clip's frames.
Result<Clip> ResampleByFrameMap(const Clip& clip, const FrameMap* map, int num_video_frames,
                                const std::string& clip_source);

}  // namespace keyanim
