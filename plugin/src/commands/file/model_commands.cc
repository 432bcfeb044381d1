// `analyze` and `keys` as registry commands (implementations in
// plugin/src/analyze_command.cc and keys_command.cc).
#include "keyanim/plugin/model_commands.h"

#include "file_commands.h"
#include "keyanim/plugin/api/host.h"

namespace keyanim::plugin::file {

namespace {

class AnalyzeCommand : public Command {
 public:
  static Syntax MakeSyntax() {
    const AnalyzeCommandOptions d;
    Syntax s;
    s.SetDescription("PCA of a clip's silhouettes + Fourier-filtered trajectories -> MODEL");
    s.AddArg("silhouettes", ArgType::kString,
             "Folder of silhouette PNGs (DIR/silhouettes/*.png or DIR/*.png, sorted)");
    s.AddFlag(Flag("out", ArgType::kString,
                   "Model file to write (.json; arrays go to the .bin beside it)")
                  .Required());
    s.AddFlag(Flag("energy", ArgType::kDouble, "Fraction of the energy the kept components hold")
                  .Default(d.energy));
    s.AddFlag(Flag("min-components", ArgType::kInt, "Keep at least this many components")
                  .Default(d.min_components));
    s.AddFlag(Flag("no-filter", ArgType::kBool, "Skip the Fourier filtering of the trajectories"));
    return s;
  }
  Status DoIt(const ArgDatabase& args, Host& host) override {
    AnalyzeCommandOptions o;
    o.silhouettes_dir = args.Arg(0);
    Read(args, "out", &o.out);
    Read(args, "energy", &o.energy);
    Read(args, "min-components", &o.min_components);
    Read(args, "no-filter", &o.no_filter);
    o.quiet = host.Quiet();
    return RunAnalyzeCommand(o);
  }
};

class KeysCommand : public Command {
 public:
  static Syntax MakeSyntax() {
    const KeysCommandOptions d;
    Syntax s;
    s.SetDescription("Choose the key frames (0-based) of an analysis model");
    s.AddArg("model", ArgType::kString, "Model file (keyanim analyze)");
    s.AddFlag(Flag("count", ArgType::kInt, "Number of keys").Short("n").Default(d.count));
    s.AddFlag(Flag("criterion", ArgType::kString, "condition | spline | cluster | optimal")
                  .Choices({"condition", "spline", "cluster", "optimal"})
                  .Default(d.criterion));
    s.AddFlag(Flag("variant", ArgType::kString, "Key model: linear (the study) | affine")
                  .Choices({"linear", "affine"})
                  .Default(d.variant));
    s.AddFlag(Flag("trajectories", ArgType::kString, "raw | filtered (Fourier)")
                  .Choices({"raw", "filtered"})
                  .Default(d.trajectories));
    s.AddFlag(Flag("reference", ArgType::kString,
                   "Reference poses: CSV, one row per frame, nr numeric columns, header optional"));
    s.AddFlag(Flag("stats", ArgType::kBool,
                   "With --reference: error statistics per key count (fig. 4.7), best/worst "
                   "tables"));
    s.AddFlag(
        Flag("max-count", ArgType::kInt, "Largest key count of --stats").Default(d.max_count));
    s.AddFlag(Flag("json", ArgType::kBool, "Print JSON"));
    return s;
  }
  // The keys (text or JSON) are the command's result.
  Status DoIt(const ArgDatabase& args, Host& host) override {
    KeysCommandOptions o;
    o.model = args.Arg(0);
    Read(args, "count", &o.count);
    Read(args, "criterion", &o.criterion);
    Read(args, "variant", &o.variant);
    Read(args, "trajectories", &o.trajectories);
    Read(args, "reference", &o.reference);
    Read(args, "stats", &o.stats);
    Read(args, "max-count", &o.max_count);
    Read(args, "json", &o.json);
    o.quiet = host.Quiet();
    KEYANIM_ASSIGN_OR_RETURN(std::string text, KeysCommandText(o));
    SetResult(std::move(text));
    return Status::Ok();
  }
};

}  // namespace

Status RegisterModelCommands(Registry& registry) {
  KEYANIM_RETURN_IF_ERROR(RegisterFileCommand(registry, "analyze", &CreateCommand<AnalyzeCommand>,
                                              &AnalyzeCommand::MakeSyntax));
  return RegisterFileCommand(registry, "keys", &CreateCommand<KeysCommand>,
                             &KeysCommand::MakeSyntax);
}

}  // namespace keyanim::plugin::file
