// A CPU silhouette generator for render-and-compare (docs/weights.md): the
// rig's proxies (rig/pieces.h) -- one ellipsoid per weighted joint, or the
// rigid per-joint pieces of the skin -- posed by forward kinematics,
// projected orthographically (an ellipsoid to its exact 2-D ellipse, a piece
// to its triangles) and rasterised into the same normalised crop the observed
// silhouettes are (video/silhouettes.h: centred on the mask's centroid, one
// scale for the clip, Gaussian-blurred), so the comparison needs no
// translation.
//
// Why hand-written, measured (tests/bench/render_compare_bench.cc against
// render_bench.cc, horse rig, 96 x 48, shared machine): the GL renderer
// (render/silhouette_renderer.h, llvmpipe here) is not slower -- 2.2k pieces
// silhouettes/s against 0.93k/s for this generator's pieces and 3.0k/s for its
// ellipsoids (real time) -- but it draws a camera frame, not the crop
// normalised on the silhouette's own centroid that the comparison needs
// (that would be a larger render, a read-back and a crop per evaluation), one
// instance per thread, and it lives outside core. An ellipsoid's image is an
// ellipse in closed form, so the ellipsoids need no triangles at all.
//
// Coordinate spaces: ellipsoids in their joint's local rest frame; posed
// ellipsoids in keyanim model space (rig/skeleton.h: +Y up, the animal faces
// +Z); image plane coordinates (u right, v down) in rig units, then crop
// pixels (pixel (x, y) has its centre at (x + 0.5, y + 0.5), row 0 on top).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/base/transform.h"
#include "keyanim/rig/pieces.h"
#include "keyanim/rig/skeleton.h"

namespace keyanim {

// An orthographic camera. yaw 0, pitch 0 is the study's side view
// (render/silhouette_renderer.h SideCamera): looking along model +X, image
// right = model +Z (the head), image up = model +Y. yaw turns the view
// direction about model +Y (right-handed), then pitch raises the camera
// (positive: looking down on the animal).
struct OrthoView {
  double yaw_deg = 0;
  double pitch_deg = 0;
  double scale = 1;  // crop pixels per rig unit, > 0
  // 2 x 3: rows are the image's u (right) and v (down) axes in model space.
  Eigen::Matrix<double, 2, 3> Projection() const;
};

// {x : (x - center)^T shape^{-1} (x - center) <= 1}, shape symmetric positive
// definite (2 x 2), in whatever 2-D units the projection used.
struct Ellipse2 {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Matrix2d shape = Eigen::Matrix2d::Identity();
  double Area() const;  // π sqrt(det shape)
};

// A solid ellipsoid {center + linear u : |u| <= 1} (model space) seen through
// the 2 x 3 projection: the ellipse with centre P c and shape P L L^T P^T.
Ellipse2 ProjectEllipsoid(const Eigen::Vector3d& center, const Eigen::Matrix3d& linear,
                          const Eigen::Matrix<double, 2, 3>& projection);

// The crop the silhouettes are compared in.
struct CropGrid {
  int width = 96, height = 48;  // SilhouetteOptions' defaults
  double blur_sigma = 1.5;      // output pixels; 0: no blur
  Status Validate() const;
};

enum class ProxyGeometry {
  kEllipsoids,  // RigPieces::ellipsoids
  kPieces,      // RigPieces::pieces (the skin cut into rigid per-joint parts)
};
const char* ProxyGeometryName(ProxyGeometry g);  // "ellipsoids", "pieces"

// A posed, projected proxy in 2-D units (crop pixels once scaled; origin arbitrary).
struct ProjectedProxies {
  std::vector<Ellipse2> ellipses;  // kEllipsoids
  Eigen::MatrixX2d points;         // kPieces: projected piece vertices (#V x 2)
  Eigen::MatrixX3i triangles;      // kPieces: rows index `points`
  void Scale(double s);            // multiplies every length by s (about the origin)
};

// The proxies of `pieces` posed with the joints' model matrices `model` (one
// per skeleton joint, Skeleton::ModelMatrices) and projected with `view`.
// InvalidArgument when a proxy's joint is not in `model`.
Result<ProjectedProxies> ProjectProxies(const RigPieces& pieces, ProxyGeometry geometry,
                                        const std::vector<Eigen::Matrix4d>& model,
                                        const OrthoView& view);

// The union of the projected proxies as a grid.width x grid.height crop,
// row-major (index y * width + x, as video/silhouettes.h images and
// model/analysis_model.h SilhouetteMatrix), values in [0, 1]: ellipses with a
// one-pixel anti-aliased edge, triangles covering a pixel when its centre is
// inside (2 x 2 samples per pixel); shifted so the union's centroid is the
// crop's centre (as CropSilhouette centres the observed mask), then blurred
// with grid.blur_sigma (zero outside the crop). Empty input: all zeros.
Eigen::VectorXf RasterizeCrop(const ProjectedProxies& proxies, const CropGrid& grid);

// Σ min(a, b) / Σ max(a, b) over the pixels (the IoU of two binary masks,
// its soft form for blurred ones); 1 for two all-zero crops. Same sizes.
double SoftIoU(const Eigen::VectorXf& a, const Eigen::VectorXf& b);

// Union area in crop pixels before blurring (coverage summed inside the
// crop; the proxies are first centred as in RasterizeCrop).
double CoveredArea(const ProjectedProxies& proxies, const CropGrid& grid);

}  // namespace keyanim
