#include "ablation_support.h"

#include <chrono>
#include <cstdio>
#include <fstream>

#include "keyanim/anim/evaluate.h"
#include "keyanim/anim/key_poses.h"
#include "keyanim/keys/phase_keys.h"
#include "keyanim/keys/select_keys.h"
#include "keyanim/rig/build_pieces.h"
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

namespace {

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

// One row; errors become a "not measured" row.
Status RenderRow(const std::string& clip, const std::string& source, const Rig& rig,
                 const RigPieces& pieces, const Clip& truth, const Eigen::MatrixXd& p,
                 const Eigen::MatrixXd& observed, const CropGrid& grid, int nc,
                 ProxyGeometry geometry) {
  KEYANIM_ASSIGN_OR_RETURN(PhaseKeyResult keys, SelectKeysByPhase(p, nc));
  KEYANIM_ASSIGN_OR_RETURN(KeyPoses poses, KeyPosesFromClip(truth, keys.keys, nullptr, clip));
  SpanFloorOptions fo;
  fo.rig_size = rig.Size();
  KEYANIM_ASSIGN_OR_RETURN(SpanFloor floor,
                           ComputeSpanFloor(rig.skeleton, rig.PelvisJoint(), poses, truth, fo));
  WeightEstimatorOptions wo;
  wo.estimator = WeightEstimator::kPhase;
  KEYANIM_ASSIGN_OR_RETURN(WeightEstimate phase, EstimateWeights(p, keys.keys, wo));
  KEYANIM_ASSIGN_OR_RETURN(double phase_error, MeanError(rig, truth, poses, phase.weights));
  RenderCompareOptions ro;
  ro.grid = grid;
  ro.geometry = geometry;
  ro.rig_size = rig.Size();
  if (std::getenv("DUMP")) {  // DEBUG
    for (double pitch : {0.0, 33.0}) {
      Result<ViewFit> vf =
          FitViewAtKeys(rig.skeleton, rig.PelvisJoint(), pieces, poses, observed, ro);
      OrthoView v = vf->view;
      v.pitch_deg = pitch;
      v.yaw_deg = pitch == 0 ? 0 : v.yaw_deg;
      for (int k = 0; k < nc; ++k) {
        Result<Eigen::VectorXf> img = RenderBlend(rig.skeleton, rig.PelvisJoint(), pieces, poses,
                                                  Eigen::VectorXd::Unit(nc, k), v, ro);
        std::ofstream f("/tmp/render_dbg_" + std::to_string(int(pitch)) + "_" + std::to_string(k) +
                        ".pgm");
        f << "P2 " << grid.width << " " << grid.height * 2 << " 255\n";
        for (int i = 0; i < img->size(); ++i) f << int(255 * (*img)[i]) << " ";
        for (int i = 0; i < img->size(); ++i) f << int(255 * observed(keys.keys[k], i)) << " ";
        std::printf("dbg pitch %g scale %g key %d iou %g\n", pitch, v.scale, k,
                    SoftIoU(*img, observed.row(keys.keys[k]).transpose().cast<float>()));
      }
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  KEYANIM_ASSIGN_OR_RETURN(RenderCompareResult r,
                           RefineWeightsByRendering(rig.skeleton, rig.PelvisJoint(), pieces, poses,
                                                    observed, phase.weights, ro));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  KEYANIM_ASSIGN_OR_RETURN(double render_error, MeanError(rig, truth, poses, r.weights));
  std::printf(
      "| %s | %s | %d %s | %s | %.2f | %.2f | **%.2f** | %.2f | %.3f → %.3f | %.0f° / %.0f°, %.3f "
      "| "
      "%.2f s (%ld) |\n",
      clip.c_str(), source.c_str(), nc, FormatKeys(keys.keys).c_str(), ProxyGeometryName(geometry),
      floor.floor_deg(), phase_error, render_error, render_error / floor.floor_deg(),
      r.start_iou.mean(), r.refined_iou.mean(), r.view.view.yaw_deg, r.view.view.pitch_deg,
      r.view.key_iou, seconds, r.evaluations);
  std::fflush(stdout);
  return Status::Ok();
}

}  // namespace

void RenderRows(const std::string& clip, const std::string& source, const Rig& rig,
                const Clip& truth, const Eigen::MatrixXd& p, const Eigen::MatrixXd& observed,
                const CropGrid& grid, const std::vector<int>& key_counts) {
  Result<RigPieces> pieces = BuildRigPieces(rig);
  if (pieces.ok() && std::getenv("KEYANIM_RENDER_COUNTS")) {
    long t = 0;
    for (const JointPiece& q : pieces->pieces) t += q.triangles.rows();
    std::printf("triangles %ld ellipsoids %zu\n", t, pieces->ellipsoids.size());
  }
  for (int nc : key_counts)
    for (ProxyGeometry g : {ProxyGeometry::kPieces, ProxyGeometry::kEllipsoids}) {
      const Status s = pieces.ok()
                           ? RenderRow(clip, source, rig, *pieces, truth, p, observed, grid, nc, g)
                           : pieces.status();
      if (!s.ok())
        std::printf("| %s | %s | %d | %s | not measured (%s) | | | | | | | |\n", clip.c_str(),
                    source.c_str(), nc, ProxyGeometryName(g), s.message().c_str());
    }
}

}  // namespace keyanim
