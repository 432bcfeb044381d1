#include "keyanim/weights/render_compare.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace keyanim {

namespace {

// Blends the key poses in a pose layout and renders the result.
class BlendRenderer {
 public:
  static Result<BlendRenderer> Make(const Skeleton& skeleton, int pelvis, const RigPieces& pieces,
                                    const KeyPoses& keys, const RenderCompareOptions& options) {
    BlendRenderer r;
    r.skeleton_ = &skeleton, r.pieces_ = &pieces, r.grid_ = options.grid;
    r.geometry_ = options.geometry;
    PoseLayoutOptions lo;
    lo.blend = options.blend;
    lo.size = options.rig_size;
    KEYANIM_ASSIGN_OR_RETURN(r.layout_, MakePoseLayout(skeleton, pelvis, keys.poses, lo));
    r.y_.resize(keys.num_keys(), r.layout_.size());
    for (int k = 0; k < keys.num_keys(); ++k)
      r.y_.row(k) = EncodePose(r.layout_, skeleton, keys.poses[k]);
    return r;
  }
  // Ellipses of the blend in crop pixels (origin arbitrary).
  ProjectedProxies Project(const Eigen::VectorXd& w, const OrthoView& view) const {
    const Eigen::RowVectorXd v = w.transpose() * y_;
    const std::vector<Eigen::Matrix4d> model =
        skeleton_->ModelMatrices(DecodePose(layout_, *skeleton_, v));
    Result<ProjectedProxies> e = ProjectProxies(*pieces_, geometry_, model, view);
    return e.ok() ? *e : ProjectedProxies{};  // joints were checked by CheckInputs
  }
  Eigen::VectorXf Render(const Eigen::VectorXd& w, const OrthoView& view) const {
    return RasterizeCrop(Project(w, view), grid_);
  }

