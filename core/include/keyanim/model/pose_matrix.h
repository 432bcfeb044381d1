// Pose matrices as CSV: one row per frame, nr numeric columns (e.g. Euler
// angles in degrees), comma-separated. A first line holding any non-numeric
// field is a header and is skipped; blank lines are ignored. This is the
// `keyanim keys --reference POSES` format (docs/formats.md).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "keyanim/base/status.h"

namespace keyanim {

// NotFound for a missing file; DataLoss naming the file and line for a ragged
// row, a non-numeric or non-finite field, or no data rows.
Result<Eigen::MatrixXd> LoadPoseMatrixCsv(const std::string& path);

// Writes atomically, full double precision, with an optional header line
// (`columns` empty = no header).
Status SavePoseMatrixCsv(const std::string& path, const Eigen::MatrixXd& poses,
                         const std::vector<std::string>& columns = {});

}  // namespace keyanim
