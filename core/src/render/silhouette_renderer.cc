// Camera maths and mask statistics shared by every SilhouetteRenderer.
#include "keyanim/render/silhouette_renderer.h"

#include <algorithm>
#include <cmath>

#include "keyanim/rig/rig.h"

namespace keyanim {

Eigen::Vector2d PinholeCamera::Project(const Eigen::Vector3d& world) const {
  const Eigen::Vector3d c = world_from_camera.inverse() * world;
  const double depth = -c.z();
  return {cx + focal_px * c.x() / depth, cy - focal_px * c.y() / depth};
}

double PinholeCamera::Depth(const Eigen::Vector3d& world) const {
  return -(world_from_camera.inverse() * world).z();
}

PinholeCamera PinholeCamera::Resized(int new_width, int new_height) const {
  PinholeCamera out = *this;
  const double s = static_cast<double>(new_width) / width;
  out.width = new_width;
  out.height = new_height;
  out.focal_px = focal_px * s;
  out.cx = cx * s;
  // Keep the principal point's offset from the centre proportional, so a
  // different aspect ratio crops or extends symmetrically.
  out.cy = new_height / 2.0 + (cy - height / 2.0) * s;
  return out;
}

Status PinholeCamera::Validate() const {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    return InvalidArgument("camera: image size " + std::to_string(width) + "x" +
                           std::to_string(height) + " out of range");
  if (!(focal_px > 0) || !std::isfinite(focal_px) || !std::isfinite(cx) || !std::isfinite(cy))
    return InvalidArgument("camera: focal length and principal point must be finite, focal > 0");
  if (!world_from_camera.matrix().allFinite()) return InvalidArgument("camera: non-finite pose");
  const Eigen::Matrix3d r = world_from_camera.linear();
  if (!(r.transpose() * r).isIdentity(1e-6) || r.determinant() < 0)
    return InvalidArgument("camera: rotation is not orthonormal");
  return Status::Ok();
}

PinholeCamera SideCamera(const Rig& rig, int width, int height, double fill) {
  const Eigen::Matrix<double, 2, 3> box = rig.BoundingBox();
  const Eigen::Vector3d lo = box.row(0), hi = box.row(1);
  const Eigen::Vector3d extent = (hi - lo).cwiseMax(1e-6);
  const double distance = 3.0 * std::max(extent.maxCoeff(), 1e-6) + extent.x();
  PinholeCamera cam;
  cam.width = width;
  cam.height = height;
  cam.cx = width / 2.0;
  cam.cy = height / 2.0;
  // The near face of the box (x = lo.x) is closest to the camera, so it sets the scale.
  const double near_depth = distance - extent.x() / 2.0;
  cam.focal_px = fill * std::min(width * near_depth / extent.z(), height * near_depth / extent.y());
  // Camera axes in world: right = +Z (head to the right), up = +Y, back = -X.
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d::UnitZ();
  r.col(1) = Eigen::Vector3d::UnitY();
  r.col(2) = -Eigen::Vector3d::UnitX();
  cam.world_from_camera.linear() = r;
  // Look at the box centre (not 0.55 of the height): with the whole box in
  // view the picture is centred, which is what a preset is for.
  cam.world_from_camera.translation() = Eigen::Vector3d(
      (hi.x() + lo.x()) / 2.0 - distance, (hi.y() + lo.y()) / 2.0, (hi.z() + lo.z()) / 2.0);
  return cam;
}

Result<SilhouetteGeometry> ParseSilhouetteGeometry(const std::string& name) {
  if (name == "skinned" || name == "mesh") return SilhouetteGeometry::kSkinnedMesh;
  if (name == "pieces") return SilhouetteGeometry::kPieces;
  if (name == "ellipsoids") return SilhouetteGeometry::kEllipsoids;
  return InvalidArgument("unknown geometry '" + name + "' (skinned, pieces or ellipsoids)");
}

const char* SilhouetteGeometryName(SilhouetteGeometry geometry) {
  switch (geometry) {
    case SilhouetteGeometry::kSkinnedMesh:
      return "skinned";
    case SilhouetteGeometry::kPieces:
      return "pieces";
    case SilhouetteGeometry::kEllipsoids:
      return "ellipsoids";
  }
  return "?";
}

Result<std::vector<Image>> SilhouetteRenderer::RenderBatch(const std::vector<SilhouettePose>& poses,
                                                           const PinholeCamera& camera,
                                                           SilhouetteGeometry geometry) {
  std::vector<Image> out;
  out.reserve(poses.size());
  for (const SilhouettePose& pose : poses) {
    KEYANIM_ASSIGN_OR_RETURN(Image im, Render(pose, camera, geometry));
    out.push_back(std::move(im));
  }
  return out;
}

}  // namespace keyanim
