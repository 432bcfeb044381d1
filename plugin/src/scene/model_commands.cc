// kaSilhouettes, kaAnalyze, kaSelectKeys: the video side of the key model,
// into keyModel1 (the same library calls as keyanim silhouettes / analyze /
// keys, kept in the node instead of files).
#include <fmt/format.h>

#include "keyanim/app/key_model_fit.h"
#include "keyanim/app/key_selection.h"
#include "keyanim/app/model_input.h"
#include "keyanim/keys/select_keys.h"
#include "keyanim/model/pose_matrix.h"
#include "node_member_command.h"

namespace keyanim::plugin::scene {

namespace {

// kaSilhouettes -v/-video FILE [-m/-method M] [-o/-out DIR]
class SilhouettesCommand : public NodeMemberCommand<std::optional<Silhouettes>> {
 public:
  SilhouettesCommand()
      : NodeMemberCommand(&KeyModelNode::silhouettes, &KeyModelNode::SetSilhouettes) {}

  static Syntax MakeSyntax() {
    Syntax s;
    FlagSpec video = MakeFlag("v", "video", ArgType::kString, "video file or image folder");
    video.required = true;
    FlagSpec method = MakeFlag("m", "method", ArgType::kString, "segmentation method", "auto",
                               {"auto", "color", "background", "pan"});
    s.SetDescription("extract the clip's silhouettes into keyModel1 (created if needed)")
        .AddFlag(video)
        .AddFlag(method)
        .AddFlag("o", "out", ArgType::kString,
                 "also write DIR/silhouettes/*.png and DIR/silhouettes.json");
    return s;
  }

  Status DoIt(const ArgDatabase& args, Host& host) override {
    SilhouetteOptions so;
    KEYANIM_ASSIGN_OR_RETURN(so.method, ParseMethod(args.GetString("method")));
    ProgressCallback progress = host.Progress();
    KEYANIM_ASSIGN_OR_RETURN(Silhouettes s,
                             ExtractSilhouettes(args.GetString("video"), so, progress));
    if (args.IsFlagSet("out")) KEYANIM_RETURN_IF_ERROR(WriteSilhouettes(s, args.GetString("out")));
    SetResult(fmt::format("{} silhouettes of {}x{} px ({})", s.size(), s.width, s.height,
                          MethodName(s.method)));
    return Apply(host, std::move(s), /*create_node=*/true);
  }
};

// kaAnalyze [-e/-energy F] [-nf/-noFilter]: PCA (+ Fourier filter) of the
// node's silhouettes, as keyanim analyze does on their PNGs.
class AnalyzeCommand : public NodeMemberCommand<std::optional<AnalysisModel>> {
 public:
  AnalyzeCommand() : NodeMemberCommand(&KeyModelNode::analysis, &KeyModelNode::SetAnalysis) {}

  static Syntax MakeSyntax() {
    Syntax s;
    s.SetDescription("PCA of keyModel1's silhouettes (method.md sections 2-3)")
        .AddFlag("e", "energy", ArgType::kDouble, "fraction of the energy kept", "0.95")
        .AddFlag("nf", "noFilter", ArgType::kBool, "no Fourier-filtered trajectories");
    return s;
  }

  Status DoIt(const ArgDatabase& args, Host& host) override {
    KEYANIM_ASSIGN_OR_RETURN(KeyModelNode * node, FindKeyModel(host));
    if (!node->silhouettes()) return FailedPrecondition("no silhouettes: run kaSilhouettes first");
    const Silhouettes& s = *node->silhouettes();
    AnalysisOptions ao;
    ao.pca.energy_fraction = args.GetDouble("energy");
    ao.fourier_filter = !args.GetBool("noFilter");
    KEYANIM_RETURN_IF_ERROR(ao.Validate());
    Result<AnalysisModel> model = AnalyzeFrames(SilhouetteRows(s), s.width, s.height, ao);
    if (!model.ok()) return model.status().WithContext(s.source);
    model->source_folder = s.source;
    SetResult(fmt::format("{} frames: {} components keep {:.1f}% of the energy", model->num_frames,
                          model->num_components(), 100 * model->energy_kept));
    return Apply(host, std::move(*model));
  }
};

// `note`: why phase fell back to the condition criterion, else empty.
Result<std::vector<int>> ChooseKeys(const std::string& criterion, const Eigen::MatrixXd& p,
                                    int count, const std::string& reference, std::string* note) {
  KeyModelOptions km;
  km.variant = app::kDefaultVariant;
  KEYANIM_ASSIGN_OR_RETURN(KeyCriterion c, ParseKeyCriterion(criterion));
  Eigen::MatrixXd ref;
  if (c == KeyCriterion::kOptimal) {
    if (reference.empty()) return InvalidArgument("-criterion optimal needs -reference POSES");
    KEYANIM_ASSIGN_OR_RETURN(ref, LoadPoseMatrixCsv(reference));
    if (ref.rows() != p.rows())
      return InvalidArgument(
          fmt::format("{}: {} pose rows, the clip has {} frames", reference, ref.rows(), p.rows()));
  }
  return SelectKeys(p, count, c, ref, km, note);
}

std::string JoinKeys(const std::vector<int>& keys) {
  std::string s;
  for (size_t i = 0; i < keys.size(); ++i) s += (i ? " " : "") + std::to_string(keys[i]);
  return s;
}

// kaSelectKeys [-c/-count N] [-cr/-criterion C] [-k/-keys LIST] [-r/-reference POSES]
//            | -q/-query
class SelectKeysCommand : public NodeMemberCommand<std::vector<int>> {
 public:
  SelectKeysCommand() : NodeMemberCommand(&KeyModelNode::keys, &KeyModelNode::SetKeys) {}

