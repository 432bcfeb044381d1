// The analysis and key-selection commands (`keyanim analyze`, `keyanim keys`),
// one implementation each, shared by the CLI and any other host.
#pragma once

#include <string>

#include "keyanim/base/status.h"

namespace keyanim {

struct AnalyzeCommandOptions {
  std::string silhouettes_dir;  // DIR/silhouettes/*.png or DIR/*.png
  std::string out;              // MODEL (.json; arrays in MODEL's stem + .bin)
  double energy = 0.95;
  int min_components = 0;
  bool no_filter = false;
  bool quiet = false;
};
Status RunAnalyzeCommand(const AnalyzeCommandOptions& options);

struct KeysCommandOptions {
  std::string model;
  int count = 4;
  std::string criterion = "condition";  // condition | spline | cluster | optimal
  std::string variant = "affine";       // linear | affine (the study's is linear)
  std::string trajectories = "raw";     // raw | filtered
  std::string reference;                // POSES CSV (model/pose_matrix.h), optional
  bool stats = false;
  int max_count = 8;
  bool json = false;
  bool quiet = false;
};
// The keys (0-based frames) as text or JSON, with the --stats tables: what
// `keyanim keys` prints. Errors (one line, naming the model or reference
// file): unreadable files, --count outside [1, frames], a criterion that
// needs --reference without it, a singular key model.
Result<std::string> KeysCommandText(const KeysCommandOptions& options);
// Prints KeysCommandText() on stdout.
Status RunKeysCommand(const KeysCommandOptions& options);

}  // namespace keyanim
