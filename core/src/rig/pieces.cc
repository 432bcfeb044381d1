#include "keyanim/rig/pieces.h"

namespace keyanim {

const JointPiece* RigPieces::FindPiece(int joint) const {
  for (const JointPiece& p : pieces)
    if (p.joint == joint) return &p;
  return nullptr;
}

const JointEllipsoid* RigPieces::FindEllipsoid(int joint) const {
  for (const JointEllipsoid& e : ellipsoids)
    if (e.joint == joint) return &e;
  return nullptr;
}

Status RigPieces::Validate(int num_joints) const {
  int last = -1;
  for (const JointPiece& p : pieces) {
    if (p.joint < 0 || p.joint >= num_joints || p.joint <= last)
      return Internal("pieces are not sorted by distinct joint index");
    last = p.joint;
    if (!p.positions.allFinite() || !p.normals.allFinite())
      return InvalidArgument("piece of joint " + std::to_string(p.joint) +
                             " has non-finite values");
    if (p.normals.rows() != p.positions.rows() ||
        static_cast<int>(p.source_vertex.size()) != p.positions.rows())
      return Internal("piece of joint " + std::to_string(p.joint) + " has mismatched arrays");
    for (int f = 0; f < p.triangles.rows(); ++f)
      for (int k = 0; k < 3; ++k)
        if (p.triangles(f, k) < 0 || p.triangles(f, k) >= p.positions.rows())
          return Internal("piece of joint " + std::to_string(p.joint) + " has a bad triangle");
  }
  last = -1;
  for (const JointEllipsoid& e : ellipsoids) {
    if (e.joint < 0 || e.joint >= num_joints || e.joint <= last)
      return Internal("ellipsoids are not sorted by distinct joint index");
    last = e.joint;
    if (!e.center.allFinite() || !e.axes.allFinite() || !e.radii.allFinite() ||
        (e.radii.array() < 0).any())
      return InvalidArgument("ellipsoid of joint " + std::to_string(e.joint) + " is degenerate");
  }
  return Status::Ok();
}

}  // namespace keyanim
