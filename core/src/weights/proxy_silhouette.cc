#include "keyanim/weights/proxy_silhouette.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace keyanim {

namespace {

// `v` as an int within [lo, hi], clamped as a double first: a pose far off
// the grid (or NaN, which goes to lo) must not reach an out-of-range cast,
// which is undefined behaviour.
int ClampToInt(double v, int lo, int hi) {
  if (!(v >= lo)) return lo;
  if (v > hi) return hi;
  return static_cast<int>(v);
}

constexpr double kPi = 3.14159265358979323846;

// Anti-aliased union of the ellipses, offset by `shift` (crop pixels), into `out`.
void FillUnion(const std::vector<Ellipse2>& ellipses, const Eigen::Vector2d& shift,
               const CropGrid& grid, Eigen::VectorXf* out) {
  out->setZero(static_cast<Eigen::Index>(grid.width) * grid.height);
  for (const Ellipse2& e : ellipses) {
    const double det = e.shape.determinant();
    if (!(det > 0)) continue;
    const Eigen::Matrix2d q = e.shape.inverse();
    const Eigen::Vector2d c = e.center + shift;
    const double hx = std::sqrt(e.shape(0, 0)) + 1, hy = std::sqrt(e.shape(1, 1)) + 1;
    const int x0 = ClampToInt(std::floor(c.x() - hx), 0, grid.width);
    const int x1 = ClampToInt(std::ceil(c.x() + hx), -1, grid.width - 1);
    const int y0 = ClampToInt(std::floor(c.y() - hy), 0, grid.height);
    const int y1 = ClampToInt(std::ceil(c.y() + hy), -1, grid.height - 1);
    for (int y = y0; y <= y1; ++y) {
      const double dy = y + 0.5 - c.y();
      for (int x = x0; x <= x1; ++x) {
        const double dx = x + 0.5 - c.x();
        const double gx = q(0, 0) * dx + q(0, 1) * dy, gy = q(1, 0) * dx + q(1, 1) * dy;
        const double v = dx * gx + dy * gy;  // (p - c)^T Q (p - c)
        if (v >= 4) continue;
        // Signed distance to the boundary, to first order: (v - 1) / |grad v|.
        const double grad = 2 * std::sqrt(gx * gx + gy * gy);
        const double d = grad > 0 ? (v - 1) / grad : -1e9;
        const float cover = static_cast<float>(std::clamp(0.5 - d, 0.0, 1.0));
        float& p = (*out)[static_cast<Eigen::Index>(y) * grid.width + x];
        p = std::max(p, cover);
      }
    }
  }
}

// Sets the samples (centres at +0.5) inside triangle v of a sw x sh sample
// grid: per row, the span where all three edges' half-planes hold. Each edge
// bounds x on one side by a linear function of the row's y.
void FillTriangleRows(const Eigen::Vector2d* v, int sw, int sh, std::vector<uint8_t>* samples) {
  const double area = (v[1] - v[0]).x() * (v[2] - v[0]).y() - (v[1] - v[0]).y() * (v[2] - v[0]).x();
  if (area == 0) return;
  const double sgn = area > 0 ? 1 : -1;
  double lo_c[3][2], hi_c[3][2];
  int nlo = 0, nhi = 0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d a = v[i], d = v[(i + 1) % 3] - v[i];
    const double ex = -sgn * d.y();  // inside: ex * x >= c1 * y + c0
    const double c1 = -sgn * d.x(), c0 = sgn * (d.x() * a.y() - d.y() * a.x());
    if (ex > 0) lo_c[nlo][0] = c0 / ex, lo_c[nlo++][1] = c1 / ex;
    if (ex < 0) hi_c[nhi][0] = c0 / ex, hi_c[nhi++][1] = c1 / ex;
  }
  const double ylo = std::min({v[0].y(), v[1].y(), v[2].y()});
  const double yhi = std::max({v[0].y(), v[1].y(), v[2].y()});
  const int y0 = ClampToInt(std::ceil(ylo - 0.5), 0, sh);
  const int y1 = ClampToInt(std::floor(yhi - 0.5), -1, sh - 1);
  for (int y = y0; y <= y1; ++y) {
    const double py = y + 0.5;
    double lo = -1.0, hi = sw + 1.0;
    for (int i = 0; i < nlo; ++i) lo = std::max(lo, lo_c[i][0] + lo_c[i][1] * py);
    for (int i = 0; i < nhi; ++i) hi = std::min(hi, hi_c[i][0] + hi_c[i][1] * py);
    const int x0 = ClampToInt(std::ceil(lo - 0.5), 0, sw);
    const int x1 = ClampToInt(std::floor(hi - 0.5), -1, sw - 1);
    if (x1 >= x0) std::fill_n(samples->begin() + static_cast<size_t>(y) * sw + x0, x1 - x0 + 1, 1);
  }
}

