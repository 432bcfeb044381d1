// `keyanim rig info` and `keyanim rig export` (implementations in plugin/src/rig_*.cc).
#include "cli.h"
#include "keyanim/plugin/rig_export.h"
#include "keyanim/plugin/rig_info.h"

namespace keyanim::cli {

void RegisterRigCommands(CLI::App& app, Dispatcher& dispatcher) {
  CLI::App* rig = app.add_subcommand("rig", "Inspect and export rigs (glb, gltf, fbx, dae)");
  rig->require_subcommand(1);

  auto info = std::make_shared<RigInfoOptions>();
  CLI::App* info_cmd = rig->add_subcommand(
      "info", "Joints, meshes, animations, root/pelvis, axes and bounding box of a rig");
  info_cmd->add_option("file", info->path, "Rig file")->required();
  info_cmd->add_flag("--json", info->json,
                     "Print JSON (schema_version 1, docs/formats.md \"rig info --json\")");
  info_cmd->callback(
      [info, &dispatcher] { dispatcher.action = [info] { return RunRigInfo(*info); }; });

  auto exp = std::make_shared<RigExportOptions>();
  CLI::App* export_cmd = rig->add_subcommand(
      "export", "Write a standalone .glb: joints, per-joint pieces and/or ellipsoids, animations");
  export_cmd->add_option("in", exp->in, "Rig file (glb, gltf, fbx, dae)")->required();
  export_cmd->add_option("--out,-o", exp->out, "Output .glb")->required();
  export_cmd->add_option("--proxies", exp->proxies, "pieces | ellipsoids | both")
      ->check(CLI::IsMember({"pieces", "ellipsoids", "both"}))
      ->capture_default_str();
  export_cmd->add_flag("--skin", exp->skinned_mesh, "Also write the skinned mesh with its skin");
  export_cmd->callback([exp, &dispatcher] {
    dispatcher.action = [exp, &dispatcher] {
      exp->quiet = dispatcher.quiet;  // -q may come after the subcommand
      return RunRigExport(*exp);
    };
  });
}

}  // namespace keyanim::cli
