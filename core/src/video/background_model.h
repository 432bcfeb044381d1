// Private to core/src/video: the background models behind ExtractSilhouettes
// (implemented with OpenCV in opencv_background.cc).
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/video/image.h"
#include "keyanim/video/segmentation.h"

namespace keyanim::internal {

// Scratch buffers reused from frame to frame of one job, so that a clip's
// frames do not each allocate (and page-fault) their own frame-sized images.
// One per job; not for use by two threads at once.
class Workspace {
 public:
  Workspace();
  ~Workspace();
  Workspace(Workspace&&) noexcept;
  Workspace& operator=(Workspace&&) noexcept;
  struct Buffers;  // OpenCV matrices, defined in opencv_segmentation.cc
  Buffers& buffers() { return *buffers_; }

 private:
  std::unique_ptr<Buffers> buffers_;
};

// EstimateTranslation over a clip's consecutive frames: Next(frame) is the
// translation from the previous frame to `frame`, each frame's pyramid and
// gradients computed once, and each estimate starting from the previous one
// (a pan is smooth), so shifts beyond EstimateTranslation's reach converge
// when they change by less than it from frame to frame. The first frame
// gives {0, 0, 0}.
class TranslationTracker {
 public:
  TranslationTracker();
  ~TranslationTracker();
  Result<Translation> Next(const Image& frame);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// While alive, OpenCV runs its own functions on the calling thread only
// (cv::setNumThreads(1)), then restores the previous setting. Why: the
// extraction shares frames out over its own lanes, and on images this small
// OpenCV's internal parallel_for_ only wakes TBB workers that spin on the
// cores the decoder and the other lanes need (~20 % of a single-threaded
// extraction's CPU here). Process-wide while it lasts; the result does not
// depend on it. Create it after opening the video: FFmpeg takes its own
// thread count at open.
class SerialOpenCV {
 public:
  SerialOpenCV();
  ~SerialOpenCV();
  SerialOpenCV(const SerialOpenCV&) = delete;
  SerialOpenCV& operator=(const SerialOpenCV&) = delete;

 private:
  int previous_;
};

// A rectangle of frame pixels [x, x + width) x [y, y + height).
struct PixelBox {
  int x = 0, y = 0, width = 0, height = 0;
};

// A cleaned mask kept only inside its bounding box.
struct CleanedMask {
  MaskMoments moments;  // of the cleaned mask, frame pixels; area 0: empty
  Image box;            // the cleaned mask over moments' box, channels 1, 0 / 255
};
// Exactly CleanMask(mask, max_hole_fraction) followed by ComputeMaskMoments,
// but with the component labelling confined to `near` (where the animal was
// in the previous frame, grown by a margin) when that region provably holds
// the answer: the largest component lies inside it, off its inner edges, and
// nothing reaching out of it (or lying outside) could be as large. Otherwise
// the whole frame is labelled. near.width 0: the whole frame.
CleanedMask CleanMaskNear(const Image& mask, double max_hole_fraction, const PixelBox& near,
                          Workspace* ws);
// The search region for the next frame: `m`'s box grown by a quarter of its size
// plus 6 pixels on each side, clipped to the frame (width 0 if m is empty).
PixelBox NearBox(const MaskMoments& m, int frame_width, int frame_height);
// The frame-sized mask holding `c.box` at its place.
Image FullMask(const CleanedMask& c, int frame_width, int frame_height);

// A fixed background prepared for subtracting it from many frames: its 3x3
// per-channel range (computed once, not per frame) and a per-pixel threshold.
struct Subtractor {
  Image background;  // BGR
  Image lo, hi;      // per-channel minimum / maximum over the 3x3 neighbourhood
  Image threshold;   // channels 1: a pixel is foreground when its difference exceeds this
};
Subtractor MakeSubtractor(const Image& background, int threshold);
// Foreground mask of `frame` (same size as the background) into `*mask`, by
// the rule of SubtractBackground in segmentation.h with the subtractor's
// thresholds.
void Subtract(const Image& frame, const Subtractor& s, bool suppress_shadows, Image* mask,
              Workspace* ws);
Image Subtract(const Image& frame, const Subtractor& s, bool suppress_shadows);
// Subtract against the frame-sized window of a larger subtractor (a pan's
// mosaic) whose top-left pixel is (x, y): frame pixel p meets the
// subtractor's pixel p + (x, y). x and y are clamped so that the window lies
// inside the subtractor, which must be at least the frame's size.
void SubtractAt(const Image& frame, const Subtractor& s, int x, int y, bool suppress_shadows,
                Image* mask, Workspace* ws);
// Raises a subtractor's thresholds where the background itself differs from
// how the video shows it (a sharp edge the codec smears, the horizon line):
// per pixel, a high percentile of the difference over the looked-at frames
// in which the pixel is away from the animal (found with `first_threshold`),
// plus a small margin. Pixels the animal always covers keep the base
// threshold. Frames arrive one at a time (from a decoder, so the first looks
// overlap the decoding): Look(frame) for each, then Apply(s) on the
// subtractor the learner was built from (the percentile shared out over
// `lanes` threads; the result does not depend on it). The first 255 frames
// count. Not for two threads at once.
class NoiseFloorLearner {
 public:
  NoiseFloorLearner(const Subtractor& s, int first_threshold, double max_hole_fraction);
  ~NoiseFloorLearner();
  NoiseFloorLearner(const NoiseFloorLearner&) = delete;
  NoiseFloorLearner& operator=(const NoiseFloorLearner&) = delete;
  void Look(const Image& frame);
  void Apply(Subtractor* s, int lanes = 1) const;
  // Per looked-at frame, NearBox of its first-look mask: where the final
  // segmentation of that frame will find the animal (a CleanMaskNear hint).
  const std::vector<PixelBox>& hints() const;

 private:
  struct State;  // OpenCV matrices, defined in opencv_segmentation.cc
  std::unique_ptr<State> state_;
};

// Per-pixel median (per channel) of same-sized BGR frames.
Image MedianImage(const std::vector<const Image*>& frames);

// A background mosaic: frames registered by their camera offsets rounded to
// whole pixels (frame pixel p is at mosaic p + round(offset + origin)), the
// per-pixel median (element count / 2 of the sorted values) of the frames
// covering each mosaic pixel; 0 where none does.
struct Mosaic {
  Image image;                        // BGR
  double origin_x = 0, origin_y = 0;  // mosaic coordinates of camera offset (0, 0)
};
// Rows are shared out over `lanes` threads (the result does not depend on it).
Mosaic BuildMosaic(const std::vector<const Image*>& frames,
                   const std::vector<std::array<double, 2>>& offsets, int lanes = 1);
// k-means colour model (Lab, Euclidean): the cluster centres and which one
// is the animal.
struct ColorModel {
  std::vector<std::array<float, 3>> centres;
  int animal = 0;
};
// Clusters the colours of `frame` into k groups (fixed seed). The animal's
// cluster: nearest to `hint_bgr` if given (hint_bgr[0] >= 0), else the one
// holding pixel (hint_x, hint_y) if hint_x >= 0, else the cluster least
// present on the frame border (relative to its size).
Result<ColorModel> FitColorModel(const Image& frame, int k, const int hint_bgr[3], int hint_x,
                                 int hint_y);
// 255 where a pixel's nearest centre is the animal's.
Image ColorMask(const Image& frame, const ColorModel& model);

}  // namespace keyanim::internal
