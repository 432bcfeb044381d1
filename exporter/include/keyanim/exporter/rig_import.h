// Rig import through Assimp: glTF 2.0 (.gltf/.glb), binary FBX (Blender, Maya)
// and COLLADA (.dae) into core's Rig, in keyanim model space (skeleton.h).
#pragma once

#include <string>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/rig/rig.h"

namespace keyanim {

struct RigImportOptions {
  // Vertices with more influences keep them (0) or keep the strongest N,
  // renormalised, with a warning in RigImportReport.
  int max_influences = 0;
  // Sample rate for clips whose source has no fixed rate (FBX/COLLADA use the file's).
  double default_fps = 30.0;
  // Refuse a rig without a skinned mesh (set false for animation-only files).
  bool require_skin = true;
  // The import runs in a forked child bounded in wall time (s) and address
  // space (MiB; 0 = 2 GiB + 256 x the file's size), which hands the Rig back
  // (the file is parsed once): a corrupt file can make Assimp loop or
  // allocate without end (an FBX rotation key of 1e30 degrees makes it insert
  // keys every 180 degrees) or crash. Past a limit the import fails with
  // DataLoss naming the file. timeout_s <= 0 disables the child (the import
  // then runs in-process, unbounded). Sanitizer builds apply the time limit
  // only (ASan reserves terabytes of address space).
  double timeout_s = 60.0;
  long memory_mib = 0;
};

struct RigImportReport {
  std::vector<std::string> warnings;
};

// Reads `path`. Errors (one line, starting with the file name): missing file,
// not a model, truncated/corrupt file, no skeleton, no skin (when required),
// non-finite transforms or weights, a zero quaternion or zero scale, an
// import past the time or memory limits.
Result<Rig> ImportRig(const std::string& path, const RigImportOptions& options = {},
                      RigImportReport* report = nullptr);

}  // namespace keyanim
