#include "keyanim/weights/rendered_agreement.h"

#include <string>

#include "keyanim/weights/proxy_silhouette.h"

namespace keyanim {

Result<RenderedAgreement> ComputeRenderedAgreement(const Skeleton& skeleton, int pelvis,
                                                   const RigPieces& pieces, const KeyPoses& keys,
                                                   const Eigen::MatrixXd& observed,
                                                   const Eigen::MatrixXd& weights,
                                                   const RenderCompareOptions& options) {
  const int n = static_cast<int>(observed.rows()), k = keys.num_keys();
  if (weights.rows() != n || weights.cols() != k || !weights.allFinite())
    return InvalidArgument("rendered agreement: weights must be finite, " + std::to_string(n) +
                           " x " + std::to_string(k));
  RenderedAgreement out;
  KEYANIM_ASSIGN_OR_RETURN(out.view,
                           FitViewAtKeys(skeleton, pelvis, pieces, keys, observed, options));
  Eigen::MatrixXf residuals;
  if (options.key_residuals) {
    residuals.resize(observed.cols(), k);
    for (int kk = 0; kk < k; ++kk) {
      KEYANIM_ASSIGN_OR_RETURN(Eigen::VectorXf img,
                               RenderBlend(skeleton, pelvis, pieces, keys,
                                           Eigen::VectorXd::Unit(k, kk), out.view.view, options));
      residuals.col(kk) = observed.row(keys.key_frames[kk]).transpose().cast<float>() - img;
    }
  }
  out.agreement.resize(n);
  for (int f = 0; f < n; ++f) {
    const Eigen::VectorXd w = weights.row(f).transpose();
    KEYANIM_ASSIGN_OR_RETURN(Eigen::VectorXf img, RenderBlend(skeleton, pelvis, pieces, keys, w,
                                                              out.view.view, options));
    out.agreement[f] = SoftIoU(AddKeyResiduals(std::move(img), residuals, w),
                               observed.row(f).transpose().cast<float>());
  }
  return out;
}

}  // namespace keyanim
