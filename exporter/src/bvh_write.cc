#include "keyanim/exporter/bvh_write.h"

#include <Eigen/Geometry>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "keyanim/base/file_util.h"

namespace keyanim {

namespace {

constexpr double kDeg = 180.0 / M_PI;

// Axis indices of the three rotation channels, first to last.
Eigen::Vector3i Axes(BvhRotationOrder order) {
  return order == BvhRotationOrder::kZXY ? Eigen::Vector3i(2, 0, 1) : Eigen::Vector3i(2, 1, 0);
}

double NearestWrap(double a, double ref) { return a + 360.0 * std::round((ref - a) / 360.0); }

// Euler angles (degrees) with R = R_a0 R_a1 R_a2, the one of the two
// equivalent solutions (each shifted by multiples of 360) nearest `previous`,
// so curves stay continuous for importers that interpolate between frames.
Eigen::Vector3d ContinuousEuler(const Eigen::Quaterniond& q, const Eigen::Vector3i& ax,
                                const Eigen::Vector3d& previous) {
  const Eigen::Vector3d e =
      q.normalized().toRotationMatrix().eulerAngles(ax[0], ax[1], ax[2]) * kDeg;
  // For a non-repeating axis triple, (a0 + 180, 180 - a1, a2 + 180) is the other
  // solution when the three axes are an even permutation, (.., -180 - a1, ..)
  // otherwise; both are tried, and the checked one kept.
  Eigen::Vector3d best = e;
  double best_d = 1e300;
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  for (const Eigen::Vector3d& c : {e, Eigen::Vector3d(e[0] + 180, 180 - e[1], e[2] + 180),
                                   Eigen::Vector3d(e[0] + 180, -180 - e[1], e[2] + 180)}) {
    Eigen::Vector3d w;
    for (int i = 0; i < 3; ++i) w[i] = NearestWrap(c[i], previous[i]);
    const Eigen::Matrix3d rc = (Eigen::AngleAxisd(w[0] / kDeg, Eigen::Vector3d::Unit(ax[0])) *
                                Eigen::AngleAxisd(w[1] / kDeg, Eigen::Vector3d::Unit(ax[1])) *
                                Eigen::AngleAxisd(w[2] / kDeg, Eigen::Vector3d::Unit(ax[2])))
                                   .toRotationMatrix();
    if ((rc - r).norm() > 1e-6) continue;
    const double d = (w - previous).squaredNorm();
    if (d < best_d) best_d = d, best = w;
  }
  return best;
}

struct Writer {
  const Skeleton& skeleton;
  const std::vector<bool>& with_position;
  const BvhWriteOptions& options;
  std::ostringstream out;
  std::vector<int> order;  // joints in the file's channel order

  void Vec(const Eigen::Vector3d& v) { out << v.x() << ' ' << v.y() << ' ' << v.z(); }

  void Joint(int j, int depth) {
    const std::string pad(2 * depth, ' ');
    out << pad << (skeleton.parents[j] < 0 ? "ROOT " : "JOINT ") << skeleton.names[j] << "\n"
        << pad << "{\n"
        << pad << "  OFFSET ";
    Vec(skeleton.rest_local[j].translation);
    const char* rot = options.order == BvhRotationOrder::kZXY ? "Zrotation Xrotation Yrotation"
                                                              : "Zrotation Yrotation Xrotation";
    out << "\n"
        << pad << "  CHANNELS "
        << (with_position[j] ? std::string("6 Xposition Yposition Zposition ") : "3 ") << rot
        << "\n";
    order.push_back(j);
    const std::vector<int> children = skeleton.Children(j);
    for (int c : children) Joint(c, depth + 1);
    if (children.empty()) {
      Eigen::Vector3d end = 0.25 * skeleton.rest_local[j].translation;
      if (end.norm() < 1e-9) end = Eigen::Vector3d(0, 0.1, 0);
      out << pad << "  End Site\n" << pad << "  {\n" << pad << "    OFFSET ";
      Vec(end);
      out << "\n" << pad << "  }\n";
    }
    out << pad << "}\n";
  }
};

}  // namespace

Result<std::string> BvhText(const Skeleton& skeleton, const Clip& clip,
                            const BvhWriteOptions& options) {
  KEYANIM_RETURN_IF_ERROR(skeleton.Validate());
  KEYANIM_RETURN_IF_ERROR(clip.Validate(skeleton.num_joints()));
  const int nj = skeleton.num_joints();
  std::vector<bool> with_position(nj, false);
  for (int j = 0; j < nj; ++j) {
    with_position[j] = skeleton.parents[j] < 0;
    if (!clip.has_translation.empty()) {
      with_position[j] = with_position[j] || clip.has_translation[j];
      continue;
    }
    // No channel flags: a translation off the rest by more than float noise.
    for (int f = 0; f < clip.num_frames() && !with_position[j]; ++f)
      with_position[j] =
          (clip.frames[f][j].translation - skeleton.rest_local[j].translation).norm() > 1e-5;
  }
  Writer w{skeleton, with_position, options, {}, {}};
  w.out << std::setprecision(options.precision) << "HIERARCHY\n";
  for (int r : skeleton.Roots()) w.Joint(r, 0);
  w.out << "MOTION\nFrames: " << clip.num_frames() << "\nFrame Time: " << 1.0 / clip.fps << "\n";
  const Eigen::Vector3i ax = Axes(options.order);
  std::vector<Eigen::Vector3d> previous(nj, Eigen::Vector3d::Zero());
  for (int f = 0; f < clip.num_frames(); ++f) {
    bool first = true;
    for (int j : w.order) {
      const Transform& t = clip.frames[f][j];
      if (!first) w.out << ' ';
      first = false;
      if (with_position[j]) {
        w.Vec(t.translation);
        w.out << ' ';
      }
      previous[j] = ContinuousEuler(t.rotation, ax, previous[j]);
      w.Vec(previous[j]);
    }
    w.out << "\n";
  }
  return w.out.str();
}

Status WriteBvh(const std::string& path, const Skeleton& skeleton, const Clip& clip,
                const BvhWriteOptions& options) {
  Result<std::string> text = BvhText(skeleton, clip, options);
  if (!text.ok()) return text.status().WithContext(BaseName(path));
  return WriteFileAtomic(path, *text);
}

}  // namespace keyanim
