// The commands and node types a host knows, registered by plugins from their
// initializePlugin() the way MFnPlugin::registerCommand / registerNode do,
// and the one way every host runs a command: Execute().
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/plugin/api/command.h"
#include "keyanim/plugin/api/host.h"
#include "keyanim/plugin/api/node.h"

namespace keyanim::plugin {

struct CommandEntry {
  std::string name;  // one word ("kaPredict") or a group and a word ("rig info")
  CommandCreator create = nullptr;
  SyntaxCreator syntax = nullptr;
  std::string owner;  // the plugin that registered it (its path), for unloading
  // Shown by the batch host as a `keyanim NAME` subcommand (the file-based
  // commands); scene commands (kaLoadRig, ...) run through exec/script/console.
  bool argv_subcommand = false;
};

struct NodeEntry {
  std::string type_name;
  NodeCreator create = nullptr;
  std::string owner;
};

class Registry {
 public:
  // Errors: empty name or null creator, or a name already registered.
  Status RegisterCommand(CommandEntry entry);
  Status DeregisterCommand(const std::string& name);
  Status RegisterNode(NodeEntry entry);
  Status DeregisterNode(const std::string& type_name);
  // Drops everything `owner` registered (uninitializePlugin's fallback).
  void DeregisterOwner(const std::string& owner);

  const CommandEntry* FindCommand(const std::string& name) const;
  const NodeEntry* FindNode(const std::string& type_name) const;
  std::vector<std::string> CommandNames() const;  // sorted
  std::vector<std::string> NodeTypes() const;     // sorted
  // Error: unknown type, or the creator returned nullptr.
  Result<std::unique_ptr<Node>> CreateNode(const std::string& type_name,
                                           const std::string& name) const;

  // The owner recorded for registrations made while a plugin initialises
  // (set by the loader around initializePlugin).
  void SetCurrentOwner(std::string owner) { current_owner_ = std::move(owner); }
  // (Additive, API helper) the owner set above; empty outside initializePlugin.
  const std::string& CurrentOwner() const { return current_owner_; }

 private:
  std::map<std::string, CommandEntry> commands_;
  std::map<std::string, NodeEntry> nodes_;
  std::string current_owner_;
};

// Runs one command line: tokenizes it (TokenizeCommandLine), matches the
// longest registered name ("rig info x.glb" -> "rig info"), parses the rest
// against the command's Syntax, creates the command and calls DoIt(). Returns
// the finished command (undoable ones go on the caller's UndoStack), or the
// error, prefixed with the command name. `help` and `help NAME` are built in.
Result<std::unique_ptr<Command>> Execute(const Registry& registry, Host& host,
                                         const std::string& command_line);
// The same for a known command name and its argument tokens, unparsed (the
// argv host: the shell split them, CLI11 checked their shape).
Result<std::unique_ptr<Command>> Execute(const Registry& registry, Host& host,
                                         const std::string& name,
                                         const std::vector<std::string>& arguments);
// The same with arguments already parsed (an adapter with its own parser).
Result<std::unique_ptr<Command>> Execute(const Registry& registry, Host& host,
                                         const std::string& name, const ArgDatabase& args);

// Undo / redo of finished commands (Maya's undo queue). Commands that are not
// undoable are not kept. A new Push() clears the redo side.
class UndoStack {
 public:
  void Push(std::unique_ptr<Command> command);
  // Error: nothing to undo / redo, or the command's own UndoIt/RedoIt error
  // (the stack is then left unchanged).
  Status Undo(Host& host);
  Status Redo(Host& host);
  bool CanUndo() const { return !done_.empty(); }
  bool CanRedo() const { return !undone_.empty(); }
  void Clear();  // before unloading the plugin whose commands it holds

 private:
  std::vector<std::unique_ptr<Command>> done_, undone_;
};

// A script: one command per line; blank lines and `//` comments (whole-line
// or trailing) are skipped. Stops at the first error, returned as
// "FILE:LINE: message". Finished undoable commands go on `undo` if given.
// Each command's result is passed to host.Message(kInfo, ...) when non-empty.
// `${name}` in a line is replaced by variables[name] before it is parsed
// (`keyanim script FILE -D clip=...`); an undefined variable is an error
// naming it. The lines `undo` and `redo` act on `undo` (an error without it).
Status RunScript(const Registry& registry, Host& host, const std::string& path,
                 UndoStack* undo = nullptr,
                 const std::map<std::string, std::string>& variables = {});

}  // namespace keyanim::plugin
