// Cycle statistics of the predicted poses in the 10-parameter form.
#include <cmath>

#include "keyanim/cycles/cycles.h"

namespace keyanim {

Eigen::MatrixXd UnwrapDegreeColumns(const Eigen::MatrixXd& x, const std::vector<int>& cols) {
  Eigen::MatrixXd out = x;
  for (int c : cols)
    for (Eigen::Index t = 1; t < out.rows(); ++t)
      out(t, c) -= 360.0 * std::round((out(t, c) - out(t - 1, c)) / 360.0);
  return out;
}

Result<ParameterCycles> AnalyzeParameterCycles(const Eigen::MatrixXd& params,
                                               const std::vector<int>& key_frames,
                                               const Eigen::MatrixXd& locate, double fps,
                                               const CycleOptions& options) {
  const Eigen::Index nc = static_cast<Eigen::Index>(key_frames.size());
  if (params.cols() != 6 + nc)
    return InvalidArgument("parameter cycles: " + std::to_string(params.cols()) +
                           " columns, expected 6 + " + std::to_string(nc) + " keys");
  if (params.rows() != locate.rows())
    return InvalidArgument("parameter cycles: " + std::to_string(params.rows()) +
                           " frames of parameters, " + std::to_string(locate.rows()) +
                           " of the start curve");
  if (!params.allFinite()) return InvalidArgument("parameter cycles: non-finite parameters");
  ParameterCycles out;
  out.columns = {"tx", "ty", "tz", "rx_deg", "ry_deg", "rz_deg"};
  for (int k : key_frames) out.columns.push_back("w_key" + std::to_string(k));
  CycleOptions o = options;
  o.num_dims = 0;
  o.standardize_period = true;
  KEYANIM_ASSIGN_OR_RETURN(out.analysis,
                           AnalyzeCycles(UnwrapDegreeColumns(params, {3, 4, 5}), locate, fps, o));
  return out;
}

}  // namespace keyanim
