// A small hand-built rig for unit tests that must not depend on ../shared/data:
// a 6-joint creature (root, body, neck, head, tail, tail_tip) with a tube skin
// around body -> neck -> head and blended weights, plus two short clips.
// Joints `root` and `tail_tip` weigh no vertex.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "keyanim/rig/rig.h"

namespace keyanim::testing {

inline Eigen::Quaterniond AxisAngleDeg(double deg, const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(deg * M_PI / 180.0, axis.normalized()));
}

inline Skeleton SyntheticSkeleton() {
  Skeleton s;
  s.names = {"root", "body", "neck", "head", "tail", "tail_tip"};
  s.parents = {-1, 0, 1, 2, 1, 4};
  s.rest_local.resize(6);
  s.rest_local[1].translation = {0.0, 1.0, 0.0};
  s.rest_local[1].rotation = AxisAngleDeg(30, Eigen::Vector3d::UnitY());
  s.rest_local[2].translation = {0.0, 0.2, 1.0};
  s.rest_local[2].rotation = AxisAngleDeg(-20, Eigen::Vector3d::UnitX());
  s.rest_local[3].translation = {0.0, 0.0, 0.6};
  s.rest_local[3].rotation = AxisAngleDeg(15, Eigen::Vector3d(1, 1, 0));
  s.rest_local[4].translation = {0.0, 0.0, -0.8};
  s.rest_local[5].translation = {0.0, -0.1, -0.5};
  return s;
}

// Tube of `rings` x `sides` vertices following the body -> neck -> head
// chain (beyond the head by a quarter of the last bone), closed quads split
// into triangles. Weights: Gaussian falloff of the distance to the joints
// body, neck, head and tail, normalised.
inline SkinnedMesh SyntheticTube(const Skeleton& s, int rings = 12, int sides = 8) {
  const std::vector<Eigen::Matrix4d> model = s.RestModelMatrices();
  const std::vector<int> chain = {1, 2, 3};
  std::vector<Eigen::Vector3d> centres;
  for (int j : chain) centres.push_back(model[j].topRightCorner<3, 1>());
  centres.push_back(centres[2] + 0.25 * (centres[2] - centres[1]));
  SkinnedMesh mesh;
  mesh.name = "tube";
  mesh.positions.resize(rings * sides, 3);
  mesh.uvs.resize(rings * sides, 2);
  for (int r = 0; r < rings; ++r) {
    const double t = 3.0 * r / (rings - 1);  // position along the 3 segments
    const int seg = std::min(2, static_cast<int>(t));
    const Eigen::Vector3d a = centres[seg], b = centres[seg + 1];
    const Eigen::Vector3d c = a + (t - seg) * (b - a);
    const Eigen::Vector3d dir = (b - a).normalized();
    const Eigen::Vector3d u = dir.cross(Eigen::Vector3d::UnitY()).normalized();
    const Eigen::Vector3d w = dir.cross(u);
    for (int k = 0; k < sides; ++k) {
      const double phi = 2.0 * M_PI * k / sides;
      const double radius = 0.3 - 0.05 * t;
      mesh.positions.row(r * sides + k) =
          (c + radius * (std::cos(phi) * u + std::sin(phi) * w)).transpose();
      mesh.uvs.row(r * sides + k) << static_cast<double>(k) / sides,
          static_cast<double>(r) / (rings - 1);
    }
  }
  std::vector<Eigen::Vector3i> tris;
  for (int r = 0; r + 1 < rings; ++r)
    for (int k = 0; k < sides; ++k) {
      const int a = r * sides + k, b = r * sides + (k + 1) % sides;
      const int c = (r + 1) * sides + k, d = (r + 1) * sides + (k + 1) % sides;
      tris.push_back({a, b, c});  // counter-clockwise seen from outside
      tris.push_back({b, d, c});
    }
  mesh.triangles.resize(static_cast<int>(tris.size()), 3);
  for (int f = 0; f < static_cast<int>(tris.size()); ++f)
    mesh.triangles.row(f) = tris[f].transpose();
  const std::vector<int> weighted = {1, 2, 3, 4};
  mesh.influences.resize(mesh.num_vertices());
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    std::vector<SkinInfluence> in;
    double sum = 0.0;
    for (int j : weighted) {
      const double d = (mesh.positions.row(v).transpose() - model[j].topRightCorner<3, 1>()).norm();
      const double wgt = std::exp(-d * d / 0.15);
      if (wgt > 1e-3) in.push_back({j, wgt}), sum += wgt;
    }
    for (auto& i : in) i.weight /= sum;
    std::sort(in.begin(), in.end(), [](const SkinInfluence& x, const SkinInfluence& y) {
      return x.weight != y.weight ? x.weight > y.weight : x.joint < y.joint;
    });
    mesh.influences[v] = in;
  }
  mesh.inverse_bind.resize(s.num_joints());
  for (int j = 0; j < s.num_joints(); ++j) mesh.inverse_bind[j] = model[j].inverse();
  return mesh;
}

// `frames` frames at `fps`: body bobs (translation channel) and turns, neck and
// head swing, tail wags; every other joint holds its rest.
inline Clip SyntheticClip(const Skeleton& s, const std::string& name, int frames, double fps,
                          double amplitude_deg) {
  Clip clip;
  clip.name = name;
  clip.fps = fps;
  clip.has_translation.assign(s.num_joints(), false);
  clip.has_translation[1] = true;
  for (int f = 0; f < frames; ++f) {
    std::vector<Transform> pose = s.rest_local;
    const double phase = 2.0 * M_PI * f / frames;
    pose[1].translation += Eigen::Vector3d(0.0, 0.05 * std::sin(phase), 0.02 * std::cos(phase));
    pose[1].rotation =
        s.rest_local[1].rotation * AxisAngleDeg(amplitude_deg * std::sin(phase), {0, 1, 0});
    pose[2].rotation =
        s.rest_local[2].rotation * AxisAngleDeg(amplitude_deg * std::cos(phase), {1, 0, 0});
    pose[3].rotation = s.rest_local[3].rotation *
                       AxisAngleDeg(0.5 * amplitude_deg * std::sin(2 * phase), {0, 0, 1});
    pose[4].rotation =
        s.rest_local[4].rotation * AxisAngleDeg(2.0 * amplitude_deg * std::sin(phase), {0, 1, 0.3});
    clip.frames.push_back(pose);
  }
  return clip;
}

inline Rig SyntheticRig() {
  Rig rig;
  rig.source_path = "synthetic.glb";
  rig.source_format = "gltf";
  rig.skeleton = SyntheticSkeleton();
  rig.meshes.push_back(SyntheticTube(rig.skeleton));
  rig.clips.push_back(SyntheticClip(rig.skeleton, "walk", 10, 30.0, 20.0));
  rig.clips.push_back(SyntheticClip(rig.skeleton, "run", 7, 24.0, 35.0));
  return rig;
}

}  // namespace keyanim::testing
