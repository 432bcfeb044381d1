// The video command group: `keyanim silhouettes`.
#include "cli.h"
#include "keyanim/plugin/silhouettes_command.h"

namespace keyanim::cli {

void RegisterVideoCommands(CLI::App& app, Dispatcher& dispatcher) {
  auto opts = std::make_shared<SilhouettesCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "silhouettes",
      "Segment the animal in a video (or image folder) and write blurred, centred silhouettes");
  sub->add_option("input", opts->input, "Video file (e.g. clip.mp4) or folder of frames")
      ->required();
  sub->add_option("--out", opts->out, "Output folder (silhouettes/, masks/, silhouettes.json)")
      ->required();
  sub->add_option("--method", opts->method, "auto | color | background | pan")
      ->check(CLI::IsMember({"auto", "color", "background", "pan"}))
      ->capture_default_str();
  sub->add_option("--background", opts->background,
                  "Background image (default: background.png beside the input, if any)");
  sub->add_option("--size", opts->size, "Silhouette size WxH")->capture_default_str();
  sub->add_option("--truth", opts->truth,
                  "Folder of exact masks %04d.png (255 = animal): print per-frame and mean IoU");
  sub->add_option("--color", opts->color, "Animal colour hint B,G,R (method color)");
  sub->add_option("--pixel", opts->pixel, "A pixel X,Y of the animal in frame 0 (method color)");
  sub->add_option("--threshold", opts->threshold, "Background difference threshold (0..255)");
  sub->add_option("--sigma", opts->sigma, "Blur sigma in silhouette pixels");
  sub->add_flag("--json", opts->json, "Print a JSON summary on stdout");
  sub->callback([opts, &dispatcher] {
    opts->quiet = dispatcher.quiet;
    dispatcher.action = [opts] { return RunSilhouettes(*opts); };
  });
}

}  // namespace keyanim::cli
