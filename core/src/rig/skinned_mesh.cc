#include "keyanim/rig/skinned_mesh.h"

#include <cmath>

namespace keyanim {

Status SkinnedMesh::Validate(int num_joints) const {
  const std::string who = "mesh '" + name + "'";
  const int nv = num_vertices();
  if (nv == 0) return FailedPrecondition(who + " has no vertices");
  if (!positions.allFinite()) return InvalidArgument(who + " has non-finite (NaN/inf) positions");
  if (normals.rows() != 0 && normals.rows() != nv)
    return Internal(who + ": normals rows != vertices");
  if (uvs.rows() != 0 && uvs.rows() != nv) return Internal(who + ": uv rows != vertices");
  if (static_cast<int>(influences.size()) != nv)
    return FailedPrecondition(who + " has no skin weights");
  if (static_cast<int>(inverse_bind.size()) != num_joints)
    return Internal(who + ": inverse_bind has " + std::to_string(inverse_bind.size()) +
                    " matrices for " + std::to_string(num_joints) + " joints");
  for (const auto& m : inverse_bind)
    if (!m.allFinite()) return InvalidArgument(who + " has a non-finite inverse bind matrix");
  for (int f = 0; f < num_triangles(); ++f)
    for (int k = 0; k < 3; ++k)
      if (triangles(f, k) < 0 || triangles(f, k) >= nv)
        return InvalidArgument(who + ": triangle " + std::to_string(f) + " indexes vertex " +
                               std::to_string(triangles(f, k)) + " of " + std::to_string(nv));
  for (int v = 0; v < nv; ++v) {
    double sum = 0.0;
    if (influences[v].empty())
      return FailedPrecondition(who + ": vertex " + std::to_string(v) + " has no skin weight");
    for (const SkinInfluence& in : influences[v]) {
      if (in.joint < 0 || in.joint >= num_joints || !(in.weight > 0.0) || !std::isfinite(in.weight))
        return InvalidArgument(who + ": vertex " + std::to_string(v) + " has a bad influence");
      sum += in.weight;
    }
    if (std::abs(sum - 1.0) > 1e-6)
      return InvalidArgument(who + ": vertex " + std::to_string(v) + " weights sum to " +
                             std::to_string(sum));
  }
  return Status::Ok();
}

}  // namespace keyanim
