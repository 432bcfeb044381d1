#include "suggest_rows.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <utility>

#include "ablation_support.h"
#include "keyanim/anim/key_poses.h"
#include "keyanim/keys/agreement_next_key.h"
#include "keyanim/keys/next_key.h"
#include "keyanim/model/key_model.h"
#include "keyanim/rig/build_pieces.h"
#include "keyanim/weights/render_compare.h"
#include "keyanim/weights/rendered_agreement.h"
#include "keyanim/weights/weight_estimator.h"

namespace keyanim {

void PrintSuggestHeader(const std::string& mode) {
  if (mode == "agreement-render") {
    std::printf(
        "| clip | source | 4 condition keys | render error | residual 5th | error | gap 5th | "
        "error | 5 condition keys: error | time |\n|---|---|---|---|---|---|---|---|---|---|\n");
    return;
  }
  std::printf(
      "| clip | source | 4 keys | error | residual 5th | error | lowest 5th | error | reach 5th | "
      "error | gap 5th | error | without key residuals: lowest 5th | error | reach 5th | error | "
      "gap 5th | error | 5 condition keys: error | oracle 5th | error | agreement (without) | "
      "time |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
      "---|---|---|\n");
}

namespace {

// Phase-estimator error with `keys` (the truth's poses at them); 1e9 on failure.
double PhaseKeyError(const Rig& rig, const Clip& truth, const Eigen::MatrixXd& p,
                     const std::vector<int>& keys) {
  Result<KeyPoses> poses = KeyPosesFromClip(truth, keys, nullptr, "truth");
  WeightEstimatorOptions wo;
  wo.estimator = WeightEstimator::kPhase;
  Result<WeightEstimate> w = EstimateWeights(p, keys, wo);
  if (!poses.ok() || !w.ok()) return 1e9;
  Result<double> e = MeanError(rig, truth, *poses, w->weights);
  return e.ok() ? *e : 1e9;
}

Status AgreementSuggestRowOrError(const std::string& clip, const std::string& source,
                                  const std::string& base, const Rig& rig, const Clip& truth,
                                  const Eigen::MatrixXd& p, const Eigen::MatrixXd& observed,
                                  const std::vector<int>& k4, const std::vector<int>& k5) {
  KEYANIM_ASSIGN_OR_RETURN(RigPieces pieces, BuildRigPieces(rig));
  KEYANIM_ASSIGN_OR_RETURN(KeyPoses poses, KeyPosesFromClip(truth, k4, nullptr, clip));
  WeightEstimatorOptions wo;
  wo.estimator = WeightEstimator::kPhase;
  KEYANIM_ASSIGN_OR_RETURN(WeightEstimate w4, EstimateWeights(p, k4, wo));
  RenderCompareOptions ro;
  ro.rig_size = rig.Size();
  const auto t0 = std::chrono::steady_clock::now();
  KEYANIM_ASSIGN_OR_RETURN(RenderedAgreement with_res,
                           ComputeRenderedAgreement(rig.skeleton, rig.PelvisJoint(), pieces, poses,
                                                    observed, w4.weights, ro));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ro.key_residuals = false;
  KEYANIM_ASSIGN_OR_RETURN(RenderedAgreement raw,
                           ComputeRenderedAgreement(rig.skeleton, rig.PelvisJoint(), pieces, poses,
                                                    observed, w4.weights, ro));
  NextKeyOptions no;
  no.estimator = wo;
  KEYANIM_ASSIGN_OR_RETURN(NextKeySuggestion today, SuggestNextKey(p, k4, no));
  std::vector<int> frames = {today.frame};
  for (const RenderedAgreement* a : {&with_res, &raw})
    for (AgreementKeyRule rule :
         {AgreementKeyRule::kLowest, AgreementKeyRule::kReach, AgreementKeyRule::kGap}) {
      AgreementKeyOptions ao;
      ao.rule = rule;
      ao.estimator = wo;
      if (a == &raw) ao.reference = raw.view.key_iou;
      KEYANIM_ASSIGN_OR_RETURN(AgreementKeySuggestion s,
                               SuggestKeyByAgreement(a->agreement, p, k4, ao));
      frames.push_back(s.frame);
    }
  const double e5 = PhaseKeyError(rig, truth, p, k5);
  std::vector<int> ks = k4;
  ks.push_back(0);
  std::string cells;
  for (int c : frames) {
    ks.back() = c;
    const double e = PhaseKeyError(rig, truth, p, ks);
    cells += fmt::format(" {} | {:.2f}{} |", c, e, e < e5 ? " ✓" : "");
  }
  double oracle = 1e9;
  int oracle_frame = -1;
  for (int c = 0; c < p.rows(); ++c) {
    if (std::find(k4.begin(), k4.end(), c) != k4.end()) continue;
    ks.back() = c;
    const double e = PhaseKeyError(rig, truth, p, ks);
    if (e < oracle) oracle = e, oracle_frame = c;
  }
  std::printf("| %s | %s | %s %s | %.2f |%s %.2f | %d | %.2f | %.3f (%.3f) | %.2f s |\n",
              clip.c_str(), source.c_str(), base.c_str(), FormatKeys(k4).c_str(),
              PhaseKeyError(rig, truth, p, k4), cells.c_str(), e5, oracle_frame, oracle,
              with_res.agreement.mean(), raw.agreement.mean(), seconds);
  std::fflush(stdout);
  return Status::Ok();
}

// The render estimator's weights (phase weights refined by rendering) and
// its error with `keys`.
Result<std::pair<Eigen::MatrixXd, double>> RenderKeyError(const Rig& rig, const RigPieces& pieces,
                                                          const Clip& truth,
                                                          const Eigen::MatrixXd& p,
                                                          const Eigen::MatrixXd& observed,
                                                          const std::vector<int>& keys) {
  KEYANIM_ASSIGN_OR_RETURN(KeyPoses poses, KeyPosesFromClip(truth, keys, nullptr, "truth"));
  WeightEstimatorOptions wo;
  wo.estimator = WeightEstimator::kPhase;
  KEYANIM_ASSIGN_OR_RETURN(WeightEstimate w, EstimateWeights(p, keys, wo));
  RenderCompareOptions ro;
  ro.rig_size = rig.Size();
  KEYANIM_ASSIGN_OR_RETURN(RenderCompareResult r,
                           RefineWeightsByRendering(rig.skeleton, rig.PelvisJoint(), pieces, poses,
                                                    observed, w.weights, ro));
  KEYANIM_ASSIGN_OR_RETURN(double e, MeanError(rig, truth, poses, r.weights));
  return std::make_pair(r.weights, e);
}

Status RenderSuggestRowOrError(const std::string& clip, const std::string& source, const Rig& rig,
                               const Clip& truth, const Eigen::MatrixXd& p,
                               const Eigen::MatrixXd& observed, const std::vector<int>& k4,
                               const std::vector<int>& k5) {
  KEYANIM_ASSIGN_OR_RETURN(RigPieces pieces, BuildRigPieces(rig));
  const auto t0 = std::chrono::steady_clock::now();
  KEYANIM_ASSIGN_OR_RETURN(auto r4, RenderKeyError(rig, pieces, truth, p, observed, k4));
  KEYANIM_ASSIGN_OR_RETURN(KeyPoses poses, KeyPosesFromClip(truth, k4, nullptr, clip));
  RenderCompareOptions ro;
  ro.rig_size = rig.Size();
  KEYANIM_ASSIGN_OR_RETURN(RenderedAgreement a,
                           ComputeRenderedAgreement(rig.skeleton, rig.PelvisJoint(), pieces, poses,
                                                    observed, r4.first, ro));
  WeightEstimatorOptions wo;
  wo.estimator = WeightEstimator::kPhase;
  AgreementKeyOptions ao;
  ao.estimator = wo;
  KEYANIM_ASSIGN_OR_RETURN(AgreementKeySuggestion gap,
                           SuggestKeyByAgreement(a.agreement, p, k4, ao));
  NextKeyOptions no;
  no.estimator = wo;
  KEYANIM_ASSIGN_OR_RETURN(NextKeySuggestion today, SuggestNextKey(p, k4, no));
  KEYANIM_ASSIGN_OR_RETURN(auto r5, RenderKeyError(rig, pieces, truth, p, observed, k5));
  std::string cells;
  for (int c : {today.frame, gap.frame}) {
    std::vector<int> ks = k4;
    ks.push_back(c);
    KEYANIM_ASSIGN_OR_RETURN(auto rc, RenderKeyError(rig, pieces, truth, p, observed, ks));
    cells += fmt::format(" {} | {:.2f}{} |", c, rc.second, rc.second < r5.second ? " ✓" : "");
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("| %s | %s | %s | %.2f |%s %.2f | %.1f s |\n", clip.c_str(), source.c_str(),
              FormatKeys(k4).c_str(), r4.second, cells.c_str(), r5.second, seconds);
  std::fflush(stdout);
  return Status::Ok();
}

}  // namespace

void RenderSuggestRow(const std::string& clip, const std::string& source, const Rig& rig,
                      const Clip& truth, const Eigen::MatrixXd& p, const Eigen::MatrixXd& observed,
                      const std::vector<int>& k4, const std::vector<int>& k5) {
  const Status s = RenderSuggestRowOrError(clip, source, rig, truth, p, observed, k4, k5);
  if (!s.ok())
    std::printf("| %s | %s | not measured (%s) |\n", clip.c_str(), source.c_str(),
                s.message().c_str());
}

void AgreementSuggestRow(const std::string& clip, const std::string& source,
                         const std::string& base, const Rig& rig, const Clip& truth,
                         const Eigen::MatrixXd& p, const Eigen::MatrixXd& observed,
                         const std::vector<int>& k4, const std::vector<int>& k5) {
  const Status s = AgreementSuggestRowOrError(clip, source, base, rig, truth, p, observed, k4, k5);
  if (!s.ok())
    std::printf("| %s | %s | %s | not measured (%s) |\n", clip.c_str(), source.c_str(),
                base.c_str(), s.message().c_str());
}

}  // namespace keyanim
