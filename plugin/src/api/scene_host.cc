#include <algorithm>

#include "keyanim/plugin/api/host.h"

namespace keyanim::plugin {

std::unique_ptr<Rig> SceneHost::SwapRig(std::unique_ptr<Rig> rig) {
  std::swap(rig_, rig);
  animation_ = Clip();
  return rig;
}

Status SceneHost::SetKeyframe(int joint, int frame, const Transform& local) {
  if (rig_ == nullptr) return FailedPrecondition("no rig loaded: cannot set a keyframe");
  const Skeleton& skeleton = rig_->skeleton;
  if (joint < 0 || joint >= skeleton.num_joints()) {
    return NotFound("joint " + std::to_string(joint) + " out of range (the rig has " +
                    std::to_string(skeleton.num_joints()) + " joints)");
  }
  if (frame < 0) return InvalidArgument("frame " + std::to_string(frame) + " is negative");
  if (animation_.has_translation.size() != skeleton.rest_local.size()) {
    animation_.has_translation.assign(skeleton.rest_local.size(), false);
  }
  // Frames before `frame` that do not exist yet hold the rest pose.
  while (animation_.num_frames() <= frame) animation_.frames.push_back(skeleton.rest_local);
  std::vector<Transform>& pose = animation_.frames[frame];
  if (pose.size() != skeleton.rest_local.size()) pose = skeleton.rest_local;
  pose[joint] = local;
  return Status::Ok();
}

Node* SceneHost::FindNode(const std::string& name) {
  for (const auto& node : nodes_) {
    if (node->name() == name) return node.get();
  }
  return nullptr;
}

Status SceneHost::AddNode(std::unique_ptr<Node> node) {
  if (node == nullptr) return InvalidArgument("cannot add a null node");
  if (FindNode(node->name()) != nullptr) {
    return InvalidArgument("a node named '" + node->name() + "' already exists");
  }
  nodes_.push_back(std::move(node));
  return Status::Ok();
}

std::unique_ptr<Node> SceneHost::RemoveNode(const std::string& name) {
  for (auto it = nodes_.begin(); it != nodes_.end(); ++it) {
    if ((*it)->name() == name) {
      std::unique_ptr<Node> node = std::move(*it);
      nodes_.erase(it);
      return node;
    }
  }
  return nullptr;
}

std::vector<std::string> SceneHost::NodeNames() const {
  std::vector<std::string> names;
  for (const auto& node : nodes_) names.push_back(node->name());
  std::sort(names.begin(), names.end());
  return names;
}

void SceneHost::Message(MessageLevel level, const std::string& text) {
  messages_.emplace_back(level, text);
}

}  // namespace keyanim::plugin
