// Silhouettes from video (docs/method.md §2): segment the animal in every
// frame, clean the mask, crop it around its centre of gravity at one size for
// the whole clip, binarise, Gaussian-blur. The result feeds the PCA.
//
// Coordinates: source pixels, origin at the top-left corner of the frame,
// x to the right, y down; a pixel (x, y) covers [x, x+1) x [y, y+1), so a
// pixel's centre is (x + 0.5, y + 0.5).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "keyanim/base/progress.h"
#include "keyanim/base/status.h"
#include "keyanim/video/image.h"
#include "keyanim/video/prompt.h"

namespace keyanim {

enum class SilhouetteMethod {
  kAuto,        // background.png next to the video -> kBackground (given image);
                // else the camera moves -> kPan; else kBackground (median)
  kColor,       // k-means colour clustering, the animal's cluster picked automatically
  kBackground,  // fixed camera: subtract a given background or the per-pixel median
  kPan,         // panning camera: per-frame translation, background mosaic, subtraction
  kLearned,     // learned saliency (ISNet, scripts/setup_learned.sh) tracked frame to frame
  kGrabCut,     // GrabCut seeded by the prompt, propagated by optical flow (no model)
  kMasks,       // the masks were given (SilhouetteOptions::masks_dir)
};

// "auto", "color", "background", "pan", "learned", "grabcut", "masks".
std::string MethodName(SilhouetteMethod method);
// Parses the names above; InvalidArgument otherwise.
Result<SilhouetteMethod> ParseMethod(const std::string& name);

// Called once per frame, in order, with the full-frame cleaned mask
// (frame-sized, channels 1, 0 or 255 = animal). An error aborts the job.
using MaskSink = std::function<Status(int frame, const Image& mask)>;

struct SilhouetteOptions {
  SilhouetteMethod method = SilhouetteMethod::kAuto;
  // Output silhouette size in pixels (the study: 94 x 40).
  int width = 96;
  int height = 48;
  // Gaussian blur of the binary crop, standard deviation in output pixels.
  double blur_sigma = 1.5;
  // The crop box is the largest extent of the mask around its centroid over
  // the whole clip, grown by this fraction on each side, then widened (never
  // shrunk) to the output's aspect ratio.
  double margin = 0.1;
  // Background image for kBackground. Empty: `background.png` in the video's
  // folder (an image folder's parent) if it exists, else the per-pixel median.
  std::string background_path;
  // kColor: number of k-means clusters, and an optional hint of the animal:
  // a BGR colour (hint_color[0] >= 0) or a pixel of frame 0 (hint_x >= 0).
  int color_clusters = 4;
  int hint_color[3] = {-1, -1, -1};
  int hint_x = -1, hint_y = -1;
  // Background subtraction: a pixel is foreground when its largest
  // per-channel absolute difference to the background exceeds this (0..255).
  int diff_threshold = 20;
  // Fixed camera: the threshold where the background is quiet. The clip's
  // frames teach a per-pixel noise floor first (where the video shows the
  // background differently from the given image: a codec-smeared horizon),
  // and a pixel is foreground when its difference exceeds
  // max(quiet_threshold, noise floor + 3); the first look at the frames
  // uses diff_threshold. Pan: the threshold against the mosaic (a median of
  // many registered frames, no noise floor). 0: diff_threshold everywhere,
  // no noise floor.
  int quiet_threshold = 16;
  // Treat darker-but-same-colour pixels as cast shadows (background).
  bool suppress_shadows = false;
  // A cleaned mask smaller than this fraction of the frame is "no animal".
  double min_area_fraction = 0.0005;
  // Holes (background regions enclosed by the mask) smaller than this
  // fraction of the mask's area are filled.
  double max_hole_fraction = 0.01;
  // Frames sampled (evenly over the clip) for the median background / mosaic:
  // between n and 2n - 1 are kept. 3..127. (On the pan clips 32 and 48 give
  // the same mean IoU within 0.007 either way; 32 halves the mosaic's work
  // on clips of 64 to 95 frames.)
  int background_samples = 32;
  // kAuto: a camera moving more than this many pixels over the clip is a pan.
  double pan_min_motion_px = 2.0;
  // Two-pass methods (median, pan) keep decoded frames up to this many bytes
  // instead of decoding twice; longer clips are re-opened and decoded again
  // (one whose container announces more frames than fit is not cached at all).
  int64_t frame_cache_bytes = int64_t{256} << 20;
  // Threads segmenting frames (and building the mosaic), besides the one
  // decoding ahead. 0: one per core. The result does not depend on it.
  int num_threads = 0;
  // --- Tracked methods (kLearned, kGrabCut) and imported masks
  // (frame_mask_silhouettes.h). A prompt picks the animal (kGrabCut needs one).
  SilhouettePrompt prompt;
  // Non-empty: the masks are read from DIR/%04d.png (0/255, a palette PNG
  // whose non-zero indices are the animal, or an alpha channel) instead of
  // segmenting; the method is then ignored.
  std::string masks_dir;
  // kLearned: the ONNX model ("" = DefaultSaliencyModelPath()) and its
  // input's longer side in pixels for a box prompt's region (a multiple of
  // 64, 64..1024; 0 = the default, 512). Without a box the model searches
  // the whole frame at 1024.
  std::string model_path;
  int learned_size = 0;
  // kLearned: keep the saliency maps between runs, in saliency_cache_dir
  // ("" = KeyanimCacheDir()).
  bool saliency_cache = true;
  std::string saliency_cache_dir;
  // Optional: receives every frame's full-frame mask, in frame order, on the
  // calling thread. Method auto without a prompt calls it only once it knows
  // which method's masks it keeps (after the whole clip; none on an error).
  MaskSink on_mask;

