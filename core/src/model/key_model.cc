#include "keyanim/model/key_model.h"

#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <string>

namespace keyanim {

const char* KeyModelVariantName(KeyModelVariant variant) {
  return variant == KeyModelVariant::kAffine ? "affine" : "linear";
}

Result<KeyModelVariant> ParseKeyModelVariant(const std::string& name) {
  if (name == "linear") return KeyModelVariant::kLinear;
  if (name == "affine") return KeyModelVariant::kAffine;
  return InvalidArgument("unknown key model variant '" + name + "' (expected linear or affine)");
}

Status KeyModelOptions::Validate() const {
  if (num_columns < 0) return InvalidArgument("key model: num_columns must be >= 0");
  if (!(max_condition > 1.0)) return InvalidArgument("key model: max_condition must be > 1");
  if (!(affine_constant > 0.0) || !std::isfinite(affine_constant))
    return InvalidArgument("key model: affine_constant must be a positive number");
  return Status::Ok();
}

Result<Eigen::MatrixXd> KeyDesignMatrix(const Eigen::MatrixXd& projections, int num_keys,
                                        const KeyModelOptions& options) {
  KEYANIM_RETURN_IF_ERROR(options.Validate());
  if (num_keys < 1) return InvalidArgument("key model: need at least 1 key");
  const int m = options.num_columns > 0 ? options.num_columns : num_keys;
  const bool affine = options.variant == KeyModelVariant::kAffine;
  const int components = affine ? m - 1 : m;
  if (components > projections.cols())
    return FailedPrecondition(
        std::to_string(num_keys) + " " + KeyModelVariantName(options.variant) + " keys need " +
        std::to_string(components) + " components, the model has " +
        std::to_string(projections.cols()) + " (analyze with a higher --energy)");
  if (components < 0 || m < 1) return InvalidArgument("key model: no columns");
  Eigen::MatrixXd q(projections.rows(), m);
  q.leftCols(components) = projections.leftCols(components);
  if (affine) q.col(m - 1).setConstant(options.affine_constant);
  return q;
}

std::string FormatKeys(const std::vector<int>& keys) {
  std::string s = "{";
  for (size_t i = 0; i < keys.size(); ++i) s += (i ? ", " : "") + std::to_string(keys[i]);
  return s + "}";
}

Status ValidateKeys(const std::vector<int>& keys, int num_frames) {
  if (keys.empty()) return InvalidArgument("no keys given");
  if (static_cast<int>(keys.size()) > num_frames)
    return InvalidArgument(std::to_string(keys.size()) + " keys but only " +
                           std::to_string(num_frames) + " frames");
  std::vector<char> seen(num_frames, 0);
  for (int k : keys) {
    if (k < 0 || k >= num_frames)
      return InvalidArgument("key " + std::to_string(k) + " out of range (" +
                             std::to_string(num_frames) + " frames, 0-based: 0.." +
                             std::to_string(num_frames - 1) + ")");
    if (seen[k])
      return InvalidArgument("key " + std::to_string(k) + " repeated in " + FormatKeys(keys));
    seen[k] = 1;
  }
  return Status::Ok();
}

double ConditionNumber(const Eigen::MatrixXd& a) {
  if (a.size() == 0) return std::numeric_limits<double>::infinity();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a);
  const Eigen::VectorXd& s = svd.singularValues();
  const double smin = s(s.size() - 1);
  if (!(smin > 0.0)) return std::numeric_limits<double>::infinity();
  return s(0) / smin;
}

Eigen::MatrixXd SelectRows(const Eigen::MatrixXd& reference, const std::vector<int>& keys) {
  Eigen::MatrixXd out(keys.size(), reference.cols());
  for (size_t i = 0; i < keys.size(); ++i) out.row(i) = reference.row(keys[i]);
  return out;
}

static std::string Sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g", v);
  return buf;
}

Result<KeyWeights> ComputeKeyWeights(const Eigen::MatrixXd& projections,
                                     const std::vector<int>& keys, const KeyModelOptions& options) {
  KEYANIM_RETURN_IF_ERROR(ValidateKeys(keys, static_cast<int>(projections.rows())));
  if (!projections.allFinite()) return InvalidArgument("key model: projections contain NaN");
  KeyWeights out;
  out.keys = keys;
  KEYANIM_ASSIGN_OR_RETURN(out.design,
                           KeyDesignMatrix(projections, static_cast<int>(keys.size()), options));
  const Eigen::MatrixXd qk = SelectRows(out.design, keys);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(qk, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  const double smin = s(s.size() - 1);
  out.condition = smin > 0.0 ? s(0) / smin : std::numeric_limits<double>::infinity();
  if (!(out.condition <= options.max_condition))
    return FailedPrecondition("key set " + FormatKeys(keys) + " is singular (condition number " +
                              Sci(out.condition) + ", limit " + Sci(options.max_condition) + ")");
  // Pseudo-inverse V Σ⁻¹ Uᵀ; every singular value is > 0 after the check above.
  out.inverse = svd.matrixV() * s.cwiseInverse().asDiagonal() * svd.matrixU().transpose();
  out.weights = out.design * out.inverse;
  return out;
}

Result<KeyPrediction> PredictPoses(const Eigen::MatrixXd& projections, const std::vector<int>& keys,
                                   const Eigen::MatrixXd& key_poses,
                                   const KeyModelOptions& options) {
  if (key_poses.rows() != static_cast<Eigen::Index>(keys.size()))
    return InvalidArgument("key model: " + std::to_string(keys.size()) + " keys but " +
                           std::to_string(key_poses.rows()) + " key poses");
  if (!key_poses.allFinite()) return InvalidArgument("key model: key poses contain NaN");
  KeyPrediction out;
  KEYANIM_ASSIGN_OR_RETURN(out.weights, ComputeKeyWeights(projections, keys, options));
  out.mapping = out.weights.inverse * key_poses;
  out.poses = out.weights.weights * key_poses;
  return out;
}

Result<double> PoseError(const Eigen::MatrixXd& predicted, const Eigen::MatrixXd& reference) {
  if (predicted.rows() != reference.rows() || predicted.cols() != reference.cols())
    return InvalidArgument("pose error: predicted is " + std::to_string(predicted.rows()) + " x " +
                           std::to_string(predicted.cols()) + ", reference is " +
                           std::to_string(reference.rows()) + " x " +
                           std::to_string(reference.cols()));
  return (predicted - reference).cwiseAbs().sum();
}

Result<double> MeanAbsPoseError(const Eigen::MatrixXd& predicted,
                                const Eigen::MatrixXd& reference) {
  KEYANIM_ASSIGN_OR_RETURN(double err, PoseError(predicted, reference));
  if (predicted.size() == 0) return InvalidArgument("pose error: empty matrices");
  return err / static_cast<double>(predicted.size());
}

}  // namespace keyanim
