// Shared pieces of the weight ablation (weights_ablation.cc): the binary
// matrix cache, and the render-and-compare rows (docs/weights.md).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "keyanim/anim/clip.h"
#include "keyanim/anim/key_poses.h"
#include "keyanim/rig/rig.h"
#include "keyanim/weights/render_compare.h"

namespace keyanim {

// A clip's rig and its ground truth resampled to the video's frames (n set
// to the frame count), from clip.json and ../rigs/<animal>/.
struct ClipTruth {
  Rig rig;
  Clip truth;
};
Result<ClipTruth> LoadTruth(const std::filesystem::path& clip_dir, int* n);

// The condition criterion's nc keys (affine key model) of the n x c
// projections `p`, cached in `cache` as <tag>.keys<nc>.bin.
Result<std::vector<int>> ConditionKeys(const Eigen::MatrixXd& p, int nc, const std::string& tag,
                                       const std::filesystem::path& cache);

// Mean joint error (degrees, quaternion blend) of the key poses blended with `w` (n x K).
Result<double> MeanError(const Rig& rig, const Clip& truth, const KeyPoses& poses,
                         const Eigen::MatrixXd& w);

// Raw int64 rows, int64 cols, then column-major doubles. LoadMatrix refuses
// sizes outside 1..100000.
bool SaveMatrix(const std::string& path, const Eigen::MatrixXd& m);
bool LoadMatrix(const std::string& path, Eigen::MatrixXd* m);

// The ablation's data of one clip folder and source ("exact": the masks
// through background subtraction against black; "own": keyanim's own
// segmentation of clip.mp4, as keyanim study), cached in `cache`: every
// non-degenerate component's projections (n x c), and the observed crops
// (n x W*H, SilhouetteOptions' default 96 x 48, blur 1.5).
Result<Eigen::MatrixXd> Projections(const std::filesystem::path& clip_dir,
                                    const std::string& source, const std::filesystem::path& cache);
Result<Eigen::MatrixXd> Crops(const std::filesystem::path& clip_dir, const std::string& source,
                              const std::filesystem::path& cache);

// Per key count: the phase criterion's keys (keys/phase_keys.h), the truth's
// poses at them, the span floor, the phase estimator's error and the
// render-and-compare refinement's (started from and pulled towards the phase
// weights), with the per-frame soft IoU before and after and the seconds the
// refinement took. `p` n x c PCA projections, `observed` n x (W*H) crops.
// `options` gives the weight search's settings (grid and rig size are set
// here). self_rendered: the observations are replaced by the truth's frames
// drawn by the generator itself (view fitted on the real crops), to separate
// the method from the generator's mismatch. Prints one Markdown row per key
// count and proxy geometry.
void RenderRows(const std::string& clip, const std::string& source, const Rig& rig,
                const Clip& truth, const Eigen::MatrixXd& p, const Eigen::MatrixXd& observed,
                const CropGrid& grid, const std::vector<int>& key_counts,
                const std::vector<ProxyGeometry>& geometries, RenderCompareOptions options,
                bool self_rendered = false);

}  // namespace keyanim
