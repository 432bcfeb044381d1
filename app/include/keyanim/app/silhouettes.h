// `keyanim silhouettes`: segmentation of the animal in a video or image
// folder -> DIR/silhouettes/%04d.png (blurred, the PCA's input),
// DIR/masks/%04d.png (full-frame masks, 255 = animal), DIR/silhouettes.json
// (docs/formats.md, with each frame's confidence). All or nothing: the files
// are built in a staging folder and moved into DIR at the end.
#pragma once

#include <string>
#include <vector>

#include "keyanim/app/frame_size.h"
#include "keyanim/app/messages.h"
#include "keyanim/app/segmentation_hints.h"
#include "keyanim/base/progress.h"
#include "keyanim/base/status.h"
#include "keyanim/video/silhouettes.h"

namespace keyanim::app {

// A tracked frame whose mask overlaps its predecessor's (moved by the flow)
// less than this is a drop-out filled from the previous frame or an abrupt
// change: the command warns about such frames and the viewer flags them.
inline constexpr double kLowSilhouetteConfidence = 0.5;

struct SilhouettesOptions {
  std::string input;  // video file or image folder
  std::string out;    // output folder
  SilhouetteMethod method = SilhouetteMethod::kAuto;
  std::string background;     // background image (default: background.png beside the input)
  FrameSize size = {96, 48};  // silhouette size, pixels
  std::string truth;          // folder of exact masks %04d.png: per-frame / mean IoU
  std::string color;          // colour hint "B,G,R" (method color)
  std::string pixel;          // pixel hint "X,Y" of frame 0 (method color)
  int threshold = -1;         // foreground threshold, 1..254 (-1: library defaults)
  int threads = 0;            // segmenting threads (0: one per core)
  double sigma = -1;          // blur sigma in output pixels (-1: library default)
  SegmentationHints hints;    // a prompt, the user's masks, the learned model
  bool json = false;          // the summary as JSON
  // InvalidArgument for a malformed hint, size or threshold, no input or out.
  Status Validate() const;
};

struct SilhouettesResult {
  Silhouettes silhouettes;
  std::vector<double> iou;  // per frame against `truth` (empty without)
  // The summary (kInfo) or JSON (kOutput), a low-confidence warning (kInfo),
  // the IoU lines (kOutput).
  Messages messages;
};

// What `silhouettes` and `run` both tell the user of a clip's silhouettes
// (kInfo): the summary line ("silhouettes: N frames, method M, ... -> out"),
// what auto picked and why, and the low-confidence warning.
void AddSilhouetteMessages(const Silhouettes& s, const std::string& out, Messages* messages);

// Creates `dir`/masks and returns the sink that writes each frame's full-frame
// mask there as %04d.png (core's MaskFileName), as both commands lay it out.
// IoError naming the folder when it cannot be created.
Result<MaskSink> MaskFolderWriter(const std::string& dir);

// The extraction's errors name the file and frame; nothing is left of a failed run.
Result<SilhouettesResult> RunSilhouettes(const SilhouettesOptions& options,
                                         const ProgressFn& progress = {});

}  // namespace keyanim::app
