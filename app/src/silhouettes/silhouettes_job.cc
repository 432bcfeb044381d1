#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "keyanim/app/frame_size.h"
#include "keyanim/app/segmentation_hints.h"
#include "keyanim/app/silhouettes.h"
#include "keyanim/base/file_util.h"
#include "keyanim/base/staged_dir.h"
#include "keyanim/video/mask_import.h"
#include "keyanim/video/silhouettes.h"

namespace keyanim::app {
namespace {

namespace fs = std::filesystem;

Result<SilhouetteOptions> ToOptions(const SilhouettesOptions& c) {
  SilhouetteOptions o;
  o.method = c.method;
  std::vector<int> v;
  o.width = c.size.width, o.height = c.size.height;
  o.background_path = c.background;
  if (!c.color.empty()) {
    if (!ParseIntTuple(c.color, ',', &v) || v.size() != 3)
      return InvalidArgument("--color '" + c.color + "': expected B,G,R in 0..255");
    for (int i = 0; i < 3; ++i) o.hint_color[i] = v[i];
  }
  if (!c.pixel.empty()) {
    if (!ParseIntTuple(c.pixel, ',', &v) || v.size() != 2)
      return InvalidArgument("--pixel '" + c.pixel + "': expected X,Y");
    o.hint_x = v[0], o.hint_y = v[1];
  }
  // One number for the user: the first look, the quiet background and the
  // pan mosaic all use it (the noise floor still raises noisy pixels).
  if (c.threshold >= 0) o.diff_threshold = o.quiet_threshold = c.threshold;
  o.num_threads = c.threads;
  KEYANIM_RETURN_IF_ERROR(ApplySegmentationHints(c.hints, &o));
  if (c.sigma >= 0) o.blur_sigma = c.sigma;
  KEYANIM_RETURN_IF_ERROR(o.Validate());
  return o;
}

void Summarize(const SilhouettesOptions& c, SilhouettesResult* r) {
  const Silhouettes& s = r->silhouettes;
  const std::vector<double>& iou = r->iou;
  double mean = 0;
  for (double v : iou) mean += v / iou.size();
  if (c.json) {
    nlohmann::json j = {{"out", c.out},
                        {"frames", s.size()},
                        {"method", MethodName(s.method)},
                        {"width", s.width},
                        {"height", s.height},
                        {"crop", {s.crop_width, s.crop_height}},
                        {"background", s.background}};
    if (!s.method_reason.empty()) j["method_reason"] = s.method_reason;
    if (!iou.empty()) j["iou"] = {{"per_frame", iou}, {"mean", mean}};
    std::vector<double> confidence;
    for (const SilhouetteFrame& f : s.frames) confidence.push_back(f.confidence);
    j["confidence"] = confidence;
    r->messages.Output(j.dump(1));
    return;
  }
  AddSilhouetteMessages(s, c.out, &r->messages);
  if (iou.empty()) return;
  std::string lines;
  for (size_t i = 0; i < iou.size(); ++i) lines += Sprintf("frame %04zu IoU %.4f\n", i, iou[i]);
  r->messages.Output(lines + Sprintf("mean IoU %.4f over %zu frames", mean, iou.size()));
}

}  // namespace

Status SilhouettesOptions::Validate() const {
  if (input.empty()) return InvalidArgument("silhouettes: no input given");
  if (out.empty()) return InvalidArgument("--out is required");
  return ToOptions(*this).status();
}

Result<SilhouettesResult> RunSilhouettes(const SilhouettesOptions& c, const ProgressFn& progress) {
  KEYANIM_ASSIGN_OR_RETURN(SilhouetteOptions options, ToOptions(c));
  KEYANIM_RETURN_IF_ERROR(c.Validate());
  if (!c.truth.empty() && !fs::is_directory(c.truth))
    return NotFound(c.truth + ": no such folder of truth masks");
  KEYANIM_ASSIGN_OR_RETURN(StagedDir staged, StagedDir::Create(c.out));
  KEYANIM_ASSIGN_OR_RETURN(const MaskSink write_mask, MaskFolderWriter(staged.path()));
  SilhouettesResult r;
  options.on_mask = [&](int i, const Image& mask) -> Status {
    KEYANIM_RETURN_IF_ERROR(write_mask(i, mask));
    if (c.truth.empty()) return Status::Ok();
    const std::string truth_file = MaskFileName(c.truth, i);
    KEYANIM_ASSIGN_OR_RETURN(Image truth, ReadImage(truth_file, 1));
    Result<double> v = MaskIoU(mask, truth);
    if (!v.ok()) return v.status().WithContext(truth_file);
    r.iou.push_back(*v);
    return Status::Ok();
  };
  KEYANIM_ASSIGN_OR_RETURN(r.silhouettes, ExtractSilhouettes(c.input, options, progress));
  KEYANIM_RETURN_IF_ERROR(WriteSilhouetteFiles(r.silhouettes, staged.path()));
  KEYANIM_RETURN_IF_ERROR(staged.Commit());
  Summarize(c, &r);
  return r;
}

}  // namespace keyanim::app
