// The undo pattern of the scene commands that change keyModel1: DoIt works
// out the new value of one node member, Apply() records the previous one and
// calls RedoIt(); UndoIt() puts the previous value back. A command that had
// to create keyModel1 removes it again on undo (and keeps it for redo), so
// the scene is restored exactly.
#pragma once

#include <memory>
#include <utility>

#include "scene_internal.h"

namespace keyanim::plugin::scene {

template <typename T>
class NodeMemberCommand : public Command {
 public:
  using Getter = const T& (KeyModelNode::*)() const;
  using Setter = void (KeyModelNode::*)(T);

  NodeMemberCommand(Getter get, Setter set) : get_(get), set_(set) {}

  Status RedoIt(Host& host) override {
    if (held_node_) KEYANIM_RETURN_IF_ERROR(host.AddNode(std::move(held_node_)));
    KEYANIM_ASSIGN_OR_RETURN(KeyModelNode * node, FindKeyModel(host));
    (node->*set_)(new_value_);
    return Status::Ok();
  }

  Status UndoIt(Host& host) override {
    KEYANIM_ASSIGN_OR_RETURN(KeyModelNode * node, FindKeyModel(host));
    if (created_node_) {
      held_node_ = host.RemoveNode(kKeyModelNodeName);
      return Status::Ok();
    }
    (node->*set_)(previous_value_);
    return Status::Ok();
  }

  bool IsUndoable() const override { return true; }

 protected:
  // Ends DoIt: `value` becomes the member. Without keyModel1 in the scene,
  // it is created when `create_node`, else FindKeyModel's error is returned.
  Status Apply(Host& host, T value, bool create_node = false) {
    new_value_ = std::move(value);
    Result<KeyModelNode*> node = FindKeyModel(host);
    if (node.ok()) {
      previous_value_ = ((*node)->*get_)();
    } else if (create_node && host.FindNode(kKeyModelNodeName) == nullptr) {
      created_node_ = true;
      held_node_ = KeyModelNode::Create(kKeyModelNodeName);
    } else {
      return node.status();
    }
    return RedoIt(host);
  }

 private:
  Getter get_;
  Setter set_;
  T new_value_{}, previous_value_{};
  bool created_node_ = false;
  std::unique_ptr<Node> held_node_;  // keyModel1 while this command has it out of the scene
};

}  // namespace keyanim::plugin::scene
