// Shared helpers of the import tests: the rigs' ground truth (<anim>.gt.csv,
// <animal>.json) and world-position comparisons between two imports.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "keyanim/rig/rig.h"

namespace keyanim::testing {

// The six rigs of ../shared/data/rigs, and the five with FBX / COLLADA exports.
const std::vector<std::string>& RigAnimals();
const std::vector<std::string>& ExportedAnimals();

// One row per (frame, joint) of a ground-truth CSV.
struct GroundTruthRow {
  int frame = 0;
  int joint_index = 0;
  std::string joint;
  int parent_index = -1;
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};
// Reads rigs/<animal>/<anim>.gt.csv; empty on failure (the test then fails).
std::vector<GroundTruthRow> ReadGroundTruth(const std::string& path);

// Angle between two rotations in degrees, sign-insensitive, accurate near 0
// (2 atan2(|v|, |w|) of a^-1 b; acos(|dot|) bottoms out at ~2e-6 deg in double).
double PreciseAngleDeg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

nlohmann::json ReadJson(const std::string& path);
std::vector<char> ReadBytes(const std::string& path);
void WriteBytes(const std::string& path, const std::vector<char>& bytes);

// Largest distance between joints of the same name (world positions at each
// frame of the two clips), divided by `size`; -1 when the clips' frame counts
// differ. Joints missing from `b` are skipped (callers check the joint sets).
double MaxWorldPositionError(const Rig& a, const Clip& clip_a, const Rig& b, const Clip& clip_b,
                             double size);

}  // namespace keyanim::testing
