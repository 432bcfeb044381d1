// The viewer command group: `keyanim render` (offscreen silhouettes) and
// `keyanim view` (the GLFW viewer).
#include "cli.h"
#include "keyanim/plugin/render_command.h"

namespace keyanim::cli {

void RegisterViewerCommands(CLI::App& app, Dispatcher& dispatcher) {
  auto r = std::make_shared<RenderCommandOptions>();
  CLI::App* render =
      app.add_subcommand("render", "Render offscreen silhouettes of a rig's animation (EGL)");
  render->add_option("rig", r->rig, "Rig file (.glb, .gltf, .fbx, .dae)")->required();
  render->add_option("--animation", r->animation,
                     "Animation name (default: the clip.json's, else the rig's first)");
  render->add_option("--out", r->out, "Output folder (%04d.png per frame) or video (.mp4, .avi)")
      ->required();
  render->add_option("--size", r->size, "Image size WxH (default: the camera's, or 320x180)");
  render->add_option("--camera", r->camera, "side, or a test clip's clip.json")
      ->capture_default_str();
  render->add_option("--geometry", r->geometry, "skinned | pieces | ellipsoids")
      ->check(CLI::IsMember({"skinned", "pieces", "ellipsoids"}))
      ->capture_default_str();
  render->add_option("--compare", r->compare,
                     "Folder of exact masks %04d.png: print the mean IoU against them");
  render->add_flag("--json", r->json, "Print a JSON summary on stdout");
  render->callback([r, &dispatcher] {
    r->quiet = dispatcher.quiet;
    dispatcher.action = [r] { return RunRender(*r); };
  });
}

}  // namespace keyanim::cli
