// Atomic output: every writer in keyanim goes through here, so an error never
// leaves a half-written file behind.
#pragma once

#include <functional>
#include <string>

#include "keyanim/base/status.h"

namespace keyanim {

// Writes `contents` to `path` through `path.tmp.<pid>` and a rename.
Status WriteFileAtomic(const std::string& path, const std::string& contents);

// Calls `write(tmp_path)`, then renames tmp_path to `path`; on error the
// temporary file is removed and `path` is untouched. The temporary keeps the
// extension of `path` (libraries that pick a format by extension still work).
Status WriteAtomically(const std::string& path,
                       const std::function<Status(const std::string& tmp_path)>& write);

// Reads a whole file; NotFound / IoError name the path.
Result<std::string> ReadFile(const std::string& path);

// "data/horse.glb" -> "horse.glb", for short messages.
std::string BaseName(const std::string& path);

}  // namespace keyanim