  // InvalidArgument naming the bad field.
  Status Validate() const;
};

// One frame's measurements, in source pixels.
struct SilhouetteFrame {
  double centroid_x = 0, centroid_y = 0;  // mask's centre of gravity
  int box_x = 0, box_y = 0;               // mask's bounding box (top-left)
  int box_width = 0, box_height = 0;
  int64_t area = 0;  // mask pixels
  // Camera offset: where this frame's origin lies in the background
  // mosaic's coordinates, relative to frame 0 (0, 0 for a fixed camera).
  // A background point at frame pixel p is at mosaic p + camera.
  double camera_x = 0, camera_y = 0;
  // Tracked methods: how much this frame's mask agrees with the track
  // (0..1; overlap with the previous frame's mask moved by the flow).
  // 1 for the other methods and for the prompt's frame.
  double confidence = 1;
};

// Per-frame silhouettes of one clip, all of size width x height.
struct Silhouettes {
  std::string source;                                       // input path
  SilhouetteMethod method = SilhouetteMethod::kBackground;  // as run (never kAuto)
  std::string background;                  // background image used ("" = median / mosaic)
  // Method auto: what it measured and why it picked `method`, one line; ""
  // when the method was given.
  std::string method_reason;
  int width = 0, height = 0;               // silhouette size
  int frame_width = 0, frame_height = 0;   // source frame size
  double crop_width = 0, crop_height = 0;  // source pixels covered by a silhouette
  double blur_sigma = 0;
  std::vector<Image> images;            // n images, channels 1, blurred (0..255)
  std::vector<SilhouetteFrame> frames;  // n records

  int size() const { return static_cast<int>(images.size()); }
  // FailedPrecondition describing the first inconsistency (counts, sizes).
  Status Validate() const;
};

// Runs the whole job on a video file or an image folder (see FrameSource).
// Errors name the input and, where it applies, the frame: cannot open,
// no frames, an empty mask ("frame 12: no animal found"), bad options.
Result<Silhouettes> ExtractSilhouettes(const std::string& input, const SilhouetteOptions& options,
                                       const ProgressFn& progress = {});

// Writes DIR/silhouettes/%04d.png and DIR/silhouettes.json (format in
// docs/formats.md), staged in a temporary folder and moved into DIR at the
// end: on error DIR is left as it was.
Status WriteSilhouettes(const Silhouettes& silhouettes, const std::string& dir);
// The same files written straight into `dir` (already a staging folder).
Status WriteSilhouetteFiles(const Silhouettes& silhouettes, const std::string& dir);
// Reads what WriteSilhouettes wrote; DataLoss / NotFound name the file.
Result<Silhouettes> ReadSilhouettes(const std::string& dir);

// Intersection over union of two masks of one size (a pixel is set when
// >= 128); 1 when both are empty. InvalidArgument on a size mismatch.
Result<double> MaskIoU(const Image& a, const Image& b);

}  // namespace keyanim
