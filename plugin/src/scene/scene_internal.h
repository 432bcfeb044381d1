// Pieces shared by the scene commands (not a public API).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "keyanim/plugin/api/command.h"
#include "keyanim/plugin/api/host.h"
#include "keyanim/plugin/api/registry.h"
#include "keyanim/plugin/scene/key_model_node.h"

namespace keyanim::plugin::scene {

// The scene's keyModel1, or FailedPrecondition "no keyModel node: run
// kaSilhouettes first" (or "... is not a keyModel node").
Result<KeyModelNode*> FindKeyModel(Host& host);
// The rig, or FailedPrecondition "no rig: run kaLoadRig first".
Result<const Rig*> RequireRig(const Host& host);
// The rig's file name, for messages.
std::string RigName(const Rig& rig);
// Key poses on `rig` for `node`'s keys match its skeleton by name and count.
Status CheckSameSkeleton(const KeyPoseSet& poses, const Rig& rig);

// The registration of each scene command file (register.cc calls them).
Status RegisterRigCommands(Registry& registry);    // kaLoadRig, kaCurrentTime
Status RegisterModelCommands(Registry& registry);  // kaSilhouettes, kaAnalyze, kaSelectKeys
Status RegisterPoseCommands(Registry& registry);   // kaKeyPose, kaPredict
Status RegisterBakeCommands(Registry& registry);   // kaBake, kaExport, kaEvaluate

// A scene command's registry entry (argv_subcommand false: exec / script /
// console only).
template <typename T>
CommandEntry SceneEntry(const char* name, SyntaxCreator syntax) {
  CommandEntry e;
  e.name = name;
  e.create = &CreateCommand<T>;
  e.syntax = syntax;
  return e;
}

}  // namespace keyanim::plugin::scene