 private:
  const Skeleton* skeleton_ = nullptr;
  const RigPieces* pieces_ = nullptr;
  ProxyGeometry geometry_ = ProxyGeometry::kPieces;
  CropGrid grid_;
  PoseLayout layout_;
  Eigen::MatrixXd y_;  // K x nr key pose vectors
};

ProjectedProxies Scaled(ProjectedProxies p, double s) {
  p.Scale(s);
  return p;
}

// Bounding box of projected proxies: min u, max u, min v, max v.
void Extend(const ProjectedProxies& p, Eigen::Vector4d* box) {
  for (const Ellipse2& e : p.ellipses) {
    const double hu = std::sqrt(e.shape(0, 0)), hv = std::sqrt(e.shape(1, 1));
    (*box)[0] = std::min((*box)[0], e.center.x() - hu);
    (*box)[1] = std::max((*box)[1], e.center.x() + hu);
    (*box)[2] = std::min((*box)[2], e.center.y() - hv);
    (*box)[3] = std::max((*box)[3], e.center.y() + hv);
  }
  if (p.points.rows() == 0) return;
  (*box)[0] = std::min((*box)[0], p.points.col(0).minCoeff());
  (*box)[1] = std::max((*box)[1], p.points.col(0).maxCoeff());
  (*box)[2] = std::min((*box)[2], p.points.col(1).minCoeff());
  (*box)[3] = std::max((*box)[3], p.points.col(1).maxCoeff());
}

// The key poses seen with `view` (scale ignored): per key, ellipses at 1 px per rig unit.
std::vector<ProjectedProxies> KeyProxies(const BlendRenderer& r, int num_keys, OrthoView view) {
  view.scale = 1;
  std::vector<ProjectedProxies> out;
  for (int k = 0; k < num_keys; ++k)
    out.push_back(r.Project(Eigen::VectorXd::Unit(num_keys, k), view));
  return out;
}

// Scale matching the rendered keys' total area to the observed keys'.
double AreaScale(const std::vector<ProjectedProxies>& unit, double observed_area,
                 const CropGrid& grid) {
  Eigen::Vector4d box(1e300, -1e300, 1e300, -1e300);
  for (const ProjectedProxies& p : unit) Extend(p, &box);
  if (!(box[1] > box[0]) || !(box[3] > box[2])) return 1;
  // A trial scale at which every key fits the crop, then the area ratio.
  const double s0 = 0.5 * std::min(grid.width / (box[1] - box[0]), grid.height / (box[3] - box[2]));
  double area = 0;
  for (const auto& es : unit) area += CoveredArea(Scaled(es, s0), grid);
  return area > 0 ? s0 * std::sqrt(observed_area / area) : s0;
}

double MeanKeyIoU(const std::vector<ProjectedProxies>& unit,
                  const std::vector<Eigen::VectorXf>& observed, double scale,
                  const CropGrid& grid) {
  double sum = 0;
  for (size_t k = 0; k < unit.size(); ++k)
    sum += SoftIoU(RasterizeCrop(Scaled(unit[k], scale), grid), observed[k]);
  return sum / unit.size();
}

Status CheckInputs(const Skeleton& skeleton, const RigPieces& pieces, const KeyPoses& keys,
                   Eigen::Index rows, Eigen::Index cols, const RenderCompareOptions& options) {
  KEYANIM_RETURN_IF_ERROR(options.Validate());
  if (keys.num_keys() < 1 || keys.poses.size() != keys.key_frames.size())
    return InvalidArgument("render and compare: no key poses");
  for (const auto& pose : keys.poses)
    if (static_cast<int>(pose.size()) != skeleton.num_joints())
      return InvalidArgument("render and compare: a key pose's joint count is not the skeleton's");
  KEYANIM_RETURN_IF_ERROR(pieces.Validate(skeleton.num_joints()));
  if (options.geometry == ProxyGeometry::kEllipsoids ? pieces.ellipsoids.empty()
                                                     : pieces.pieces.empty())
    return InvalidArgument(std::string("render and compare: the rig has no ") +
                           ProxyGeometryName(options.geometry));
  if (cols != static_cast<Eigen::Index>(options.grid.width) * options.grid.height)
    return InvalidArgument("render and compare: observed crops are not " +
                           std::to_string(options.grid.width) + " x " +
                           std::to_string(options.grid.height));
  for (int f : keys.key_frames)
    if (f < 0 || f >= rows)
      return InvalidArgument("render and compare: key frame " + std::to_string(f) +
                             " outside the observed frames");
  return Status::Ok();
}

ViewFit FitView(const BlendRenderer& r, const KeyPoses& keys, const Eigen::MatrixXd& observed,
                const RenderCompareOptions& o) {
  std::vector<Eigen::VectorXf> obs;
  double area = 0;
  for (int f : keys.key_frames) {
    obs.push_back(observed.row(f).transpose().cast<float>());
    area += obs.back().cast<double>().sum();
  }
  ViewFit best;
  best.key_iou = -1;
  auto consider = [&](OrthoView v, bool fit_scale) {
    const auto unit = KeyProxies(r, keys.num_keys(), v);
    if (fit_scale) v.scale = AreaScale(unit, area, o.grid);
    const double iou = MeanKeyIoU(unit, obs, v.scale, o.grid);
    if (iou > best.key_iou + 1e-12) best.view = v, best.key_iou = iou;
  };
  for (double yaw = 0; yaw < 360 - 1e-9; yaw += o.yaw_step_deg)
    for (double pitch = -o.max_pitch_deg; pitch <= o.max_pitch_deg + 1e-9;
         pitch += o.pitch_step_deg)
      consider(OrthoView{yaw, pitch, 1}, /*fit_scale=*/true);
  double da = o.yaw_step_deg / 2, ds = 0.05;
  for (int round = 0; round < o.view_refine_rounds; ++round, da /= 2, ds /= 2) {
    for (int sign : {-1, 1}) {
      const OrthoView c = best.view;
      consider(OrthoView{c.yaw_deg + sign * da, c.pitch_deg, c.scale}, false);
      consider(OrthoView{best.view.yaw_deg, best.view.pitch_deg + sign * da, best.view.scale},
               false);
      consider(OrthoView{best.view.yaw_deg, best.view.pitch_deg, best.view.scale * (1 + sign * ds)},
               false);
    }
  }
  return best;
}

}  // namespace

