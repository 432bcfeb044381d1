#include "keyanim/viewer/mask_track.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "keyanim/base/file_util.h"
#include "keyanim/video/mask_import.h"

namespace keyanim::viewer {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The sizes are checked before any mask is read: a record claiming a huge
// clip is refused, not allocated.
constexpr int kMaxFrames = 100000, kMaxSide = 16384;

struct Record {
  int count = 0, frame_width = 0, frame_height = 0;
  std::vector<double> confidence;
};

Result<Record> ReadRecord(const std::string& path) {
  KEYANIM_ASSIGN_OR_RETURN(const std::string text, ReadFile(path));
  const json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  const auto is_int = [&j](const char* key) {
    return j.contains(key) && j[key].is_number_integer();
  };
  if (!j.is_object() || !is_int("count") || !is_int("frame_width") || !is_int("frame_height") ||
      !j.contains("frames") || !j["frames"].is_array())
    return DataLoss(path + ": not a keyanim silhouettes record (count, frame size, frames)");
  Record r;
  r.count = j["count"].get<int>(), r.frame_width = j["frame_width"].get<int>();
  r.frame_height = j["frame_height"].get<int>();
  if (r.count < 1 || r.count > kMaxFrames || r.frame_width < 1 || r.frame_width > kMaxSide ||
      r.frame_height < 1 || r.frame_height > kMaxSide || j["frames"].size() != size_t(r.count))
    return DataLoss(path + ": count or frame size out of range, or frames not one per count");
  int with = 0;
  for (const json& f : j["frames"]) with += f.is_object() && f.contains("confidence");
  if (with == 0) return r;  // written without confidence
  if (with != r.count) return DataLoss(path + ": confidence on some frames only");
  for (const json& f : j["frames"]) {
    if (!f["confidence"].is_number()) return DataLoss(path + ": a confidence is not a number");
    r.confidence.push_back(f["confidence"].get<double>());
  }
  return r;
}

}  // namespace

Result<MaskTrack> ReadMaskTrack(const std::string& dir) {
  const fs::path masks = fs::path(dir) / "masks";
  std::error_code ec;
  if (!fs::is_directory(masks, ec))
    return NotFound(masks.string() +
                    ": no masks folder (`keyanim silhouettes VIDEO --out DIR` writes it)");
  KEYANIM_ASSIGN_OR_RETURN(const Record record,
                           ReadRecord((fs::path(dir) / "silhouettes.json").string()));
  MaskTrack t;
  t.dir = dir;
  t.confidence = record.confidence;
  t.masks.reserve(record.count);
  for (int i = 0; i < record.count; ++i) {
    const std::string path = MaskFileName(masks.string(), i);
    if (!fs::exists(path, ec)) return DataLoss(path + ": missing (one mask per frame)");
    KEYANIM_ASSIGN_OR_RETURN(Image mask, ReadImage(path, 1));
    if (mask.width != record.frame_width || mask.height != record.frame_height)
      return DataLoss(path + ": " + std::to_string(mask.width) + "x" + std::to_string(mask.height) +
                      ", the record's frames are " + std::to_string(record.frame_width) + "x" +
                      std::to_string(record.frame_height));
    t.masks.push_back(std::move(mask));
  }
  return t;
}

}  // namespace keyanim::viewer