// Triangles covering sample centres, 2 x 2 samples per pixel, offset by `shift`.
void FillTriangles(const Eigen::MatrixX2d& points, const Eigen::MatrixX3i& tris,
                   const Eigen::Vector2d& shift, const CropGrid& grid, Eigen::VectorXf* out) {
  const int sw = 2 * grid.width, sh = 2 * grid.height;
  std::vector<uint8_t> samples(static_cast<size_t>(sw) * sh, 0);
  for (Eigen::Index t = 0; t < tris.rows(); ++t) {
    Eigen::Vector2d v[3];
    for (int i = 0; i < 3; ++i) v[i] = 2 * (points.row(tris(t, i)).transpose() + shift);
    FillTriangleRows(v, sw, sh, &samples);
  }
  out->resize(static_cast<Eigen::Index>(grid.width) * grid.height);
  for (int y = 0; y < grid.height; ++y) {
    const uint8_t* r0 = samples.data() + static_cast<size_t>(2 * y) * sw;
    const uint8_t* r1 = r0 + sw;
    for (int x = 0; x < grid.width; ++x)
      (*out)[static_cast<Eigen::Index>(y) * grid.width + x] =
          0.25f * (r0[2 * x] + r0[2 * x + 1] + r1[2 * x] + r1[2 * x + 1]);
  }
}

void Fill(const ProjectedProxies& p, const Eigen::Vector2d& shift, const CropGrid& grid,
          Eigen::VectorXf* out) {
  if (p.triangles.rows() > 0) return FillTriangles(p.points, p.triangles, shift, grid, out);
  FillUnion(p.ellipses, shift, grid, out);
}

// Where the crop is first centred: the area-weighted mean of the ellipse
// centres, or the mean of the piece vertices.
Eigen::Vector2d RoughCentre(const ProjectedProxies& p) {
  if (p.points.rows() > 0) return p.points.colwise().mean().transpose();
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double area = 0;
  for (const Ellipse2& e : p.ellipses) {
    const double a = e.Area();
    sum += a * e.center, area += a;
  }
  return area > 0 ? Eigen::Vector2d(sum / area) : Eigen::Vector2d::Zero();
}

// Centroid-centred, unblurred union: centred once on the rough centre, then
// shifted by the raster's own centroid offset and filled again.
Eigen::VectorXf CentredUnion(const ProjectedProxies& proxies, const CropGrid& grid) {
  const Eigen::Vector2d mid(grid.width / 2.0, grid.height / 2.0);
  Eigen::Vector2d shift = mid - RoughCentre(proxies);
  Eigen::VectorXf img;
  Fill(proxies, shift, grid, &img);
  double m = 0, mx = 0, my = 0;
  for (int y = 0; y < grid.height; ++y)
    for (int x = 0; x < grid.width; ++x) {
      const double v = img[static_cast<Eigen::Index>(y) * grid.width + x];
      m += v, mx += v * (x + 0.5), my += v * (y + 0.5);
    }
  if (m <= 0) return img;
  shift += mid - Eigen::Vector2d(mx / m, my / m);
  Fill(proxies, shift, grid, &img);
  return img;
}

// Separable Gaussian, zero outside the crop (OpenCV's BORDER_CONSTANT, as
// the observed crops are blurred).
void Blur(const CropGrid& grid, Eigen::VectorXf* img) {
  const int r = static_cast<int>(std::ceil(3 * grid.blur_sigma));
  std::vector<float> k(2 * r + 1);
  float sum = 0;
  for (int i = -r; i <= r; ++i)
    sum += k[i + r] =
        static_cast<float>(std::exp(-0.5 * i * i / (grid.blur_sigma * grid.blur_sigma)));
  for (float& v : k) v /= sum;
  const int w = grid.width, h = grid.height;
  Eigen::VectorXf tmp = Eigen::VectorXf::Zero(img->size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float acc = 0;
      for (int i = std::max(-r, -x); i <= std::min(r, w - 1 - x); ++i)
        acc += k[i + r] * (*img)[y * w + x + i];
      tmp[y * w + x] = acc;
    }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float acc = 0;
      for (int i = std::max(-r, -y); i <= std::min(r, h - 1 - y); ++i)
        acc += k[i + r] * tmp[(y + i) * w + x];
      (*img)[y * w + x] = acc;
    }
}

}  // namespace

