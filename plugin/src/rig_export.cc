#include "keyanim/plugin/rig_export.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "keyanim/base/file_util.h"
#include "keyanim/exporter/gltf_write.h"
#include "keyanim/exporter/rig_import.h"
#include "keyanim/plugin/progress.h"
#include "keyanim/rig/build_pieces.h"

namespace keyanim {

namespace {

Status CheckOptions(const RigExportOptions& o) {
  if (o.in.empty()) return InvalidArgument("rig export: no input file given");
  if (o.out.empty()) return InvalidArgument("rig export: no output file given (--out OUT.glb)");
  const std::string ext = std::filesystem::path(o.out).extension().string();
  if (ext != ".glb" && ext != ".GLB")
    return InvalidArgument(o.out + ": output must be a .glb file (binary glTF 2.0), got '" + ext +
                           "'");
  if (o.proxies != "pieces" && o.proxies != "ellipsoids" && o.proxies != "both")
    return InvalidArgument("rig export: --proxies must be pieces, ellipsoids or both, got '" +
                           o.proxies + "'");
  std::error_code ec;
  if (std::filesystem::exists(o.out, ec) && std::filesystem::equivalent(o.in, o.out, ec))
    return InvalidArgument(o.out + ": output would overwrite the input file");
  return Status::Ok();
}

}  // namespace

Result<RigExportSummary> ExportRig(const RigExportOptions& options) {
  KEYANIM_RETURN_IF_ERROR(CheckOptions(options));
  const auto start = std::chrono::steady_clock::now();
  TerminalProgress progress(options.quiet);
  progress.Update(0.0, "reading " + BaseName(options.in));
  KEYANIM_ASSIGN_OR_RETURN(const Rig rig, ImportRig(options.in));
  progress.Update(0.4, "cutting pieces");
  KEYANIM_ASSIGN_OR_RETURN(const RigPieces pieces, BuildRigPieces(rig));
  progress.Update(0.6, "writing " + BaseName(options.out));
  GltfWriteOptions write;
  write.pieces = options.proxies != "ellipsoids";
  write.ellipsoids = options.proxies != "pieces";
  write.skinned_mesh = options.skinned_mesh;
  KEYANIM_ASSIGN_OR_RETURN(const GltfWriteSummary written,
                           WriteRigGltf(options.out, rig, &pieces, write));
  progress.Finish();
  RigExportSummary s;
  s.out = options.out;
  s.joints = written.joints;
  s.pieces = written.pieces;
  s.ellipsoids = written.ellipsoids;
  s.skinned_meshes = written.skinned_meshes;
  s.animations = written.animations;
  s.bytes = written.bytes;
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

std::string RigExportSummaryLine(const RigExportSummary& s) {
  std::string skin =
      s.skinned_meshes > 0 ? fmt::format(", {} skinned mesh(es)", s.skinned_meshes) : "";
  return fmt::format(
      "wrote {}: {} joints, {} pieces, {} ellipsoids{}, {} animations, {:.1f} KiB ({:.2f} s)",
      s.out, s.joints, s.pieces, s.ellipsoids, skin, s.animations, s.bytes / 1024.0, s.seconds);
}

Status RunRigExport(const RigExportOptions& options) {
  KEYANIM_ASSIGN_OR_RETURN(const RigExportSummary summary, ExportRig(options));
  if (!options.quiet) std::printf("%s\n", RigExportSummaryLine(summary).c_str());
  return Status::Ok();
}

}  // namespace keyanim
