// `rig info` and `rig export` as registry commands (implementations in
// plugin/src/rig_info.cc, rig_export.cc).
#include "file_commands.h"
#include "keyanim/plugin/api/host.h"
#include "keyanim/plugin/rig_export.h"
#include "keyanim/plugin/rig_info.h"

namespace keyanim::plugin::file {

namespace {

class RigInfoCommand : public Command {
 public:
  static Syntax MakeSyntax() {
    Syntax s;
    s.SetDescription("Joints, meshes, animations, root/pelvis, axes and bounding box of a rig");
    s.AddArg("file", ArgType::kString, "Rig file");
    s.AddFlag(Flag("json", ArgType::kBool,
                   "Print JSON (schema_version 1, docs/formats.md \"rig info --json\")"));
    return s;
  }
  // The text or JSON becomes the result (the batch host prints it), so the
  // viewer console and scripts get it too.
  Status DoIt(const ArgDatabase& args, Host& /*host*/) override {
    RigInfoOptions o;
    o.path = args.Arg(0);
    Read(args, "json", &o.json);
    KEYANIM_ASSIGN_OR_RETURN(const RigInfo info, ReadRigInfo(o.path));
    SetResult(o.json ? RigInfoJson(info) : RigInfoText(info));
    return Status::Ok();
  }
};

class RigExportCommand : public Command {
 public:
  static Syntax MakeSyntax() {
    const RigExportOptions d;
    Syntax s;
    s.SetDescription(
        "Write a standalone .glb: joints, per-joint pieces and/or ellipsoids, animations");
    s.AddArg("in", ArgType::kString, "Rig file (glb, gltf, fbx, dae)");
    s.AddFlag(Flag("out", ArgType::kString, "Output .glb").Short("o").Required());
    s.AddFlag(Flag("proxies", ArgType::kString, "pieces | ellipsoids | both")
                  .Choices({"pieces", "ellipsoids", "both"})
                  .Default(d.proxies));
    s.AddFlag(Flag("skin", ArgType::kBool, "Also write the skinned mesh with its skin"));
    return s;
  }
  Status DoIt(const ArgDatabase& args, Host& host) override {
    RigExportOptions o;
    o.in = args.Arg(0);
    Read(args, "out", &o.out);
    Read(args, "proxies", &o.proxies);
    Read(args, "skin", &o.skinned_mesh);
    o.quiet = host.Quiet();
    KEYANIM_ASSIGN_OR_RETURN(const RigExportSummary summary, ExportRig(o));
    if (!o.quiet) SetResult(RigExportSummaryLine(summary) + "\n");
    return Status::Ok();
  }
};

}  // namespace

Status RegisterRigCommands(Registry& registry) {
  KEYANIM_RETURN_IF_ERROR(RegisterFileCommand(registry, "rig info", &CreateCommand<RigInfoCommand>,
                                              &RigInfoCommand::MakeSyntax));
  return RegisterFileCommand(registry, "rig export", &CreateCommand<RigExportCommand>,
                             &RigExportCommand::MakeSyntax);
}

}  // namespace keyanim::plugin::file
