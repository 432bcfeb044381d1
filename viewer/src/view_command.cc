// `view`: the flags of ViewerOptions, then RunViewer. --exec / --script run
// commands in the viewer's own host before the first frame; the viewer gets
// the calling host's registry, so its console runs every registered command.
// Without FILE or --rig the viewer opens on an empty scene (kaLoadRig in its
// console).
#include "keyanim/viewer/view_command.h"

#include <sstream>

#include "keyanim/plugin/api/arg_database.h"
#include "keyanim/plugin/api/command.h"
#include "keyanim/plugin/api/host.h"
#include "keyanim/plugin/api/syntax.h"
#include "keyanim/viewer/viewer_app.h"

namespace keyanim::viewer {
namespace {

using plugin::ArgType;
using plugin::MakeFlag;

// A default as help shows it: formatted from ViewerOptions' own value.
template <class T>
std::string Text(const T& value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

class ViewCommand : public plugin::Command {
 public:
  static plugin::Syntax MakeSyntax();
  Status DoIt(const plugin::ArgDatabase& args, plugin::Host& host) override;
};

plugin::Syntax ViewCommand::MakeSyntax() {
  const ViewerOptions d;
  plugin::Syntax s;
  s.SetDescription("Play a rig's animations in a window (GLFW + ImGui), with a command console");
  s.AddArg("file", ArgType::kString,
           "Rig file (.glb, .gltf, .fbx, .dae) or a 10-parameter OUT.params.json (optional "
           "with --rig, --exec or --script)",
           /*required=*/false);
  s.AddFlag(MakeFlag("", "rig", ArgType::kString,
                     "Rig for a params file (default: the rig the file records); without FILE, "
                     "the rig to view"));
  s.AddFlag(
      MakeFlag("", "animation", ArgType::kString, "Animation to start with (default: the first)"));
  s.AddFlag(MakeFlag("", "video", ArgType::kString,
                     "Clip shown in the inset, synced with the animation"));
  s.AddFlag(MakeFlag("", "silhouettes", ArgType::kString,
                     "Folder of `keyanim silhouettes --out DIR` (its video too), or of silhouette "
                     "images, synced"));
  s.AddFlag(MakeFlag("", "mask-overlay", ArgType::kBool,
                     "Overlay the masks and their confidence on the video inset (key M, console "
                     "`masks`)"));
  s.AddFlag(MakeFlag("", "mode", ArgType::kString, "skinned | pieces | ellipsoids | skeleton",
                     d.mode, {"skinned", "pieces", "ellipsoids", "skeleton"}));
  s.AddFlag(MakeFlag("", "screenshot", ArgType::kString, "Render one frame to this PNG and exit"));
  s.AddFlag(MakeFlag("", "frame", ArgType::kInt, "Frame for --screenshot", Text(d.frame)));
  s.AddFlag(MakeFlag("", "size", ArgType::kString, "Window / screenshot size WxH", d.size));
  s.AddFlag(MakeFlag("", "screenshot-window", ArgType::kBool,
                     "Take --screenshot through a real window (default: headless EGL)"));
  s.AddFlag(MakeFlag("", "exit-after", ArgType::kInt, "Close after N frames (tests)"));
  s.AddFlag(MakeFlag("", "ui", ArgType::kBool,
                     "Draw the panel and the console into a --screenshot-window screenshot"));
  plugin::FlagSpec exec = MakeFlag("", "exec", ArgType::kString,
                                   "Run this command in the viewer before the first frame "
                                   "(repeatable; an error exits 1)");
  exec.multi_use = true;
  s.AddFlag(exec);
  s.AddFlag(MakeFlag("", "script", ArgType::kString,
                     "Run this script (keyanim script syntax) in the viewer after --exec"));
  return s;
}

Status ViewCommand::DoIt(const plugin::ArgDatabase& args, plugin::Host& host) {
  ViewerOptions o;
  auto text = [&args](const char* flag, std::string* out) {
    if (args.IsFlagSet(flag)) *out = args.GetString(flag);
  };
  if (args.NumArgs() > 0) o.file = args.Arg(0);
  text("rig", &o.rig);
  text("animation", &o.animation);
  text("video", &o.video);
  text("silhouettes", &o.silhouettes);
  text("mode", &o.mode);
  text("screenshot", &o.screenshot);
  text("size", &o.size);
  text("script", &o.script);
  if (args.IsFlagSet("frame")) o.frame = args.GetInt("frame");
  if (args.IsFlagSet("exit-after")) o.exit_after_frames = args.GetInt("exit-after");
  o.screenshot_window = args.IsFlagSet("screenshot-window") && args.GetBool("screenshot-window");
  o.ui = args.IsFlagSet("ui") && args.GetBool("ui");
  o.mask_overlay = args.IsFlagSet("mask-overlay") && args.GetBool("mask-overlay");
  for (int i = 0; i < args.FlagUses("exec"); ++i) o.exec.push_back(args.GetString("exec", i));
  o.registry = host.GetRegistry();
  o.quiet = host.Quiet();
  return RunViewer(o);
}

}  // namespace

Status RegisterViewCommand(plugin::Registry& registry) {
  plugin::CommandEntry entry;
  entry.name = kViewCommandName;
  entry.create = &plugin::CreateCommand<ViewCommand>;
  entry.syntax = &ViewCommand::MakeSyntax;
  entry.argv_subcommand = true;
  return registry.RegisterCommand(std::move(entry));
}

}  // namespace keyanim::viewer
