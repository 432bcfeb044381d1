// The CPU silhouette generator (weights/proxy_silhouette.h) against hand-derived
// values: projected ellipses of spheres and axis-aligned ellipsoids, areas
// of rasterised disks and squares, the centroid centring, mass-preserving
// blur, and the soft IoU's bounds.
#include "keyanim/weights/proxy_silhouette.h"

#include <gtest/gtest.h>

#include <cmath>

namespace keyanim {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector2d Centroid(const Eigen::VectorXf& img, const CropGrid& g) {
  double m = 0, mx = 0, my = 0;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const double v = img[y * g.width + x];
      m += v, mx += v * (x + 0.5), my += v * (y + 0.5);
    }
  return {mx / m, my / m};
}

TEST(ProxySilhouette, SphereProjectsToItsDiscAtEveryView) {
  for (double yaw : {0.0, 37.0, 200.0})
    for (double pitch : {-20.0, 0.0, 45.0}) {
      const OrthoView v{yaw, pitch, 3.0};
      const Ellipse2 e =
          ProjectEllipsoid({1, 2, 3}, 0.5 * Eigen::Matrix3d::Identity(), v.Projection());
      EXPECT_NEAR(e.shape(0, 0), 2.25, 1e-12);  // (0.5 * 3)^2
      EXPECT_NEAR(e.shape(1, 1), 2.25, 1e-12);
      EXPECT_NEAR(e.shape(0, 1), 0.0, 1e-12);
      EXPECT_NEAR(e.Area(), kPi * 2.25, 1e-9);
    }
}

TEST(ProxySilhouette, AxisAlignedEllipsoidShowsTheAxesOfTheView) {
  // Radii a, b, c along model X, Y, Z.
  const double a = 0.3, b = 0.5, c = 1.2;
  const Eigen::Matrix3d l = Eigen::Vector3d(a, b, c).asDiagonal();
  // Side view: u = +Z, v = -Y.
  Ellipse2 e = ProjectEllipsoid({0, 1, 0}, l, OrthoView{0, 0, 1}.Projection());
  EXPECT_NEAR(e.shape(0, 0), c * c, 1e-12);
  EXPECT_NEAR(e.shape(1, 1), b * b, 1e-12);
  EXPECT_NEAR(e.center.y(), -1.0, 1e-12);  // v points down: model +Y is up
  // From the front (yaw 90: looking along -Z): u = +X.
  e = ProjectEllipsoid({0, 0, 0}, l, OrthoView{90, 0, 1}.Projection());
  EXPECT_NEAR(e.shape(0, 0), a * a, 1e-12);
  EXPECT_NEAR(e.shape(1, 1), b * b, 1e-12);
  // Raised 40°: the image's vertical extent mixes Y and the depth axis X.
  const double p = 40 * kPi / 180;
  e = ProjectEllipsoid({0, 0, 0}, l, OrthoView{0, 40, 2}.Projection());
  EXPECT_NEAR(e.shape(1, 1),
              4 * (b * b * std::cos(p) * std::cos(p) + a * a * std::sin(p) * std::sin(p)), 1e-12);
  EXPECT_NEAR(e.shape(0, 0), 4 * c * c, 1e-12);
  EXPECT_NEAR(e.shape(0, 1), 0.0, 1e-12);
}

TEST(ProxySilhouette, DiscRasterHasItsAreaAtTheCropCentre) {
  const CropGrid g{96, 48, 0.0};
  ProjectedProxies p;
  p.ellipses.push_back({Eigen::Vector2d(-7.3, 4.1), 100.0 * Eigen::Matrix2d::Identity()});
  const Eigen::VectorXf img = RasterizeCrop(p, g);
  // Anti-aliased coverage: area within a few tenths of a pixel of π r².
  EXPECT_NEAR(img.cast<double>().sum(), kPi * 100, 1.0);
  EXPECT_NEAR(CoveredArea(p, g), kPi * 100, 1.0);
  const Eigen::Vector2d c = Centroid(img, g);
  EXPECT_NEAR(c.x(), 48.0, 0.02);
  EXPECT_NEAR(c.y(), 24.0, 0.02);
  // Blurring keeps the mass of a shape well inside the crop.
  const Eigen::VectorXf blurred = RasterizeCrop(p, CropGrid{96, 48, 1.5});
  EXPECT_NEAR(blurred.cast<double>().sum(), img.cast<double>().sum(), 1e-3 * kPi * 100);
}

TEST(ProxySilhouette, SquareOfTwoTrianglesCoversItsArea) {
  const CropGrid g{96, 48, 0.0};
  ProjectedProxies p;
  p.points.resize(4, 2);
  p.points << 10, 10, 30, 10, 30, 20, 10, 20;  // 20 x 10 pixels, centre (20, 15)
  p.triangles.resize(2, 3);
  p.triangles << 0, 1, 2, 0, 2, 3;
  const Eigen::VectorXf img = RasterizeCrop(p, g);
  // Centred by a whole-pixel shift (28, 9): the edges stay on pixel borders.
  EXPECT_NEAR(img.cast<double>().sum(), 200.0, 1e-9);
  EXPECT_FLOAT_EQ(img[24 * 96 + 48], 1.0f);
  EXPECT_FLOAT_EQ(img[24 * 96 + 37], 0.0f);  // left of x = 38
  EXPECT_FLOAT_EQ(img[24 * 96 + 38], 1.0f);
  // Overlapping triangles count once (union): the same square twice.
  p.triangles.conservativeResize(4, 3);
  p.triangles.bottomRows(2) << 2, 1, 0, 3, 2, 0;  // the other winding
  EXPECT_NEAR(RasterizeCrop(p, g).cast<double>().sum(), 200.0, 1e-9);
}

TEST(ProxySilhouette, SoftIouBounds) {
  const CropGrid g{32, 16, 1.0};
  ProjectedProxies a, b;
  a.ellipses.push_back({Eigen::Vector2d(0, 0), 9.0 * Eigen::Matrix2d::Identity()});
  b.ellipses.push_back({Eigen::Vector2d(0, 0), 16.0 * Eigen::Matrix2d::Identity()});
  const Eigen::VectorXf ia = RasterizeCrop(a, g), ib = RasterizeCrop(b, g);
  EXPECT_DOUBLE_EQ(SoftIoU(ia, ia), 1.0);
  // Concentric discs r = 3 and 4, unblurred: IoU = 9 / 16.
  const CropGrid sharp{32, 16, 0.0};
  EXPECT_NEAR(SoftIoU(RasterizeCrop(a, sharp), RasterizeCrop(b, sharp)), 9.0 / 16.0, 0.03);
  EXPECT_LT(SoftIoU(ia, ib), 1.0);
  EXPECT_DOUBLE_EQ(SoftIoU(Eigen::VectorXf::Zero(8), Eigen::VectorXf::Zero(8)), 1.0);
}

}  // namespace
}  // namespace keyanim