Eigen::VectorXf AddKeyResiduals(Eigen::VectorXf image, const Eigen::MatrixXf& residuals,
                                const Eigen::VectorXd& weights) {
  if (residuals.size() == 0) return image;
  return (image + residuals * weights.cast<float>()).cwiseMax(0.0f).cwiseMin(1.0f);
}

namespace {

// Pattern search of one frame's weights (header, step 2).
Eigen::VectorXd RefineFrame(const BlendRenderer& r, const OrthoView& view,
                            const Eigen::VectorXf& obs, const Eigen::VectorXd& start,
                            const Eigen::VectorXd& prev_dev, const Eigen::MatrixXf& residuals,
                            const RenderCompareOptions& o, long* evaluations) {
  auto score = [&](const Eigen::VectorXd& w) {
    ++*evaluations;
    const Eigen::VectorXd dev = w - start;
    return SoftIoU(AddKeyResiduals(r.Render(w, view), residuals, w), obs) -
           o.prior_weight * dev.squaredNorm() - o.smooth_weight * (dev - prev_dev).squaredNorm();
  };
  Eigen::VectorXd w = start;
  double best = score(w);
  // Directions between the keys the start already blends (the phase
  // spline's neighbourhood), unless max_active_keys allows all.
  std::vector<int> active;
  for (int i = 0; i < static_cast<int>(start.size()); ++i)
    if (std::abs(start[i]) > 1e-9) active.push_back(i);
  if (static_cast<int>(active.size()) < 2 || o.all_key_pairs) {
    active.clear();
    for (int i = 0; i < static_cast<int>(start.size()); ++i) active.push_back(i);
  }
  const int k = static_cast<int>(active.size());
  double step = o.initial_step;
  for (int level = 0; level < o.step_levels; ++level, step /= 2) {
    for (int sweep = 0; sweep < o.max_sweeps; ++sweep) {
      bool improved = false;
      for (int a = 0; a < k; ++a)
        for (int b = a + 1; b < k; ++b)
          for (int sign : {1, -1}) {
            Eigen::VectorXd c = w;
            c[active[a]] += sign * step, c[active[b]] -= sign * step;
            const double s = score(c);
            if (s > best) best = s, w = c, improved = true;
          }
      if (!improved) break;
    }
  }
  return w;
}

}  // namespace

Status RenderCompareOptions::Validate() const {
  KEYANIM_RETURN_IF_ERROR(grid.Validate());
  if (!(rig_size > 0)) return InvalidArgument("render and compare: rig size must be > 0");
  if (!(yaw_step_deg > 0) || !(pitch_step_deg > 0) || !(max_pitch_deg >= 0) || max_pitch_deg > 89 ||
      view_refine_rounds < 0 || view_refine_rounds > 30)
    return InvalidArgument("render and compare: bad view search settings");
  if (!(prior_weight >= 0) || !(smooth_weight >= 0) || !(initial_step > 0) || step_levels < 0 ||
      step_levels > 20 || max_sweeps < 1 || max_sweeps > 100)
    return InvalidArgument("render and compare: bad weight search settings");
  return Status::Ok();
}

Result<ViewFit> FitViewAtKeys(const Skeleton& skeleton, int pelvis, const RigPieces& pieces,
                              const KeyPoses& keys, const Eigen::MatrixXd& observed,
                              const RenderCompareOptions& options) {
  KEYANIM_RETURN_IF_ERROR(
      CheckInputs(skeleton, pieces, keys, observed.rows(), observed.cols(), options));
  KEYANIM_ASSIGN_OR_RETURN(BlendRenderer r,
                           BlendRenderer::Make(skeleton, pelvis, pieces, keys, options));
  return FitView(r, keys, observed, options);
}

