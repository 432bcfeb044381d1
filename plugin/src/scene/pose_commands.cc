// kaKeyPose (the animator's poses at the keys) and kaPredict (the key model's
// fit), on keyModel1. Key poses load through LoadKeyPoses and the weights come
// from ComputeKeyWeights, the calls `keyanim predict` makes.
#include <fmt/format.h>

#include <sstream>

#include "keyanim/app/key_model_fit.h"
#include "keyanim/app/key_poses.h"
#include "keyanim/app/render_weights.h"
#include "keyanim/base/file_util.h"
#include "node_member_command.h"

namespace keyanim::plugin::scene {

namespace {

Result<Eigen::Vector3d> ParseRotate(const std::string& text) {
  std::istringstream in(text);
  Eigen::Vector3d v;
  std::string extra;
  if (!(in >> v.x() >> v.y() >> v.z()) || (in >> extra) || !v.allFinite())
    return InvalidArgument("-rotate expects \"X Y Z\" (degrees), got '" + text + "'");
  return v;
}

// The current key poses carried over to `keys`: a key keeps its pose when
// the set had one for its frame on this rig, else it starts at rest.
KeyPoseSet PosesForKeys(const std::optional<KeyPoseSet>& current, const Rig& rig,
                        const std::vector<int>& keys) {
  KeyPoseSet set;
  set.skeleton = rig.skeleton;
  set.pelvis = rig.PelvisJoint();
  set.rig_size = rig.Size();
  set.rig_name = RigName(rig);
  set.poses.source_path = "kaKeyPose";
  const bool same_rig = current && CheckSameSkeleton(*current, rig).ok();
  for (int k : keys) {
    std::vector<Transform> pose = rig.skeleton.rest_local;
    if (same_rig) {
      const std::vector<int>& old = current->poses.key_frames;
      for (size_t i = 0; i < old.size(); ++i)
        if (old[i] == k) pose = current->poses.poses[i];
    }
    set.poses.key_frames.push_back(k);
    set.poses.poses.push_back(std::move(pose));
  }
  return set;
}

// kaKeyPose -k/-key F [-j/-joint NAME -r/-rotate "X Y Z"]...  (set joints of
//           key F's pose, rest-relative XYZ Euler degrees)
//         | -p/-poses FILE [-fm/-frameMap clip.json]         (every key, LoadKeyPoses)
//         | -q/-query [-k F] [-j NAME]...                     (read)
class KeyPoseCommand : public NodeMemberCommand<std::optional<KeyPoseSet>> {
 public:
  KeyPoseCommand() : NodeMemberCommand(&KeyModelNode::key_poses, &KeyModelNode::SetKeyPoses) {}

  static Syntax MakeSyntax() {
    Syntax s;
    FlagSpec joint = MakeFlag("j", "joint", ArgType::kString, "a joint of the rig (with -rotate)");
    joint.multi_use = true;
    FlagSpec rotate = MakeFlag("r", "rotate", ArgType::kString,
                               "\"X Y Z\": the joint's rest-relative rotation, XYZ Euler degrees");
    rotate.multi_use = true;
    s.SetDescription("set, load or query the key poses of keyModel1")
        .AddFlag("k", "key", ArgType::kInt, "the key, by its video frame (one of kaSelectKeys')")
        .AddFlag(joint)
        .AddFlag(rotate)
        .AddFlag("p", "poses", ArgType::kString,
                 "every key's pose from a gt.csv, key poses JSON or rig file")
        .AddFlag("fm", "frameMap", ArgType::kString, "clip.json: video frame -> animation frame")
        .AddFlag("q", "query", ArgType::kBool,
                 "return the poses: lines \"KEY JOINT X Y Z\" (rest-relative XYZ Euler deg)");
    return s;
  }

