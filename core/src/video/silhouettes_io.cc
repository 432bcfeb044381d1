// silhouettes.json + silhouettes/%04d.png: the folder format between
// `keyanim silhouettes` and the PCA (docs/formats.md, "silhouettes.json").
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "base/json_format.h"
#include "base/json_int.h"
#include "keyanim/base/file_util.h"
#include "keyanim/base/staged_dir.h"
#include "keyanim/video/silhouettes.h"

namespace keyanim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kFormat = "keyanim.silhouettes";
constexpr int kVersion = 1;

std::string FrameFile(int i) {
  char name[32];
  std::snprintf(name, sizeof(name), "%04d.png", i);
  return name;
}

json ToJson(const Silhouettes& s) {
  json frames = json::array();
  for (size_t i = 0; i < s.frames.size(); ++i) {
    const SilhouetteFrame& f = s.frames[i];
    frames.push_back({{"index", i},
                      {"centroid", {f.centroid_x, f.centroid_y}},
                      {"box", {f.box_x, f.box_y, f.box_width, f.box_height}},
                      {"area", f.area},
                      {"camera_offset", {f.camera_x, f.camera_y}},
                      {"confidence", f.confidence}});
  }
  return {{"format", kFormat},
          {"version", kVersion},
          {"source", s.source},
          {"method", MethodName(s.method)},
          {"background", s.background},
          {"width", s.width},
          {"height", s.height},
          {"frame_width", s.frame_width},
          {"frame_height", s.frame_height},
          {"crop_width", s.crop_width},
          {"crop_height", s.crop_height},
          {"blur_sigma", s.blur_sigma},
          {"count", s.frames.size()},
          {"images", "silhouettes/%04d.png"},
          {"frames", frames}};
}

Status FromJson(const json& j, const std::string& file, Silhouettes* s) {
  if (!internal::HasJsonFormat(j, kFormat))
    return DataLoss(file + ": not a keyanim silhouettes file (format is not '" +
                    std::string(kFormat) + "')");
  if (!j.contains("version") || !j.at("version").is_number_integer() ||
      internal::JsonInt<int64_t>(j.at("version"), "version") != kVersion)
    return DataLoss(file + ": unsupported version " + j.value("version", json()).dump());
  s->source = j.at("source").get<std::string>();
  KEYANIM_ASSIGN_OR_RETURN(s->method, ParseMethod(j.at("method").get<std::string>()));
  s->background = j.value("background", "");
  using internal::JsonInt;
  s->width = JsonInt(j.at("width"), "width"), s->height = JsonInt(j.at("height"), "height");
  s->frame_width = JsonInt(j.at("frame_width"), "frame_width");
  s->frame_height = JsonInt(j.at("frame_height"), "frame_height");
  s->crop_width = j.at("crop_width"), s->crop_height = j.at("crop_height");
  s->blur_sigma = j.at("blur_sigma");
  for (const json& f : j.at("frames")) {
    SilhouetteFrame r;
    r.centroid_x = f.at("centroid").at(0), r.centroid_y = f.at("centroid").at(1);
    const json& box = f.at("box");
    r.box_x = JsonInt(box.at(0), "box"), r.box_y = JsonInt(box.at(1), "box");
    r.box_width = JsonInt(box.at(2), "box"), r.box_height = JsonInt(box.at(3), "box");
    r.area = JsonInt<int64_t>(f.at("area"), "area", 0);
    r.camera_x = f.at("camera_offset").at(0), r.camera_y = f.at("camera_offset").at(1);
    // Absent in files written before it was recorded: no doubt recorded.
    r.confidence = f.value("confidence", 1.0);
    s->frames.push_back(r);
  }
  const int64_t count = JsonInt<int64_t>(j.at("count"), "count", 0);
  if (count != static_cast<int64_t>(s->frames.size()))
    return DataLoss(file + ": count says " + std::to_string(count) +
                    " frames, the list holds " + std::to_string(s->frames.size()));
  return Status::Ok();
}

}  // namespace

Status WriteSilhouetteFiles(const Silhouettes& s, const std::string& dir) {
  KEYANIM_RETURN_IF_ERROR(s.Validate().WithContext("silhouettes for " + dir));
  const fs::path images = fs::path(dir) / "silhouettes";
  std::error_code ec;
  fs::create_directories(images, ec);
  if (ec) return IoError(images.string() + ": cannot create folder: " + ec.message());
  for (int i = 0; i < s.size(); ++i)
    KEYANIM_RETURN_IF_ERROR(WriteImage((images / FrameFile(i)).string(), s.images[i]));
  return WriteFileAtomic((fs::path(dir) / "silhouettes.json").string(), ToJson(s).dump(1) + "\n");
}

Status WriteSilhouettes(const Silhouettes& s, const std::string& dir) {
  KEYANIM_ASSIGN_OR_RETURN(StagedDir staged, StagedDir::Create(dir));
  KEYANIM_RETURN_IF_ERROR(WriteSilhouetteFiles(s, staged.path()));
  return staged.Commit();
}

Result<Silhouettes> ReadSilhouettes(const std::string& dir) {
  const std::string file = (fs::path(dir) / "silhouettes.json").string();
  KEYANIM_ASSIGN_OR_RETURN(std::string text, ReadFile(file));
  Silhouettes s;
  try {
    KEYANIM_RETURN_IF_ERROR(FromJson(json::parse(text), file, &s));
  } catch (const std::exception& e) {
    return DataLoss(file + ": " + e.what());
  }
  for (size_t i = 0; i < s.frames.size(); ++i) {
    const std::string png =
        (fs::path(dir) / "silhouettes" / FrameFile(static_cast<int>(i))).string();
    KEYANIM_ASSIGN_OR_RETURN(Image im, ReadImage(png, 1));
    if (im.width != s.width || im.height != s.height)
      return DataLoss(png + ": " + std::to_string(im.width) + "x" + std::to_string(im.height) +
                      ", silhouettes.json says " + std::to_string(s.width) + "x" +
                      std::to_string(s.height));
    s.images.push_back(std::move(im));
  }
  KEYANIM_RETURN_IF_ERROR(s.Validate().WithContext(file));
  return s;
}

}  // namespace keyanim