Eigen::Matrix<double, 2, 3> OrthoView::Projection() const {
  const double y = yaw_deg * kPi / 180, p = pitch_deg * kPi / 180;
  // Side view axes turned by yaw about +Y: view direction d, image right r.
  const Eigen::Vector3d d(std::cos(y), 0, -std::sin(y)), r(std::sin(y), 0, std::cos(y));
  const Eigen::Vector3d up0(0, 1, 0);
  const Eigen::Vector3d up =
      std::cos(p) * up0 + std::sin(p) * d;  // camera raised: up tilts forward
  Eigen::Matrix<double, 2, 3> m;
  m.row(0) = scale * r.transpose();
  m.row(1) = -scale * up.transpose();
  return m;
}

double Ellipse2::Area() const { return kPi * std::sqrt(std::max(0.0, shape.determinant())); }

Ellipse2 ProjectEllipsoid(const Eigen::Vector3d& center, const Eigen::Matrix3d& linear,
                          const Eigen::Matrix<double, 2, 3>& projection) {
  Ellipse2 e;
  e.center = projection * center;
  const Eigen::Matrix<double, 2, 3> pl = projection * linear;
  e.shape = pl * pl.transpose();
  return e;
}

Status CropGrid::Validate() const {
  if (width < 4 || height < 4 || width > 4096 || height > 4096)
    return InvalidArgument("crop grid: size must be 4..4096 pixels");
  if (!(blur_sigma >= 0) || blur_sigma > 50)
    return InvalidArgument("crop grid: blur sigma must be in [0, 50]");
  return Status::Ok();
}

const char* ProxyGeometryName(ProxyGeometry g) {
  return g == ProxyGeometry::kPieces ? "pieces" : "ellipsoids";
}

void ProjectedProxies::Scale(double s) {
  for (Ellipse2& e : ellipses) e.center *= s, e.shape *= s * s;
  points *= s;
}

Result<ProjectedProxies> ProjectProxies(const RigPieces& pieces, ProxyGeometry geometry,
                                        const std::vector<Eigen::Matrix4d>& model,
                                        const OrthoView& view) {
  const Eigen::Matrix<double, 2, 3> p = view.Projection();
  const int nj = static_cast<int>(model.size());
  ProjectedProxies out;
  if (geometry == ProxyGeometry::kEllipsoids) {
    out.ellipses.reserve(pieces.ellipsoids.size());
    for (const JointEllipsoid& e : pieces.ellipsoids) {
      if (e.joint < 0 || e.joint >= nj)
        return InvalidArgument("ellipsoid of joint " + std::to_string(e.joint) +
                               " outside the pose's joints");
      const Eigen::Matrix3d a = model[e.joint].topLeftCorner<3, 3>();
      const Eigen::Vector3d c = a * e.center + model[e.joint].topRightCorner<3, 1>();
      out.ellipses.push_back(ProjectEllipsoid(c, a * e.axes * e.radii.asDiagonal(), p));
    }
    return out;
  }
  Eigen::Index nv = 0, nt = 0;
  for (const JointPiece& piece : pieces.pieces) {
    if (piece.joint < 0 || piece.joint >= nj)
      return InvalidArgument("piece of joint " + std::to_string(piece.joint) +
                             " outside the pose's joints");
    nv += piece.positions.rows(), nt += piece.triangles.rows();
  }
  out.points.resize(nv, 2), out.triangles.resize(nt, 3);
  Eigen::Index v = 0, t = 0;
  for (const JointPiece& piece : pieces.pieces) {
    const Eigen::Matrix4d& m = model[piece.joint];
    const Eigen::Matrix<double, 2, 3> pa = p * m.topLeftCorner<3, 3>();
    const Eigen::Vector2d pt = p * m.topRightCorner<3, 1>();
    out.points.middleRows(v, piece.positions.rows()) =
        (piece.positions * pa.transpose()).rowwise() + pt.transpose();
    out.triangles.middleRows(t, piece.triangles.rows()) =
        piece.triangles.array() + static_cast<int>(v);
    v += piece.positions.rows(), t += piece.triangles.rows();
  }
  return out;
}

Eigen::VectorXf RasterizeCrop(const ProjectedProxies& proxies, const CropGrid& grid) {
  Eigen::VectorXf img = CentredUnion(proxies, grid);
  if (grid.blur_sigma > 0) Blur(grid, &img);
  return img;
}

double CoveredArea(const ProjectedProxies& proxies, const CropGrid& grid) {
  return CentredUnion(proxies, grid).cast<double>().sum();
}

double SoftIoU(const Eigen::VectorXf& a, const Eigen::VectorXf& b) {
  const double inter = a.cwiseMin(b).cast<double>().sum();
  const double uni = a.cwiseMax(b).cast<double>().sum();
  return uni > 0 ? inter / uni : 1.0;
}

}  // namespace keyanim
