#include "ablation_support.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "keyanim/anim/evaluate.h"
#include "keyanim/anim/ground_truth.h"
#include "keyanim/anim/key_poses.h"
#include "keyanim/exporter/rig_import.h"
#include "keyanim/keys/condition.h"
#include "keyanim/keys/phase_keys.h"
#include "keyanim/keys/select_keys.h"
#include "keyanim/model/analysis_model.h"
#include "keyanim/rig/build_pieces.h"
#include "keyanim/video/image.h"
#include "keyanim/video/silhouettes.h"
#include "keyanim/weights/render_compare.h"
#include "keyanim/weights/span_floor.h"
#include "keyanim/weights/weight_estimator.h"

namespace keyanim {

bool SaveMatrix(const std::string& path, const Eigen::MatrixXd& m) {
  std::ofstream f(path, std::ios::binary);
  const int64_t r = m.rows(), c = m.cols();
  f.write(reinterpret_cast<const char*>(&r), 8).write(reinterpret_cast<const char*>(&c), 8);
  f.write(reinterpret_cast<const char*>(m.data()), sizeof(double) * r * c);
  return static_cast<bool>(f);
}

bool LoadMatrix(const std::string& path, Eigen::MatrixXd* m) {
  std::ifstream f(path, std::ios::binary);
  int64_t r = 0, c = 0;
  if (!f.read(reinterpret_cast<char*>(&r), 8) || !f.read(reinterpret_cast<char*>(&c), 8))
    return false;
  if (r <= 0 || c <= 0 || r > 100000 || c > 100000) return false;
  m->resize(r, c);
  return static_cast<bool>(f.read(reinterpret_cast<char*>(m->data()), sizeof(double) * r * c));
}

namespace fs = std::filesystem;

Result<double> MeanError(const Rig& rig, const Clip& truth, const KeyPoses& poses,
                         const Eigen::MatrixXd& w) {
  PredictOptions po;
  po.blend = BlendSpace::kQuaternion;
  po.rig_size = rig.Size();
  KEYANIM_ASSIGN_OR_RETURN(Prediction p,
                           PredictFromWeights(rig.skeleton, rig.PelvisJoint(), poses, w, po));
  KEYANIM_ASSIGN_OR_RETURN(EvaluationReport r, EvaluateAnimation(rig.skeleton, p.clip, truth));
  return r.mean_joint_error_deg;
}

Result<ClipTruth> LoadTruth(const std::filesystem::path& clip_dir, int* n) {
  KEYANIM_ASSIGN_OR_RETURN(FrameMap map, ReadFrameMap((clip_dir / "clip.json").string()));
  const std::string animal = std::filesystem::path(map.source_glb).stem().string();
  const std::filesystem::path rigs = clip_dir.parent_path().parent_path() / "rigs" / animal;
  ClipTruth d;
  KEYANIM_ASSIGN_OR_RETURN(d.rig, ImportRig((rigs / map.source_glb).string()));
  const std::string gt = (rigs / (map.animation + ".gt.csv")).string();
  KEYANIM_ASSIGN_OR_RETURN(NamedClip named, ReadGroundTruthCsv(gt));
  KEYANIM_ASSIGN_OR_RETURN(Clip all, MatchClipToSkeleton(named, d.rig.skeleton, animal));
  *n = map.num_frames();
  KEYANIM_ASSIGN_OR_RETURN(d.truth, ResampleByFrameMap(all, &map, *n, gt));
  return d;
}

Result<std::vector<int>> ConditionKeys(const Eigen::MatrixXd& p, int nc, const std::string& tag,
                                       const std::filesystem::path& cache) {
  const std::string cached = (cache / fmt::format("{}.keys{}.bin", tag, nc)).string();
  Eigen::MatrixXd m;
  if (LoadMatrix(cached, &m)) {
    std::vector<int> k;
    for (int i = 0; i < m.cols(); ++i) k.push_back(static_cast<int>(m(0, i)));
    return k;
  }
  ConditionSearchOptions o;
  o.model.variant = KeyModelVariant::kAffine;
  KEYANIM_ASSIGN_OR_RETURN(ConditionSearchResult r, SelectKeysByCondition(p, nc, o));
  m.resize(1, nc);
  for (int i = 0; i < nc; ++i) m(0, i) = r.keys[i];
  SaveMatrix(cached, m);
  return r.keys;
}

// As keyanim study: exact masks through background subtraction against black,
// or keyanim's own segmentation of clip.mp4. Caches the crops (n x W*H).
namespace {

Result<Silhouettes> Extract(const fs::path& clip_dir, const std::string& source,
                            const fs::path& cache) {
  SilhouetteOptions so;
  std::string input = (clip_dir / "clip.mp4").string();
  if (source == "exact") {
    input = (clip_dir / "masks").string();
    KEYANIM_ASSIGN_OR_RETURN(Image first, ReadImage((clip_dir / "masks" / "0000.png").string(), 3));
    const std::string black = (cache / "black.png").string();
    KEYANIM_RETURN_IF_ERROR(WriteImage(black, Image::Zeros(first.width, first.height, 3)));
    so.method = SilhouetteMethod::kBackground;
    so.background_path = black;
    so.suppress_shadows = false;
  }
  KEYANIM_ASSIGN_OR_RETURN(Silhouettes s, ExtractSilhouettes(input, so));
  SaveMatrix((cache / (clip_dir.filename().string() + "." + source + ".crops.bin")).string(),
             SilhouetteMatrix(s));
  return s;
}

}  // namespace

// Every non-degenerate component's projections.
Result<Eigen::MatrixXd> Projections(const fs::path& clip_dir, const std::string& source,
                                    const fs::path& cache) {
  const std::string cached =
      (cache / (clip_dir.filename().string() + "." + source + ".bin")).string();
  Eigen::MatrixXd p;
  if (LoadMatrix(cached, &p)) return p;
  KEYANIM_ASSIGN_OR_RETURN(Silhouettes s, Extract(clip_dir, source, cache));
  const Eigen::MatrixXd x = SilhouetteMatrix(s);
  AnalysisOptions ao;
  ao.pca.energy_fraction = 1.0;
  KEYANIM_ASSIGN_OR_RETURN(AnalysisModel model, AnalyzeFrames(x, s.width, s.height, ao));
  SaveMatrix(cached, model.trajectories);
  return model.trajectories;
}

// The observed crops (SilhouetteOptions' default 96 x 48, sigma 1.5).
Result<Eigen::MatrixXd> Crops(const fs::path& clip_dir, const std::string& source,
                              const fs::path& cache) {
  Eigen::MatrixXd x;
  if (LoadMatrix((cache / (clip_dir.filename().string() + "." + source + ".crops.bin")).string(),
                 &x))
    return x;
  KEYANIM_ASSIGN_OR_RETURN(Silhouettes s, Extract(clip_dir, source, cache));
  return SilhouetteMatrix(s);
}

namespace {

// The truth's own frames drawn by the generator with the view fitted on the
// real crops at the keys: observations the generator explains exactly.
Result<Eigen::MatrixXd> SelfRendered(const Rig& rig, const RigPieces& pieces, const Clip& truth,
                                     const KeyPoses& poses, const Eigen::MatrixXd& observed,
                                     const RenderCompareOptions& ro) {
  KEYANIM_ASSIGN_OR_RETURN(
      ViewFit fit, FitViewAtKeys(rig.skeleton, rig.PelvisJoint(), pieces, poses, observed, ro));
  Eigen::MatrixXd out(observed.rows(), observed.cols());
  for (int f = 0; f < out.rows() && f < truth.num_frames(); ++f) {
    KEYANIM_ASSIGN_OR_RETURN(
        ProjectedProxies pp,
        ProjectProxies(pieces, ro.geometry, rig.skeleton.ModelMatrices(truth.frames[f]), fit.view));
    out.row(f) = RasterizeCrop(pp, ro.grid).cast<double>().transpose();
  }
  return out;
}

// One row; errors become a "not measured" row.
Status RenderRow(const std::string& clip, const std::string& source, const Rig& rig,
                 const RigPieces& pieces, const Clip& truth, const Eigen::MatrixXd& p,
                 Eigen::MatrixXd observed, int nc, RenderCompareOptions ro, bool self_rendered) {
  KEYANIM_ASSIGN_OR_RETURN(PhaseKeyResult keys, SelectKeysByPhase(p, nc));
  KEYANIM_ASSIGN_OR_RETURN(KeyPoses poses, KeyPosesFromClip(truth, keys.keys, nullptr, clip));
  if (self_rendered) {
    KEYANIM_ASSIGN_OR_RETURN(observed, SelfRendered(rig, pieces, truth, poses, observed, ro));
  }
  SpanFloorOptions fo;
  fo.rig_size = rig.Size();
  KEYANIM_ASSIGN_OR_RETURN(SpanFloor floor,
                           ComputeSpanFloor(rig.skeleton, rig.PelvisJoint(), poses, truth, fo));
  WeightEstimatorOptions wo;
  wo.estimator = WeightEstimator::kPhase;
  KEYANIM_ASSIGN_OR_RETURN(WeightEstimate phase, EstimateWeights(p, keys.keys, wo));
  KEYANIM_ASSIGN_OR_RETURN(double phase_error, MeanError(rig, truth, poses, phase.weights));
  const auto t0 = std::chrono::steady_clock::now();
  KEYANIM_ASSIGN_OR_RETURN(RenderCompareResult r,
                           RefineWeightsByRendering(rig.skeleton, rig.PelvisJoint(), pieces, poses,
                                                    observed, phase.weights, ro));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  KEYANIM_ASSIGN_OR_RETURN(double render_error, MeanError(rig, truth, poses, r.weights));
  // How well the floor's pose (the truth's best blend) agrees with the
  // silhouettes: whether the generator could tell it from the phase's.
  RenderCompareOptions still = ro;
  still.step_levels = 0;
  KEYANIM_ASSIGN_OR_RETURN(RenderCompareResult at_floor,
                           RefineWeightsByRendering(rig.skeleton, rig.PelvisJoint(), pieces, poses,
                                                    observed, floor.weights, still));
  std::printf(
      "| %s | %s | %d %s | %s | %.2f | %.2f | **%.2f** | %.2f | %.3f → %.3f (floor %.3f) | "
      "%.0f° / %.0f°, %.3f | %.2f s (%ld) |\n",
      clip.c_str(), source.c_str(), nc, FormatKeys(keys.keys).c_str(),
      ProxyGeometryName(ro.geometry), floor.floor_deg(), phase_error, render_error,
      render_error / floor.floor_deg(), r.start_iou.mean(), r.refined_iou.mean(),
      at_floor.start_iou.mean(), r.view.view.yaw_deg, r.view.view.pitch_deg, r.view.key_iou,
      seconds, r.evaluations);
  std::fflush(stdout);
  return Status::Ok();
}

}  // namespace

void RenderRows(const std::string& clip, const std::string& source, const Rig& rig,
                const Clip& truth, const Eigen::MatrixXd& p, const Eigen::MatrixXd& observed,
                const CropGrid& grid, const std::vector<int>& key_counts,
                const std::vector<ProxyGeometry>& geometries, RenderCompareOptions options,
                bool self_rendered) {
  options.grid = grid;
  options.rig_size = rig.Size();
  Result<RigPieces> pieces = BuildRigPieces(rig);
  if (pieces.ok() && std::getenv("KEYANIM_RENDER_COUNTS")) {  // the proxies' sizes
    long t = 0;
    for (const JointPiece& q : pieces->pieces) t += q.triangles.rows();
    std::printf("triangles %ld ellipsoids %zu\n", t, pieces->ellipsoids.size());
  }
  for (int nc : key_counts)
    for (ProxyGeometry g : geometries) {
      options.geometry = g;
      const Status s = pieces.ok() ? RenderRow(clip, source, rig, *pieces, truth, p, observed, nc,
                                               options, self_rendered)
                                   : pieces.status();
      if (!s.ok())
        std::printf("| %s | %s | %d | %s | not measured (%s) | | | | | | | |\n", clip.c_str(),
                    source.c_str(), nc, ProxyGeometryName(g), s.message().c_str());
    }
}

}  // namespace keyanim