  Status DoIt(const ArgDatabase& args, Host& host) override {
    KEYANIM_ASSIGN_OR_RETURN(KeyModelNode * node, FindKeyModel(host));
    if (args.GetBool("query")) {
      if (args.IsFlagSet("poses") || args.IsFlagSet("rotate"))
        return InvalidArgument("-query reads the poses: no -poses or -rotate with it");
      return Query(args, *node);
    }
    query_ = false;
    KEYANIM_ASSIGN_OR_RETURN(const Rig* rig, RequireRig(host));
    if (node->keys().empty()) return FailedPrecondition("no keys: run kaSelectKeys first");
    if (args.IsFlagSet("poses")) {
      if (args.IsFlagSet("joint") || args.IsFlagSet("key"))
        return InvalidArgument("-poses sets every key: no -key or -joint with it");
      const std::string path = args.GetString("poses");
      KEYANIM_ASSIGN_OR_RETURN(
          KeyPoses poses,
          app::LoadKeyPoses({path, "", args.GetString("frameMap")}, *rig, node->keys()));
      KeyPoseSet set = PosesForKeys(std::nullopt, *rig, {});
      set.poses = std::move(poses);
      SetResult(fmt::format("{} key poses from {}", set.poses.num_keys(), BaseName(path)));
      return Apply(host, std::move(set));
    }
    return SetJoints(args, host, *node, *rig);
  }

  bool IsUndoable() const override { return !query_; }

 private:
  Status SetJoints(const ArgDatabase& args, Host& host, KeyModelNode& node, const Rig& rig) {
    if (!args.IsFlagSet("key")) return InvalidArgument("give -key F with -joint/-rotate");
    const int uses = args.FlagUses("joint");
    if (uses == 0 || uses != args.FlagUses("rotate"))
      return InvalidArgument(
          fmt::format("give -joint NAME -rotate \"X Y Z\" pairs ({} -joint, {} "
                      "-rotate)",
                      uses, args.FlagUses("rotate")));
    const int key = args.GetInt("key");
    KeyPoseSet set = PosesForKeys(node.key_poses(), rig, node.keys());
    int k = -1;
    for (int i = 0; i < set.poses.num_keys(); ++i)
      if (set.poses.key_frames[i] == key) k = i;
    if (k < 0)
      return NotFound(fmt::format("frame {} is not a key (keys {})", key, FormatKeys(node.keys())));
    for (int u = 0; u < uses; ++u) {
      const std::string name = args.GetString("joint", u);
      const int j = rig.skeleton.Find(name);
      if (j < 0) return NotFound("joint '" + name + "' is not in " + RigName(rig));
      KEYANIM_ASSIGN_OR_RETURN(Eigen::Vector3d euler, ParseRotate(args.GetString("rotate", u)));
      set.poses.poses[k][j].rotation =
          LocalFromRestRelative(rig.skeleton, j, FromEulerXyzDeg(euler));
    }
    SetResult(fmt::format("key {}: {} joint(s) set", key, uses));
    return Apply(host, std::move(set));
  }

  Status Query(const ArgDatabase& args, const KeyModelNode& node) {
    if (!node.key_poses()) return FailedPrecondition("no key poses: run kaKeyPose first");
    const KeyPoseSet& set = *node.key_poses();
    const Skeleton& s = set.skeleton;
    std::vector<int> joints;
    for (int u = 0; u < args.FlagUses("joint"); ++u) {
      const int j = s.Find(args.GetString("joint", u));
      if (j < 0)
        return NotFound("joint '" + args.GetString("joint", u) + "' is not in " + set.rig_name);
      joints.push_back(j);
    }
    if (joints.empty())
      for (int j = 0; j < s.num_joints(); ++j) joints.push_back(j);
    bool found = !args.IsFlagSet("key");
    std::string out;
    for (int k = 0; k < set.poses.num_keys(); ++k) {
      const int frame = set.poses.key_frames[k];
      if (args.IsFlagSet("key") && frame != args.GetInt("key")) continue;
      found = true;
      for (int j : joints) {
        const Eigen::Vector3d e =
            ToEulerXyzDeg(s.rest_local[j].rotation.conjugate() * set.poses.poses[k][j].rotation);
        out +=
            fmt::format("{} {} {:.10g} {:.10g} {:.10g}\n", frame, s.names[j], e.x(), e.y(), e.z());
      }
    }
    if (!found)
      return NotFound(fmt::format("frame {} is not a key (keys {})", args.GetInt("key"),
                                  FormatKeys(set.poses.key_frames)));
    SetResult(out);
    return Status::Ok();
  }

  bool query_ = true;
};

// kaPredict [-es/-estimator E] [-va/-variant V] [-b/-blend B] [-f/-fourier]
class PredictCommand : public NodeMemberCommand<std::optional<FittedKeyModel>> {
 public:
  PredictCommand() : NodeMemberCommand(&KeyModelNode::model, &KeyModelNode::SetModel) {}

