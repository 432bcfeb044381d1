// The viewer command group: `keyanim render` (offscreen silhouettes) and
// `keyanim view` (the GLFW viewer).
#include "cli.h"
#include "keyanim/plugin/render_command.h"
#ifdef KEYANIM_HAVE_VIEWER
#include "keyanim/viewer/viewer_app.h"
#endif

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
#ifdef KEYANIM_HAVE_VIEWER
  auto v = std::make_shared<ViewerOptions>();
  CLI::App* view = app.add_subcommand("view", "Play a rig's animations in a window (GLFW + ImGui)");
  view->add_option("file", v->file,
                   "Rig file (.glb, .gltf, .fbx, .dae) or a 10-parameter OUT.params.json")
      ->required();
  view->add_option("--rig", v->rig, "Rig for a params file (default: the rig the file records)");
  view->add_option("--animation", v->animation, "Animation to start with (default: the first)");
  view->add_option("--video", v->video, "Clip shown in the inset, synced with the animation");
  view->add_option("--silhouettes", v->silhouettes, "Folder of silhouettes/masks, synced");
  view->add_option("--mode", v->mode, "skinned | pieces | ellipsoids | skeleton")
      ->check(CLI::IsMember({"skinned", "pieces", "ellipsoids", "skeleton"}))
      ->capture_default_str();
  view->add_option("--screenshot", v->screenshot, "Render one frame to this PNG and exit");
  view->add_option("--frame", v->frame, "Frame for --screenshot")->capture_default_str();
  view->add_option("--size", v->size, "Window / screenshot size WxH")->capture_default_str();
  view->add_flag("--screenshot-window", v->screenshot_window,
                 "Take --screenshot through a real window (default: headless EGL)");
  view->add_option("--exit-after", v->exit_after_frames, "Close after N frames (tests)");
  view->callback([v, &dispatcher] { dispatcher.action = [v] { return RunViewer(*v); }; });
#endif
}

}  // namespace keyanim::cli
