// The file command `view` (the GLFW viewer, viewer/src/viewer_app.cc): the
// same flags as before issue 5, plus --exec / --script, which run commands in
// the viewer's own host before the first frame. The viewer gets the calling
// host's registry, so its console runs every command the plugin registered.
// Without FILE or --rig the viewer opens on an empty scene (kaLoadRig in its
// console). Built only with the viewer (KEYANIM_HAVE_VIEWER).
#ifdef KEYANIM_HAVE_VIEWER
#include "file_commands.h"
#include "keyanim/plugin/api/host.h"
#include "keyanim/viewer/viewer_app.h"

namespace keyanim::plugin::file {

namespace {

class ViewCommand : public Command {
 public:
  static Syntax MakeSyntax() {
    const ViewerOptions d;
    Syntax s;
    s.SetDescription("Play a rig's animations in a window (GLFW + ImGui), with a command console");
    s.AddArg("file", ArgType::kString,
             "Rig file (.glb, .gltf, .fbx, .dae) or a 10-parameter OUT.params.json (optional "
             "with --rig, --exec or --script)",
             /*required=*/false);
    s.AddFlag(Flag("rig", ArgType::kString,
                   "Rig for a params file (default: the rig the file records); without FILE, "
                   "the rig to view"));
    s.AddFlag(Flag("animation", ArgType::kString, "Animation to start with (default: the first)"));
    s.AddFlag(
        Flag("video", ArgType::kString, "Clip shown in the inset, synced with the animation"));
    s.AddFlag(Flag("silhouettes", ArgType::kString, "Folder of silhouettes/masks, synced"));
    s.AddFlag(Flag("mode", ArgType::kString, "skinned | pieces | ellipsoids | skeleton")
                  .Choices({"skinned", "pieces", "ellipsoids", "skeleton"})
                  .Default(d.mode));
    s.AddFlag(Flag("screenshot", ArgType::kString, "Render one frame to this PNG and exit"));
    s.AddFlag(Flag("frame", ArgType::kInt, "Frame for --screenshot").Default(d.frame));
    s.AddFlag(Flag("size", ArgType::kString, "Window / screenshot size WxH").Default(d.size));
    s.AddFlag(Flag("screenshot-window", ArgType::kBool,
                   "Take --screenshot through a real window (default: headless EGL)"));
    s.AddFlag(Flag("exit-after", ArgType::kInt, "Close after N frames (tests)"));
    s.AddFlag(Flag("ui", ArgType::kBool,
                   "Draw the panel and the console into a --screenshot-window screenshot"));
    FlagSpec exec = Flag("exec", ArgType::kString,
                         "Run this command in the viewer before the first frame (repeatable; "
                         "an error exits 1)");
    exec.multi_use = true;
    s.AddFlag(exec);
    s.AddFlag(Flag("script", ArgType::kString,
                   "Run this script (keyanim script syntax) in the viewer after --exec"));
    return s;
  }

  Status DoIt(const ArgDatabase& args, Host& host) override {
    ViewerOptions o;
    if (args.NumArgs() > 0) o.file = args.Arg(0);
    Read(args, "rig", &o.rig);
    Read(args, "animation", &o.animation);
    Read(args, "video", &o.video);
    Read(args, "silhouettes", &o.silhouettes);
    Read(args, "mode", &o.mode);
    Read(args, "screenshot", &o.screenshot);
    Read(args, "frame", &o.frame);
    Read(args, "size", &o.size);
    Read(args, "screenshot-window", &o.screenshot_window);
    Read(args, "exit-after", &o.exit_after_frames);
    Read(args, "ui", &o.ui);
    for (int i = 0; i < args.FlagUses("exec"); ++i) o.exec.push_back(args.GetString("exec", i));
    Read(args, "script", &o.script);
    o.registry = host.GetRegistry();
    o.quiet = host.Quiet();
    return RunViewer(o);
  }
};

}  // namespace

Status RegisterViewCommand(Registry& registry) {
  return RegisterFileCommand(registry, "view", &CreateCommand<ViewCommand>,
                             &ViewCommand::MakeSyntax);
}

}  // namespace keyanim::plugin::file

#endif  // KEYANIM_HAVE_VIEWER
