// analyze, keys: thin CLI11 wrappers over plugin/model_commands.h.
#include "keyanim/plugin/model_commands.h"

#include <memory>

#include "cli.h"

namespace keyanim::cli {

void RegisterModelCommands(CLI::App& app, Dispatcher& d) {
  auto a = std::make_shared<AnalyzeCommandOptions>();
  CLI::App* ac = app.add_subcommand(
      "analyze", "PCA of a clip's silhouettes + Fourier-filtered trajectories -> MODEL");
  ac->add_option("silhouettes", a->silhouettes_dir,
                 "Folder of silhouette PNGs (DIR/silhouettes/*.png or DIR/*.png, sorted)")
      ->required();
  ac->add_option("--out", a->out, "Model file to write (.json; arrays go to the .bin beside it)")
      ->required();
  ac->add_option("--energy", a->energy, "Fraction of the energy the kept components hold")
      ->capture_default_str();
  ac->add_option("--min-components", a->min_components, "Keep at least this many components")
      ->capture_default_str();
  ac->add_flag("--no-filter", a->no_filter, "Skip the Fourier filtering of the trajectories");
  ac->callback([a, &d] {
    a->quiet = d.quiet;
    d.action = [a] { return RunAnalyzeCommand(*a); };
  });

  auto k = std::make_shared<KeysCommandOptions>();
  CLI::App* kc = app.add_subcommand("keys", "Choose the key frames (0-based) of an analysis model");
  kc->add_option("model", k->model, "Model file (keyanim analyze)")->required();
  kc->add_option("--count,-n", k->count, "Number of keys")->capture_default_str();
  kc->add_option("--criterion", k->criterion, "condition | spline | cluster | optimal")
      ->capture_default_str()
      ->check(CLI::IsMember({"condition", "spline", "cluster", "optimal"}));
  kc->add_option("--variant", k->variant, "Key model: linear (the study) | affine")
      ->capture_default_str()
      ->check(CLI::IsMember({"linear", "affine"}));
  kc->add_option("--trajectories", k->trajectories, "raw | filtered (Fourier)")
      ->capture_default_str()
      ->check(CLI::IsMember({"raw", "filtered"}));
  kc->add_option("--reference", k->reference,
                 "Reference poses: CSV, one row per frame, nr numeric columns, header optional");
  kc->add_flag("--stats", k->stats,
               "With --reference: error statistics per key count (fig. 4.7), best/worst tables");
  kc->add_option("--max-count", k->max_count, "Largest key count of --stats")
      ->capture_default_str();
  kc->add_flag("--json", k->json, "Print JSON");
  kc->callback([k, &d] {
    k->quiet = d.quiet;
    d.action = [k] { return RunKeysCommand(*k); };
  });
}

}  // namespace keyanim::cli
