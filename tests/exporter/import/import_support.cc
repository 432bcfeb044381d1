#include "import_support.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

namespace keyanim::testing {

const std::vector<std::string>& RigAnimals() {
  static const std::vector<std::string> kAnimals = {"horse", "horse_breed", "fox",
                                                    "deer",  "feline",      "wolf"};
  return kAnimals;
}

const std::vector<std::string>& ExportedAnimals() {
  static const std::vector<std::string> kAnimals = {"horse_breed", "fox", "deer", "feline", "wolf"};
  return kAnimals;
}

std::vector<GroundTruthRow> ReadGroundTruth(const std::string& path) {
  std::vector<GroundTruthRow> rows;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return rows;  // header
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    if (f.size() != 15) return {};
    GroundTruthRow r;
    r.frame = std::stoi(f[0]);
    r.joint_index = std::stoi(f[2]);
    r.joint = f[3];
    r.parent_index = std::stoi(f[4]);
    r.rotation =
        Eigen::Quaterniond(std::stod(f[8]), std::stod(f[5]), std::stod(f[6]), std::stod(f[7]));
    r.translation = Eigen::Vector3d(std::stod(f[12]), std::stod(f[13]), std::stod(f[14]));
    rows.push_back(r);
  }
  return rows;
}

double PreciseAngleDeg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond d = a.normalized().conjugate() * b.normalized();
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w())) * 180.0 / M_PI;
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in, nullptr, false);
}

std::vector<char> ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void WriteBytes(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

double MaxWorldPositionError(const Rig& a, const Clip& clip_a, const Rig& b, const Clip& clip_b,
                             double size) {
  if (clip_a.num_frames() != clip_b.num_frames()) return -1.0;
  double worst = 0.0;
  for (int f = 0; f < clip_a.num_frames(); ++f) {
    const auto ma = a.skeleton.ModelMatrices(clip_a.frames[f]);
    const auto mb = b.skeleton.ModelMatrices(clip_b.frames[f]);
    for (int j = 0; j < a.skeleton.num_joints(); ++j) {
      const int k = b.skeleton.Find(a.skeleton.names[j]);
      if (k < 0) continue;
      const double d = (ma[j].topRightCorner<3, 1>() - mb[k].topRightCorner<3, 1>()).norm();
      worst = std::max(worst, d / size);
    }
  }
  return worst;
}

}  // namespace keyanim::testing
