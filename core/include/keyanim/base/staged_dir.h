// A folder of outputs that appears all at once: files are written into a
// hidden staging folder beside the destination, and Commit() moves them into
// place. Until Commit() the destination is untouched; a StagedDir destroyed
// without Commit() (an error on the way) removes its staging folder.
#pragma once

#include <string>

#include "keyanim/base/status.h"

namespace keyanim {

class StagedDir {
 public:
  // Creates "<parent>/.<name>.tmp.<pid>" for destination `dir`. IoError if the
  // parent folder cannot be created or written.
  static Result<StagedDir> Create(const std::string& dir);

  StagedDir(StagedDir&& other) noexcept;
  StagedDir& operator=(StagedDir&& other) noexcept;
  StagedDir(const StagedDir&) = delete;
  StagedDir& operator=(const StagedDir&) = delete;
  ~StagedDir();

  // The staging folder to write into.
  const std::string& path() const { return staging_; }
  const std::string& destination() const { return dir_; }

  // Moves every entry of the staging folder into the destination (creating
  // it; same-named entries already there are replaced, others are kept) and
  // removes the staging folder. IoError naming the entry on failure.
  Status Commit();

 private:
  StagedDir(std::string dir, std::string staging)
      : dir_(std::move(dir)), staging_(std::move(staging)) {}
  std::string dir_, staging_;
};

}  // namespace keyanim
