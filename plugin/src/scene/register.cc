// The scene commands and the keyModel node type (keyanim/plugin/commands.h),
// and the helpers they share.
#include "keyanim/base/file_util.h"
#include "keyanim/plugin/commands.h"
#include "scene_internal.h"

namespace keyanim::plugin {

namespace scene {

Result<KeyModelNode*> FindKeyModel(Host& host) {
  Node* node = host.FindNode(kKeyModelNodeName);
  if (node == nullptr)
    return FailedPrecondition(std::string("no ") + kKeyModelNodeName +
                              " node: run kaSilhouettes first");
  auto* model = dynamic_cast<KeyModelNode*>(node);
  if (model == nullptr)
    return FailedPrecondition(std::string(kKeyModelNodeName) + " is a '" + node->type_name() +
                              "' node, not a " + kKeyModelNodeType + " node");
  return model;
}

Result<const Rig*> RequireRig(const Host& host) {
  const Rig* rig = host.GetRig();
  if (rig == nullptr) return FailedPrecondition("no rig: run kaLoadRig first");
  return rig;
}

std::string RigName(const Rig& rig) {
  return rig.source_path.empty() ? std::string("the rig") : BaseName(rig.source_path);
}

Status CheckSameSkeleton(const KeyPoseSet& poses, const Rig& rig) {
  if (poses.skeleton.names != rig.skeleton.names)
    return FailedPrecondition("the key poses were set on " + poses.rig_name +
                              ", whose joints differ from " + RigName(rig) +
                              "'s: run kaKeyPose again");
  return Status::Ok();
}

}  // namespace scene

Status RegisterSceneCommands(Registry& registry) {
  NodeEntry node;
  node.type_name = kKeyModelNodeType;
  node.create = &KeyModelNode::Create;
  KEYANIM_RETURN_IF_ERROR(registry.RegisterNode(node));
  KEYANIM_RETURN_IF_ERROR(scene::RegisterRigCommands(registry));
  KEYANIM_RETURN_IF_ERROR(scene::RegisterModelCommands(registry));
  KEYANIM_RETURN_IF_ERROR(scene::RegisterPoseCommands(registry));
  return scene::RegisterBakeCommands(registry);
}

}  // namespace keyanim::plugin
