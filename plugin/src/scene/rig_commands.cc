// kaLoadRig (a rig file into the scene) and kaCurrentTime (the scene's time).
#include <fmt/format.h>

#include "keyanim/base/file_util.h"
#include "keyanim/exporter/rig_import.h"
#include "scene_internal.h"

namespace keyanim::plugin::scene {

namespace {

// kaLoadRig FILE [-a/-animation NAME]: the rig replaces the scene's; with
// -animation, that animation of the file becomes the scene's keyframes.
class LoadRigCommand : public Command {
 public:
  static Syntax MakeSyntax() {
    Syntax s;
    s.SetDescription("load a rig (glb, gltf, fbx, dae) into the scene")
        .AddArg("file", ArgType::kString, "the rig file")
        .AddFlag("a", "animation", ArgType::kString,
                 "put this animation of the file on the scene's timeline");
    return s;
  }

  Status DoIt(const ArgDatabase& args, Host& host) override {
    const std::string path = args.Arg(0);
    KEYANIM_ASSIGN_OR_RETURN(Rig rig, ImportRig(path));
    if (args.IsFlagSet("animation")) {
      const std::string name = args.GetString("animation");
      const Clip* clip = rig.FindClip(name);
      if (clip == nullptr) return NotFound(BaseName(path) + ": no animation named '" + name + "'");
      new_animation_ = *clip;
    }
    SetResult(fmt::format("{}: {} joints, {} meshes, {} animations, pelvis '{}'", BaseName(path),
                          rig.skeleton.num_joints(), rig.meshes.size(), rig.clips.size(),
                          rig.skeleton.names[rig.PelvisJoint()]));
    rig_ = std::make_unique<Rig>(std::move(rig));
    previous_animation_ = host.GetAnimation();
    return RedoIt(host);
  }

  Status RedoIt(Host& host) override {
    // The command holds whichever rig is not in the scene: swapping is exact.
    rig_ = host.SwapRig(std::move(rig_));
    host.SetAnimation(new_animation_);
    return Status::Ok();
  }

  Status UndoIt(Host& host) override {
    rig_ = host.SwapRig(std::move(rig_));
    host.SetAnimation(previous_animation_);
    return Status::Ok();
  }

  bool IsUndoable() const override { return true; }

 private:
  std::unique_ptr<Rig> rig_;
  Clip new_animation_, previous_animation_;
};

// kaCurrentTime [-t/-time F] | -q/-query: the host's time (and keyModel1's
// `time` input, which follows it like Maya's time1.outTime).
class CurrentTimeCommand : public Command {
 public:
  static Syntax MakeSyntax() {
    Syntax s;
    s.SetDescription("set or query the scene's current time (frames)")
        .AddFlag("t", "time", ArgType::kDouble, "the new time, in frames")
        .AddFlag("q", "query", ArgType::kBool, "return the current time");
    return s;
  }

  Status DoIt(const ArgDatabase& args, Host& host) override {
    const bool query = args.GetBool("query");
    if (query == args.IsFlagSet("time")) return InvalidArgument("give either -time F or -query");
    if (query) {
      SetResult(fmt::format("{}", host.CurrentTime()));
      return Status::Ok();
    }
    undoable_ = true;
    new_time_ = args.GetDouble("time");
    previous_time_ = host.CurrentTime();
    if (Node* node = host.FindNode(kKeyModelNodeName)) {
      KEYANIM_ASSIGN_OR_RETURN(std::vector<double> t, node->GetInput("time"));
      previous_node_time_ = t;
    }
    SetResult(fmt::format("{}", new_time_));
    return RedoIt(host);
  }

  Status RedoIt(Host& host) override {
    host.SetCurrentTime(new_time_);
    if (!previous_node_time_.empty()) {
      Node* node = host.FindNode(kKeyModelNodeName);
      if (node != nullptr) KEYANIM_RETURN_IF_ERROR(node->SetInput("time", {new_time_}));
    }
    return Status::Ok();
  }

  Status UndoIt(Host& host) override {
    host.SetCurrentTime(previous_time_);
    if (!previous_node_time_.empty()) {
      Node* node = host.FindNode(kKeyModelNodeName);
      if (node != nullptr) KEYANIM_RETURN_IF_ERROR(node->SetInput("time", previous_node_time_));
    }
    return Status::Ok();
  }

  bool IsUndoable() const override { return undoable_; }

 private:
  bool undoable_ = false;
  double new_time_ = 0, previous_time_ = 0;
  std::vector<double> previous_node_time_;  // empty: there was no keyModel1
};

}  // namespace

Status RegisterRigCommands(Registry& registry) {
  KEYANIM_RETURN_IF_ERROR(registry.RegisterCommand(
      SceneEntry<LoadRigCommand>("kaLoadRig", &LoadRigCommand::MakeSyntax)));
  return registry.RegisterCommand(
      SceneEntry<CurrentTimeCommand>("kaCurrentTime", &CurrentTimeCommand::MakeSyntax));
}

}  // namespace keyanim::plugin::scene
