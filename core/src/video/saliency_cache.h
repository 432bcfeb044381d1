// Saliency maps kept between runs: the learned model costs 0.6 s (a box's
// region at 512) to 5 s (a whole frame at 1024) a map on 2 cores, the cache a
// few milliseconds. Entries are keyed by the
// video's content (not its name or date), the model file and where on the
// frame the model looked, so a second run of the same job is served entirely
// from the cache and any change recomputes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "keyanim/base/status.h"
#include "keyanim/video/image.h"

namespace keyanim::internal {

// A rectangle of frame pixels the model was run on, and the model's input size.
struct SaliencyKey {
  int frame = 0;
  int x = 0, y = 0, width = 0, height = 0;  // region of the frame
  int in_width = 0, in_height = 0;          // model input
};

class SaliencyCache {
 public:
  // `dir` empty: a cache that stores nothing. Otherwise entries live in
  // dir/saliency/<video hash>-<model hash>/. Hashing reads the input once
  // (FNV-1a 64 over the bytes; a folder: its file names and bytes in sorted
  // order) and the model file's size and first and last MiB.
  static Result<SaliencyCache> Open(const std::string& dir, const std::string& input,
                                    const std::string& model_path);
  // The stored map (channels 1, in_width x in_height) or nullopt.
  std::optional<Image> Find(const SaliencyKey& key) const;
  // Best effort: a cache that cannot be written only costs time.
  void Store(const SaliencyKey& key, const Image& map) const;
  const std::string& folder() const { return folder_; }

 private:
  std::string Entry(const SaliencyKey& key) const;
  std::string folder_;
};

// FNV-1a 64 of a file's (or a folder's files') bytes; IoError naming it.
Result<uint64_t> HashInput(const std::string& path);

}  // namespace keyanim::internal