  static Syntax MakeSyntax() {
    Syntax s;
    FlagSpec variant = MakeFlag("va", "variant", ArgType::kString, "key model variant",
                                KeyModelVariantName(app::kDefaultVariant), {"affine", "linear"});
    FlagSpec blend =
        MakeFlag("b", "blend", ArgType::kString, "rotation blend",
                 BlendSpaceName(app::kDefaultBlend), {"quaternion", "euler", "logmap"});
    FlagSpec estimator = MakeFlag("es", "estimator", ArgType::kString,
                                  "weights from: phase (gait-phase interpolation; the affine "
                                  "key model on a clip without a gait period), keyModel (the "
                                  "study's), rbf, or render (phase refined against the "
                                  "analysis's silhouettes)",
                                  "phase", {"phase", "keyModel", "rbf", "render"});
    s.SetDescription("fit keyModel1's key model: every frame's weights over the key poses")
        .AddFlag(estimator)
        .AddFlag(variant)
        .AddFlag(blend)
        .AddFlag("f", "fourier", ArgType::kBool, "on the Fourier-filtered trajectories");
    return s;
  }

  Status DoIt(const ArgDatabase& args, Host& host) override {
    KEYANIM_ASSIGN_OR_RETURN(KeyModelNode * node, FindKeyModel(host));
    if (!node->key_poses()) return FailedPrecondition("no key poses: run kaKeyPose first");
    if (!node->analysis()) return FailedPrecondition("no analysis: run kaAnalyze first");
    if (node->keys().empty()) return FailedPrecondition("no keys: run kaSelectKeys first");
    const KeyPoseSet& poses = *node->key_poses();
    if (poses.poses.key_frames != node->keys())
      return FailedPrecondition("the key poses are for keys " + FormatKeys(poses.poses.key_frames) +
                                ", the keys are " + FormatKeys(node->keys()) + ": run kaKeyPose");
    KEYANIM_ASSIGN_OR_RETURN(const Rig* rig, RequireRig(host));
    KEYANIM_RETURN_IF_ERROR(CheckSameSkeleton(poses, *rig));
    FitOptions fo;
    const std::string estimator = args.GetString("estimator");
    fo.estimator = estimator == "rbf"      ? app::WeightSource::kRbf
                   : estimator == "phase"  ? app::WeightSource::kPhase
                   : estimator == "render" ? app::WeightSource::kRender
                                           : app::WeightSource::kKeyModel;
    KEYANIM_ASSIGN_OR_RETURN(fo.variant, ParseKeyModelVariant(args.GetString("variant")));
    KEYANIM_ASSIGN_OR_RETURN(fo.blend, ParseBlendSpace(args.GetString("blend")));
    fo.fourier = args.GetBool("fourier");
    if (fo.fourier && node->analysis()->filtered_trajectories.size() == 0)
      return FailedPrecondition("-fourier: the analysis has no filtered trajectories (-noFilter)");
    Result<FittedKeyModel> fitted = FitKeyModel(*node->analysis(), node->keys(), fo);
    if (!fitted.ok()) return fitted.status().WithContext(node->analysis()->source_folder);
    std::string render;
    if (fitted->estimator == app::WeightSource::kRender) {
      if (!node->silhouettes())
        return FailedPrecondition("-estimator render: no silhouettes: run kaSilhouettes first");
      KEYANIM_RETURN_IF_ERROR(
          app::RefineByRendering(*rig, poses.poses, *node->silhouettes(), &*fitted, &render));
      render = "; " + render;
    }
    SetResult(fmt::format("{} frames, {} keys ({}): {}{}", fitted->num_frames(),
                          fitted->keys.size(), BlendSpaceName(fo.blend),
                          app::WeightsSummary(*fitted),
                          fitted->note.empty() ? "" : " (note: " + fitted->note + ")") +
              render);
    return Apply(host, std::move(*fitted));
  }
};

}  // namespace

Status RegisterPoseCommands(Registry& registry) {
  KEYANIM_RETURN_IF_ERROR(registry.RegisterCommand(
      SceneEntry<KeyPoseCommand>("kaKeyPose", &KeyPoseCommand::MakeSyntax)));
  return registry.RegisterCommand(
      SceneEntry<PredictCommand>("kaPredict", &PredictCommand::MakeSyntax));
}

}  // namespace keyanim::plugin::scene
