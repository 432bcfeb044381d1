// `keyanim rig export`: a rig file -> a standalone .glb with the joints, the
// per-joint pieces and/or ellipsoids (rig/build_pieces.h), optionally the
// skinned mesh, and the animations (exporter/gltf_write.h).
#pragma once

#include <cstdint>
#include <string>

#include "keyanim/base/status.h"

namespace keyanim {

struct RigExportOptions {
  std::string in;
  std::string out;               // must end in .glb
  std::string proxies = "both";  // pieces | ellipsoids | both
  bool skinned_mesh = false;     // also write the skinned mesh and its skin
  bool quiet = false;
};

struct RigExportSummary {
  std::string out;
  int joints = 0;
  int pieces = 0;
  int ellipsoids = 0;
  int skinned_meshes = 0;
  int animations = 0;
  std::uintmax_t bytes = 0;
  double seconds = 0;  // wall time of import + pieces + write
};

// Errors (one line, naming the file): bad options, ImportRig's errors (a skin
// is required), pieces that cannot be built, an unwritable output. On error
// no file is left at `out`.
Result<RigExportSummary> ExportRig(const RigExportOptions& options);
// "wrote out.glb: 49 joints, 41 pieces, 41 ellipsoids, 3 animations, 412 KiB (0.21 s)"
std::string RigExportSummaryLine(const RigExportSummary& summary);

// ExportRig, then prints the summary line on stdout (unless quiet).
Status RunRigExport(const RigExportOptions& options);

}  // namespace keyanim
