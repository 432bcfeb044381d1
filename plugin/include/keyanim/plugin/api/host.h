// What a host (the batch `keyanim`, the viewer, a Maya or Blender adapter)
// offers the plugin: the scene (one rig, its keyframed animation, the
// current time, the nodes), messages and progress, and a way to run further
// commands. The plugin touches nothing else of its host.
//
// Coordinate space: the rig and the animation are in keyanim model space
// (skeleton.h: +Y up, +Z forward, rig units); keyframes are joint-local
// transforms, the same as Clip::frames. Time is in frames (0-based) of the
// scene's animation.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "keyanim/anim/clip.h"
#include "keyanim/base/status.h"
#include "keyanim/plugin/api/node.h"
#include "keyanim/plugin/progress.h"
#include "keyanim/rig/rig.h"

namespace keyanim::plugin {

class Registry;

enum class MessageLevel { kInfo, kWarning, kError };

class Host {
 public:
  virtual ~Host() = default;

  // --- scene: the rig. nullptr until a rig is loaded. Owned by the host.
  virtual const Rig* GetRig() const = 0;
  // Replaces the scene's rig and returns the previous one (nullptr if none),
  // so that a command can undo. Clears the animation (it belonged to the
  // previous rig's joints) — callers that undo restore it with SetAnimation.
  virtual std::unique_ptr<Rig> SwapRig(std::unique_ptr<Rig> rig) = 0;

  // --- keyframes: the scene's animation of the rig's joints, one keyframe
  // per joint per frame. Empty (no frames) until something is baked.
  virtual const Clip& GetAnimation() const = 0;
  virtual void SetAnimation(Clip clip) = 0;
  // One keyframe: joint-local transform of `joint` at integer `frame`
  // (frames between are filled with the rest pose). Error: no rig, joint or
  // frame out of range (frame < 0).
  virtual Status SetKeyframe(int joint, int frame, const Transform& local) = 0;

  // --- time, in frames.
  virtual double CurrentTime() const = 0;
  virtual void SetCurrentTime(double frame) = 0;

  // --- nodes, by unique name; the host owns them.
  virtual Node* FindNode(const std::string& name) = 0;
  // Error: a node of that name exists.
  virtual Status AddNode(std::unique_ptr<Node> node) = 0;
  // nullptr when absent.
  virtual std::unique_ptr<Node> RemoveNode(const std::string& name) = 0;
  virtual std::vector<std::string> NodeNames() const = 0;  // sorted

  // --- messages and progress.
  virtual void Message(MessageLevel level, const std::string& text) = 0;
  // For long jobs (silhouettes, key search); may be an empty function.
  virtual ProgressCallback Progress() = 0;
  virtual bool Quiet() const = 0;

  // --- commands: runs one more command line through the host's registry
  // (MGlobal::executeCommand) and returns its result. nullptr registry:
  // the host runs no nested commands.
  virtual const Registry* GetRegistry() const = 0;
};

// An in-memory scene implementing everything but Message(): the base of the
// batch host and the viewer host, and what tests use. Messages of a plain
// SceneHost are kept in messages() (for tests).
class SceneHost : public Host {
 public:
  explicit SceneHost(const Registry* registry = nullptr) : registry_(registry) {}
  const Rig* GetRig() const override { return rig_.get(); }
  std::unique_ptr<Rig> SwapRig(std::unique_ptr<Rig> rig) override;
  const Clip& GetAnimation() const override { return animation_; }
  void SetAnimation(Clip clip) override { animation_ = std::move(clip); }
  Status SetKeyframe(int joint, int frame, const Transform& local) override;
  double CurrentTime() const override { return time_; }
  void SetCurrentTime(double frame) override { time_ = frame; }
  Node* FindNode(const std::string& name) override;
  Status AddNode(std::unique_ptr<Node> node) override;
  std::unique_ptr<Node> RemoveNode(const std::string& name) override;
  std::vector<std::string> NodeNames() const override;
  void Message(MessageLevel level, const std::string& text) override;
  ProgressCallback Progress() override { return progress_; }
  bool Quiet() const override { return quiet_; }
  const Registry* GetRegistry() const override { return registry_; }

  void SetProgress(ProgressCallback progress) { progress_ = std::move(progress); }
  void SetQuiet(bool quiet) { quiet_ = quiet; }
  void SetRegistry(const Registry* registry) { registry_ = registry; }
  const std::vector<std::pair<MessageLevel, std::string>>& messages() const { return messages_; }
  // Drops every node (call before unloading the plugin that made them).
  void ClearNodes() { nodes_.clear(); }

 private:
  const Registry* registry_;
  std::unique_ptr<Rig> rig_;
  Clip animation_;
  double time_ = 0;
  std::vector<std::unique_ptr<Node>> nodes_;
  std::vector<std::pair<MessageLevel, std::string>> messages_;
  ProgressCallback progress_;
  bool quiet_ = false;
};

}  // namespace keyanim::plugin
