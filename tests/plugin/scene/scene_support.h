// The scene tests' harness: the plugin loaded by path into a registry, a
// SceneHost over it and an undo stack, torn down in the order the loader
// requires (commands and nodes before the library).
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "keyanim/plugin/api/host.h"
#include "keyanim/plugin/api/loader.h"
#include "keyanim/plugin/api/registry.h"

namespace keyanim::plugin::testing {

class LoadedScene {
 public:
  LoadedScene() : host_(&registry_) {
    host_.SetQuiet(true);
    auto lib = PluginLibrary::Load(KEYANIM_PLUGIN_PATH, registry_);
    if (lib.ok()) {
      library_ = std::move(*lib);
    } else {
      load_error_ = lib.status().message();
    }
  }
  ~LoadedScene() {
    undo_.Clear();
    host_.ClearNodes();
    host_.SwapRig(nullptr);
    if (library_) (void)library_->Unload();
  }

  bool loaded() const { return library_ != nullptr; }
  const std::string& load_error() const { return load_error_; }
  Registry& registry() { return registry_; }
  SceneHost& host() { return host_; }
  UndoStack& undo() { return undo_; }

  // Runs one command line; a finished undoable command goes on the stack.
  // The result text, or the error as "ERROR: message".
  std::string Run(const std::string& line) {
    auto command = Execute(registry_, host_, line);
    if (!command.ok()) return "ERROR: " + command.status().message();
    std::string result = (*command)->result();
    undo_.Push(std::move(*command));
    return result;
  }
  // The error message of a command line that must fail ("" if it succeeded).
  std::string Error(const std::string& line) {
    auto command = Execute(registry_, host_, line);
    return command.ok() ? std::string() : command.status().message();
  }

 private:
  Registry registry_;
  std::unique_ptr<PluginLibrary> library_;  // declared before host_: outlives nothing it made
  SceneHost host_;
  UndoStack undo_;
  std::string load_error_;
};

}  // namespace keyanim::plugin::testing

#define KEYANIM_ASSERT_RUN(scene, line)                                           \
  [&]() {                                                                         \
    std::string _r = (scene).Run(line);                                           \
    EXPECT_EQ(_r.rfind("ERROR: ", 0), std::string::npos) << (line) << ": " << _r; \
    return _r;                                                                    \
  }()
