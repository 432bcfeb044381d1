#include "keyanim/base/staged_dir.h"

#include <unistd.h>

#include <filesystem>
#include <vector>

namespace keyanim {
namespace fs = std::filesystem;

Result<StagedDir> StagedDir::Create(const std::string& dir) {
  fs::path d = fs::path(dir).lexically_normal();
  if (d.filename().empty()) d = d.parent_path();
  if (d.empty()) return InvalidArgument("empty output folder name");
  const fs::path parent = d.parent_path().empty() ? fs::path(".") : d.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) return IoError(parent.string() + ": cannot create folder: " + ec.message());
  if (fs::exists(d, ec) && !fs::is_directory(d, ec))
    return IoError(d.string() + ": exists and is not a folder");
  const fs::path staging =
      parent / ("." + d.filename().string() + ".tmp." + std::to_string(getpid()));
  fs::remove_all(staging, ec);
  fs::create_directory(staging, ec);
  if (ec) return IoError(staging.string() + ": cannot create staging folder: " + ec.message());
  return StagedDir(d.string(), staging.string());
}

StagedDir::StagedDir(StagedDir&& other) noexcept
    : dir_(std::move(other.dir_)), staging_(std::move(other.staging_)) {
  other.staging_.clear();
}

StagedDir& StagedDir::operator=(StagedDir&& other) noexcept {
  if (this != &other) {
    this->~StagedDir();
    dir_ = std::move(other.dir_), staging_ = std::move(other.staging_);
    other.staging_.clear();
  }
  return *this;
}

StagedDir::~StagedDir() {
  if (staging_.empty()) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

Status StagedDir::Commit() {
  std::error_code ec;
  if (!fs::exists(dir_, ec)) {
    // The whole folder appears in one rename.
    fs::rename(staging_, dir_, ec);
    if (ec) return IoError(dir_ + ": cannot move outputs into place: " + ec.message());
    staging_.clear();
    return Status::Ok();
  }
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(staging_, ec)) entries.push_back(e.path());
  if (ec) return IoError(staging_ + ": cannot list staging folder: " + ec.message());
  const fs::path old = fs::path(staging_ + ".old");
  fs::remove_all(old, ec);
  fs::create_directory(old, ec);
  for (const fs::path& e : entries) {
    const fs::path target = fs::path(dir_) / e.filename();
    // Move the previous entry aside first, so a failure can put it back.
    if (fs::exists(target, ec)) fs::rename(target, old / e.filename(), ec);
    if (!ec) fs::rename(e, target, ec);
    if (ec) {
      std::error_code ignore;
      if (fs::exists(old / e.filename(), ignore)) fs::rename(old / e.filename(), target, ignore);
      return IoError(target.string() + ": cannot move output into place: " + ec.message());
    }
  }
  fs::remove_all(old, ec);
  fs::remove_all(staging_, ec);
  staging_.clear();
  return Status::Ok();
}

}  // namespace keyanim
