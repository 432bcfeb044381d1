// `cycles`, `loop` and `report` as registry commands (implementations in
// plugin/src/cycles_command.cc, loop_command.cc, report_command.cc, which
// print their summaries on stdout).
#include "file_commands.h"
#include "keyanim/plugin/api/host.h"
#include "keyanim/plugin/cycles_command.h"
#include "keyanim/plugin/report_command.h"

namespace keyanim::plugin::file {

namespace {

class CyclesCommand : public Command {
 public:
  static Syntax MakeSyntax() {
    const CyclesCommandOptions d;
    Syntax s;
    s.SetDescription(
        "Gait period, cycle starts, mean cycle and motion statistics -> MODEL.cycles.json");
    s.AddArg("model", ArgType::kString, "Model file (keyanim analyze)");
    s.AddFlag(Flag("out", ArgType::kString, "Cycles file to write (default MODEL.cycles.json)"));
    s.AddFlag(Flag("fps", ArgType::kDouble, "Frame rate (default: the model's, else clip.json)"));
    s.AddFlag(Flag("dims", ArgType::kInt, "Leading components the statistics use (0 = all)")
                  .Default(d.dims));
    s.AddFlag(Flag("min-period", ArgType::kDouble, "Shortest period searched, frames")
                  .Default(d.min_period));
    s.AddFlag(Flag("json", ArgType::kBool, "Print JSON"));
    return s;
  }
  Status DoIt(const ArgDatabase& args, Host& host) override {
    CyclesCommandOptions o;
    o.model = args.Arg(0);
    Read(args, "out", &o.out);
    Read(args, "fps", &o.fps);
    Read(args, "dims", &o.dims);
    Read(args, "min-period", &o.min_period);
    Read(args, "json", &o.json);
    o.quiet = host.Quiet();
    return RunCycles(o).status();
  }
};

class LoopCommand : public Command {
 public:
  static Syntax MakeSyntax() {
    Syntax s;
    s.SetDescription("Mean gait cycle of a predicted animation -> seamless looping glb");
    s.AddArg("anim", ArgType::kString,
             "Animation glb with one frame per video frame (keyanim predict)");
    s.AddFlag(Flag("cycles", ArgType::kString, "Cycles file (keyanim cycles: MODEL.cycles.json)")
                  .Required());
    s.AddFlag(Flag("animation", ArgType::kString, "Animation name (default: the first)"));
    s.AddFlag(Flag("out", ArgType::kString, "Looping glb to write").Required());
    return s;
  }
  Status DoIt(const ArgDatabase& args, Host& host) override {
    LoopCommandOptions o;
    o.anim = args.Arg(0);
    Read(args, "cycles", &o.cycles);
    Read(args, "animation", &o.animation);
    Read(args, "out", &o.out);
    o.quiet = host.Quiet();
    return RunLoop(o).status();
  }
};

class ReportCommand : public Command {
 public:
  static Syntax MakeSyntax() {
    const ReportCommandOptions d;
    Syntax s;
    s.SetDescription(
        "Self-contained HTML report (inline SVG plots, embedded silhouettes) of a model");
    s.AddArg("model", ArgType::kString, "Model file (keyanim analyze)");
    s.AddFlag(Flag("out", ArgType::kString, "HTML file to write").Required());
    s.AddFlag(
        Flag("cycles", ArgType::kString, "Cycles file (default MODEL.cycles.json, else computed)"));
    s.AddFlag(
        Flag("keys", ArgType::kIntList, "Key frames to highlight, 0-based (default: condition)"));
    s.AddFlag(Flag("count", ArgType::kInt, "Number of keys the criteria choose")
                  .Short("n")
                  .Default(d.num_keys));
    s.AddFlag(Flag("max-thumbnails", ArgType::kInt, "Contact sheet size (every k-th frame)")
                  .Default(d.max_thumbnails));
    return s;
  }
  Status DoIt(const ArgDatabase& args, Host& host) override {
    ReportCommandOptions o;
    o.model = args.Arg(0);
    Read(args, "out", &o.out);
    Read(args, "cycles", &o.cycles);
    Read(args, "keys", &o.keys);
    Read(args, "count", &o.num_keys);
    Read(args, "max-thumbnails", &o.max_thumbnails);
    o.quiet = host.Quiet();
    return RunReport(o);
  }
};

}  // namespace

Status RegisterCyclesCommands(Registry& registry) {
  KEYANIM_RETURN_IF_ERROR(RegisterFileCommand(registry, "cycles", &CreateCommand<CyclesCommand>,
                                              &CyclesCommand::MakeSyntax));
  KEYANIM_RETURN_IF_ERROR(
      RegisterFileCommand(registry, "loop", &CreateCommand<LoopCommand>, &LoopCommand::MakeSyntax));
  return RegisterFileCommand(registry, "report", &CreateCommand<ReportCommand>,
                             &ReportCommand::MakeSyntax);
}

}  // namespace keyanim::plugin::file
