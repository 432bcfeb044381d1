// `keyanim keys`: key selection, the key frames (0-based) of an analysis
// model chosen by one criterion (keys/select_keys.h), with the error against
// reference poses and the study's exhaustive statistics (fig. 4.7, tables
// 4.1-4.4) when asked; with --suggest, the frame where one more key would
// help most (keys/next_key.h), judged from the images alone.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "keyanim/app/key_model_fit.h"
#include "keyanim/app/messages.h"
#include "keyanim/base/status.h"
#include "keyanim/keys/select_keys.h"
#include "keyanim/model/key_model.h"

namespace keyanim::app {

// The most frames the condition search of `run` and `report` runs over: a
// clip with more distinct frames is searched over this many, evenly spread
// (keys/condition.h, max_candidates). 4 keys of 1,000 frames take ~4 s CPU;
// the exact search over 10,000 would not end and its Gram matrix is 800 MB.
inline constexpr int kMaxKeyCandidates = 1000;

enum class Trajectories {
  kRaw,       // the PCA projections as computed
  kFiltered,  // the Fourier-filtered ones
};
const char* TrajectoriesName(Trajectories trajectories);  // "raw" / "filtered"

// The default key criterion, chosen by docs/weights.md "Phase keys": with the
// default phase weights, keys spread evenly over the gait cycle give a lower
// error than the condition criterion's on 6 of 7 clips at 4 keys (mean 6.23 ->
// 5.48 deg, own segmentation), any key count in milliseconds, and with the
// suggested 5th key they beat the condition criterion's 5 keys on 6 of 7 clips.
// A clip without a gait period gets the condition criterion's keys, with a note.
inline constexpr KeyCriterion kDefaultKeyCriterion = KeyCriterion::kPhase;

struct KeysOptions {
  std::string model;
  int count = 4;
  KeyCriterion criterion = kDefaultKeyCriterion;
  KeyModelVariant variant = KeyModelVariant::kAffine;  // the study's is linear
  Trajectories trajectories = Trajectories::kRaw;
  std::string reference;  // POSES CSV (model/pose_matrix.h), optional
  bool stats = false;     // with reference: statistics per key count and the ranked tables
  int max_count = 8;      // largest key count of the statistics
  bool json = false;      // the answer as JSON (else text)
  // The next key: after `current` (0-based frames, as given; empty = the
  // `count` keys of `criterion`), the frame SuggestNextKey names for the
  // weights of `estimator` (the key model of `variant`, rbf or phase).
  bool suggest = false;
  std::vector<int> current;
  WeightSource estimator = kDefaultEstimator;
  // InvalidArgument: no model, stats without reference, max_count < 1,
  // current keys or an estimator other than the default without suggest.
  Status Validate() const;
};

struct KeysResult {
  std::vector<int> keys;  // 0-based frames (the current ones with --suggest)
  double condition = 0;
  int suggested = -1;              // the next key with suggest
  Eigen::VectorXd frame_residual;  // with suggest: n, each frame's doubt (next_key.h)
  Messages messages;               // the keys as text or JSON, with the statistics (kOutput)
};

// Errors (one line, naming the model or reference file): unreadable files,
// count outside [1, frames], a criterion that needs a reference without it,
// a singular key model.
Result<KeysResult> RunKeys(const KeysOptions& options);

}  // namespace keyanim::app
