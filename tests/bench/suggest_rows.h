// The next-key rows of the weight ablation (weights_ablation --suggest
// agreement|agreement-phase|agreement-render; docs/weights.md "The next key"):
// the rendered agreement's suggestions (keys/agreement_next_key.h,
// weights/rendered_agreement.h) against today's silhouette-residual
// suggestion (keys/next_key.h) and the condition criterion's 5 keys.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "keyanim/anim/clip.h"
#include "keyanim/rig/rig.h"

namespace keyanim {

// The Markdown header of the table `mode` prints.
void PrintSuggestHeader(const std::string& mode);

// The next key from the rendered agreement (keys/agreement_next_key.h,
// weights/rendered_agreement.h) against today's silhouette-residual
// suggestion (keys/next_key.h) and the condition criterion's 5 keys `k5`,
// after the 4 keys `k4` (labelled `base`), phase weights, the truth's poses at
// the keys. Prints one Markdown row: each suggestion's 5th key and the
// phase estimator's error with it, the oracle's 5th, the agreement's mean
// and the seconds the agreements took.
void AgreementSuggestRow(const std::string& clip, const std::string& source,
                         const std::string& base, const Rig& rig, const Clip& truth,
                         const Eigen::MatrixXd& p, const Eigen::MatrixXd& observed,
                         const std::vector<int>& k4, const std::vector<int>& k5);

// The same with the render estimator (phase weights refined by rendering,
// render_compare.h) for the agreement and every error: today's suggestion and
// the gap rule's 5th key against the condition criterion's 5 keys. One
// Markdown row with the seconds the row took (5 refinements).
void RenderSuggestRow(const std::string& clip, const std::string& source, const Rig& rig,
                      const Clip& truth, const Eigen::MatrixXd& p, const Eigen::MatrixXd& observed,
                      const std::vector<int>& k4, const std::vector<int>& k5);

}  // namespace keyanim