Result<RenderCompareResult> RefineWeightsByRendering(const Skeleton& skeleton, int pelvis,
                                                     const RigPieces& pieces, const KeyPoses& keys,
                                                     const Eigen::MatrixXd& observed,
                                                     const Eigen::MatrixXd& start,
                                                     const RenderCompareOptions& options) {
  KEYANIM_RETURN_IF_ERROR(
      CheckInputs(skeleton, pieces, keys, observed.rows(), observed.cols(), options));
  const int n = static_cast<int>(observed.rows()), k = keys.num_keys();
  if (start.rows() != n || start.cols() != k || !start.allFinite())
    return InvalidArgument("render and compare: start weights must be finite, " +
                           std::to_string(n) + " x " + std::to_string(k));
  KEYANIM_ASSIGN_OR_RETURN(BlendRenderer r,
                           BlendRenderer::Make(skeleton, pelvis, pieces, keys, options));
  RenderCompareResult out;
  out.view = FitView(r, keys, observed, options);
  out.weights = start;
  out.start_iou.resize(n), out.refined_iou.resize(n);
  std::vector<bool> is_key(n, false);
  for (int kk = 0; kk < k; ++kk) {
    is_key[keys.key_frames[kk]] = true;
    out.weights.row(keys.key_frames[kk]) = Eigen::RowVectorXd::Unit(k, kk);
  }
  // Residual transfer: the key frames' residuals (observed - rendered; the
  // proxies' and the camera's systematic error there) added with the weights.
  Eigen::MatrixXf residuals;
  if (options.key_residuals) {
    residuals.resize(observed.cols(), k);
    for (int kk = 0; kk < k; ++kk)
      residuals.col(kk) = observed.row(keys.key_frames[kk]).transpose().cast<float>() -
                          r.Render(Eigen::VectorXd::Unit(k, kk), out.view.view);
  }
  Eigen::VectorXd prev_dev = Eigen::VectorXd::Zero(k);
  for (int f = 0; f < n; ++f) {
    const Eigen::VectorXf obs = observed.row(f).transpose().cast<float>();
    const Eigen::VectorXd s = out.weights.row(f).transpose();
    out.start_iou[f] = SoftIoU(AddKeyResiduals(r.Render(s, out.view.view), residuals, s), obs);
    if (is_key[f]) {
      out.refined_iou[f] = out.start_iou[f];
      prev_dev.setZero();
      continue;
    }
    const Eigen::VectorXd w =
        RefineFrame(r, out.view.view, obs, s, prev_dev, residuals, options, &out.evaluations);
    out.refined_iou[f] = SoftIoU(AddKeyResiduals(r.Render(w, out.view.view), residuals, w), obs);
    out.weights.row(f) = w.transpose();
    prev_dev = w - s;
  }
  return out;
}

Result<Eigen::VectorXf> RenderBlend(const Skeleton& skeleton, int pelvis, const RigPieces& pieces,
                                    const KeyPoses& keys, const Eigen::VectorXd& weights,
                                    const OrthoView& view, const RenderCompareOptions& options) {
  const Eigen::Index cells = static_cast<Eigen::Index>(options.grid.width) * options.grid.height;
  KEYANIM_RETURN_IF_ERROR(CheckInputs(skeleton, pieces, keys, /*rows=*/1 << 30, cells, options));
  if (weights.size() != keys.num_keys() || !weights.allFinite())
    return InvalidArgument("render and compare: weights must be finite, one per key");
  KEYANIM_ASSIGN_OR_RETURN(BlendRenderer r,
                           BlendRenderer::Make(skeleton, pelvis, pieces, keys, options));
  return r.Render(weights, view);
}

}  // namespace keyanim
