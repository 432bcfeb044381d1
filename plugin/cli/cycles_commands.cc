// cycles, loop, report: thin CLI11 wrappers over plugin/cycles_command.h.
#include <memory>

#include "cli.h"
#include "keyanim/plugin/cycles_command.h"
#include "keyanim/plugin/report_command.h"

namespace keyanim::cli {

void RegisterCyclesCommands(CLI::App& app, Dispatcher& d) {
  auto c = std::make_shared<CyclesCommandOptions>();
  CLI::App* cc = app.add_subcommand(
      "cycles", "Gait period, cycle starts, mean cycle and motion statistics -> MODEL.cycles.json");
  cc->add_option("model", c->model, "Model file (keyanim analyze)")->required();
  cc->add_option("--out", c->out, "Cycles file to write (default MODEL.cycles.json)");
  cc->add_option("--fps", c->fps, "Frame rate (default: the model's, else clip.json)");
  cc->add_option("--dims", c->dims, "Leading components the statistics use (0 = all)")
      ->capture_default_str();
  cc->add_option("--min-period", c->min_period, "Shortest period searched, frames")
      ->capture_default_str();
  cc->add_flag("--json", c->json, "Print JSON");
  cc->callback([c, &d] {
    c->quiet = d.quiet;
    d.action = [c] { return RunCycles(*c).status(); };
  });

  auto l = std::make_shared<LoopCommandOptions>();
  CLI::App* lc = app.add_subcommand(
      "loop", "Mean gait cycle of a predicted animation -> seamless looping glb");
  lc->add_option("anim", l->anim, "Animation glb with one frame per video frame (keyanim predict)")
      ->required();
  lc->add_option("--cycles", l->cycles, "Cycles file (keyanim cycles: MODEL.cycles.json)")
      ->required();
  lc->add_option("--animation", l->animation, "Animation name (default: the first)");
  lc->add_option("--out", l->out, "Looping glb to write")->required();
  lc->callback([l, &d] {
    l->quiet = d.quiet;
    d.action = [l] { return RunLoop(*l).status(); };
  });

  auto r = std::make_shared<ReportCommandOptions>();
  CLI::App* rc = app.add_subcommand(
      "report", "Self-contained HTML report (inline SVG plots, embedded silhouettes) of a model");
  rc->add_option("model", r->model, "Model file (keyanim analyze)")->required();
  rc->add_option("--out", r->out, "HTML file to write")->required();
  rc->add_option("--cycles", r->cycles, "Cycles file (default MODEL.cycles.json, else computed)");
  rc->add_option("--keys", r->keys, "Key frames to highlight, 0-based (default: condition)")
      ->delimiter(',');
  rc->add_option("--count,-n", r->num_keys, "Number of keys the criteria choose")
      ->capture_default_str();
  rc->add_option("--max-thumbnails", r->max_thumbnails, "Contact sheet size (every k-th frame)")
      ->capture_default_str();
  rc->callback([r, &d] {
    r->quiet = d.quiet;
    d.action = [r] { return RunReport(*r); };
  });
}

}  // namespace keyanim::cli