  static Syntax MakeSyntax() {
    Syntax s;
    FlagSpec criterion = MakeFlag("cr", "criterion", ArgType::kString, "how the keys are chosen",
                                  KeyCriterionName(app::kDefaultKeyCriterion),
                                  {"phase", "condition", "spline", "cluster", "optimal"});
    s.SetDescription("choose the key frames (0-based video frames) of keyModel1")
        .AddFlag("c", "count", ArgType::kInt, "number of keys", "4")
        .AddFlag(criterion)
        .AddFlag("k", "keys", ArgType::kIntList, "these keys instead (e.g. 3,17,40,52)")
        .AddFlag("r", "reference", ArgType::kString,
                 "pose matrix CSV of every frame, for -criterion optimal")
        .AddFlag("q", "query", ArgType::kBool, "return the current keys");
    return s;
  }

  Status DoIt(const ArgDatabase& args, Host& host) override {
    KEYANIM_ASSIGN_OR_RETURN(KeyModelNode * node, FindKeyModel(host));
    if (args.GetBool("query")) {
      SetResult(JoinKeys(node->keys()));
      return Status::Ok();
    }
    query_ = false;
    if (!node->analysis()) return FailedPrecondition("no analysis: run kaAnalyze first");
    const Eigen::MatrixXd& p = node->analysis()->KeyProjections(false);
    const int frames = static_cast<int>(p.rows());
    std::vector<int> keys;
    if (args.IsFlagSet("keys")) keys = args.GetIntList("keys");
    const int count = args.IsFlagSet("keys") ? static_cast<int>(keys.size()) : args.GetInt("count");
    if (count > frames)
      return InvalidArgument(fmt::format("{} keys but the clip has {} frames", count, frames));
    if (args.IsFlagSet("keys")) {
      KEYANIM_RETURN_IF_ERROR(ValidateKeys(keys, frames));
    } else {
      if (count < 1) return InvalidArgument(fmt::format("-count {}: needs at least 1 key", count));
      std::string note;
      Result<std::vector<int>> chosen =
          ChooseKeys(args.GetString("criterion"), p, count, args.GetString("reference"), &note);
      if (!chosen.ok()) return chosen.status();
      if (!note.empty()) host.Message(MessageLevel::kInfo, "kaSelectKeys: note: " + note);
      keys = *chosen;
    }
    SetResult(JoinKeys(keys));
    return Apply(host, std::move(keys));
  }

  bool IsUndoable() const override { return !query_; }

 private:
  bool query_ = true;
};

}  // namespace

Status RegisterModelCommands(Registry& registry) {
  KEYANIM_RETURN_IF_ERROR(registry.RegisterCommand(
      SceneEntry<SilhouettesCommand>("kaSilhouettes", &SilhouettesCommand::MakeSyntax)));
  KEYANIM_RETURN_IF_ERROR(registry.RegisterCommand(
      SceneEntry<AnalyzeCommand>("kaAnalyze", &AnalyzeCommand::MakeSyntax)));
  return registry.RegisterCommand(
      SceneEntry<SelectKeysCommand>("kaSelectKeys", &SelectKeysCommand::MakeSyntax));
}

}  // namespace keyanim::plugin::scene
