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
};

struct RigImportReport {
  std::vector<std::string> warnings;
};

// Reads `path`. Errors (one line, starting with the file name): missing file,
// not a model, truncated/corrupt file, no skeleton, no skin (when required),
// non-finite transforms or weights.
Result<Rig> ImportRig(const std::string& path, const RigImportOptions& options = {},
                      RigImportReport* report = nullptr);

}  // namespace keyanim
