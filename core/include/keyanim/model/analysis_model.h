// The analysis of a clip's silhouettes (docs/method.md §3-4): mean image,
// principal components, energy curve, raw and Fourier-filtered trajectories.
// This is what `keyanim analyze` writes and `keyanim keys` reads.
//
// File format (docs/formats.md, "model file"): MODEL is a JSON header
// (format "keyanim-analysis-model", version 1, sizes, options, per-array
// shape and byte offset) plus MODEL's stem + ".bin" beside it holding every
// array as float64 little-endian, column-major. Both are written atomically
// (the .bin first), so a reader never sees a half-written model.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/model/fourier.h"
#include "keyanim/model/frame_rows.h"
#include "keyanim/model/pca.h"
#include "keyanim/video/silhouettes.h"

namespace keyanim {

struct Image;

struct AnalysisOptions {
  PcaOptions pca;
  bool fourier_filter = true;  // false: no filtered trajectories are stored
  FourierOptions fourier;
  Status Validate() const;
};

struct AnalysisModel {
  int width = 0, height = 0;             // silhouette size in pixels, p = width * height
  int num_frames = 0;                    // n
  double fps = 0.0;                      // frame rate of the source clip when known, else 0
  std::string source_folder;             // as given to analyze
  std::vector<std::string> frame_files;  // n file names (no folder), frame order
  AnalysisOptions options;

  Eigen::VectorXd mean_image;             // p, row-major pixels, values in [0, 1]
  Eigen::MatrixXd components;             // p x nv, orthonormal columns
  Eigen::VectorXd eigenvalues;            // r (all non-degenerate), decreasing
  Eigen::VectorXd energy_curve;           // r, cumulative fraction
  double energy_kept = 0.0;               // energy_curve(nv - 1)
  Eigen::MatrixXd trajectories;           // n x nv, projections of the centred frames
  Eigen::MatrixXd filtered_trajectories;  // n x nv, or empty when not filtered
  Eigen::VectorXd filter_energy_kept;     // nv (the study's r per component), or empty
  double filter_total_energy_kept = 0.0;  // r over all components (0 when not filtered)

  int num_components() const { return static_cast<int>(components.cols()); }
  // The key model's P: the raw trajectories by default (they measure better on the
  // horse_breed_gallop_plate protocol, docs/formats.md); the filtered ones when asked and present.
  const Eigen::MatrixXd& KeyProjections(bool prefer_filtered = false) const {
    return prefer_filtered && filtered_trajectories.size() ? filtered_trajectories : trajectories;
  }
  // Consistent shapes, finite values; InvalidArgument naming the field.
  Status Validate() const;
};

// The silhouettes as the PCA's input: n x (width * height), row i = frame i,
// pixel values / 255 in [0, 1] (the same numbers the PNGs on disk give).
// 8 n p bytes: SilhouetteRows is the same input without the copy.
Eigen::MatrixXd SilhouetteMatrix(const Silhouettes& silhouettes);
// The same frames as a view of the silhouettes' bytes (no copy; `silhouettes`
// must outlive the view and stay unchanged; every image width * height bytes,
// as Silhouettes::Validate checks).
FrameRows SilhouetteRows(const Silhouettes& silhouettes);

// PCA (+ filter) of `frames` (n x p, row i = frame i, values in [0, 1]).
Result<AnalysisModel> AnalyzeFrames(const Eigen::MatrixXd& frames, int width, int height,
                                    const AnalysisOptions& options = {});
// The same of 8-bit frames (ComputePca's FrameRows overload): bit-identical to
// AnalyzeFrames(frames.ToMatrix(), ...) up to kDensePcaMaxFrames frames; longer
// clips need no n x p matrix of doubles (the model's own arrays are p x nv and
// n x nv).
Result<AnalysisModel> AnalyzeFrames(const FrameRows& frames, int width, int height,
                                    const AnalysisOptions& options = {});

// The silhouette PNGs of `folder`: `folder/silhouettes/*.png` when that
// sub-folder exists, else `folder/*.png`, sorted by name, read as 8-bit grey
// and scaled to [0, 1]. Holds the images as bytes (p per frame) and analyses
// them as FrameRows. NotFound for no images; InvalidArgument naming the
// first file whose size differs.
Result<AnalysisModel> AnalyzeSilhouetteFolder(const std::string& folder,
                                              const AnalysisOptions& options = {});

// The .bin path of a model path: "a/model.json" -> "a/model.bin", "a/m" -> "a/m.bin".
std::string ModelArraysPath(const std::string& model_path);

Status SaveAnalysisModel(const std::string& path, const AnalysisModel& model);
// NotFound / DataLoss (bad JSON, wrong format or version, truncated .bin,
// inconsistent shapes) name the file.
Result<AnalysisModel> LoadAnalysisModel(const std::string& path);

}  // namespace keyanim
