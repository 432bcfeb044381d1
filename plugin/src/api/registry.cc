#include "keyanim/plugin/api/registry.h"

#include <algorithm>
#include <exception>
#include <fstream>
#include <new>
#include <sstream>

namespace keyanim::plugin {

// ---------------------------------------------------------------- registry

namespace {

// Registration and removal of commands and node types: the same rules, with
// `kind` ("command", "node type") in the messages. An entry without an
// owner takes the library being loaded.
template <class Entry>
Status AddEntry(std::map<std::string, Entry>* table, const char* kind, const std::string& name,
                const std::string& current_owner, Entry entry) {
  if (name.empty())
    return InvalidArgument(std::string("cannot register a ") + kind + " without a name");
  if (entry.create == nullptr)
    return InvalidArgument(std::string(kind) + " '" + name + "': no creator function");
  if (entry.owner.empty()) entry.owner = current_owner;
  auto it = table->find(name);
  if (it != table->end())
    return InvalidArgument(std::string(kind) + " '" + name + "' is already registered" +
                           (it->second.owner.empty() ? "" : " by " + it->second.owner));
  table->emplace(name, std::move(entry));
  return Status::Ok();
}

template <class Entry>
Status RemoveEntry(std::map<std::string, Entry>* table, const char* kind, const std::string& name) {
  if (table->erase(name) == 0)
    return NotFound(std::string("no ") + kind + " '" + name + "' is registered");
  return Status::Ok();
}

}  // namespace

Status Registry::RegisterCommand(CommandEntry entry) {
  const std::string name = entry.name;
  return AddEntry(&commands_, "command", name, current_owner_, std::move(entry));
}

Status Registry::DeregisterCommand(const std::string& name) {
  return RemoveEntry(&commands_, "command", name);
}

Status Registry::RegisterNode(NodeEntry entry) {
  const std::string name = entry.type_name;
  return AddEntry(&nodes_, "node type", name, current_owner_, std::move(entry));
}

Status Registry::DeregisterNode(const std::string& type_name) {
  return RemoveEntry(&nodes_, "node type", type_name);
}

void Registry::DeregisterOwner(const std::string& owner) {
  for (auto it = commands_.begin(); it != commands_.end();) {
    it = it->second.owner == owner ? commands_.erase(it) : std::next(it);
  }
  for (auto it = nodes_.begin(); it != nodes_.end();) {
    it = it->second.owner == owner ? nodes_.erase(it) : std::next(it);
  }
}

const CommandEntry* Registry::FindCommand(const std::string& name) const {
  auto it = commands_.find(name);
  return it == commands_.end() ? nullptr : &it->second;
}

const NodeEntry* Registry::FindNode(const std::string& type_name) const {
  auto it = nodes_.find(type_name);
  return it == nodes_.end() ? nullptr : &it->second;
}

std::vector<std::string> Registry::CommandNames() const {
  std::vector<std::string> names;
  for (const auto& [name, entry] : commands_) names.push_back(name);
  return names;  // std::map: already sorted
}

std::vector<std::string> Registry::NodeTypes() const {
  std::vector<std::string> names;
  for (const auto& [name, entry] : nodes_) names.push_back(name);
  return names;
}

Result<std::unique_ptr<Node>> Registry::CreateNode(const std::string& type_name,
                                                   const std::string& name) const {
  const NodeEntry* entry = FindNode(type_name);
  if (entry == nullptr) return NotFound("unknown node type '" + type_name + "'");
  std::unique_ptr<Node> node = entry->create(name);
  if (node == nullptr) {
    return Internal("node type '" + type_name + "': creator returned no node for '" + name + "'");
  }
  return node;
}

// ----------------------------------------------------------------- execute

namespace {

// The built-in `help` / `help NAME`: its text is the result.
class HelpCommand : public Command {
 public:
  explicit HelpCommand(std::string text) { SetResult(std::move(text)); }
  Status DoIt(const ArgDatabase&, Host&) override { return Status::Ok(); }
};

Syntax SyntaxOf(const CommandEntry& entry) {
  return entry.syntax != nullptr ? entry.syntax() : Syntax();
}

std::string HelpText(const Registry& registry) {
  const std::vector<std::string> names = registry.CommandNames();
  size_t width = 4;
  for (const std::string& n : names) width = std::max(width, n.size());
  std::ostringstream out;
  out << "Commands (help NAME shows one command's flags):\n";
  for (const std::string& n : names) {
    const std::string description = SyntaxOf(*registry.FindCommand(n)).description();
    out << "  " << n << std::string(width - n.size() + 2, ' ') << description << "\n";
  }
  out << "  help" << std::string(width - 2, ' ') << "this list, or help NAME\n";
  return out.str();
}

Result<std::unique_ptr<Command>> Help(const Registry& registry, const std::string& topic) {
  if (topic.empty()) return std::unique_ptr<Command>(new HelpCommand(HelpText(registry)));
  const CommandEntry* entry = registry.FindCommand(topic);
  if (entry == nullptr) return NotFound("help: unknown command '" + topic + "'");
  return std::unique_ptr<Command>(new HelpCommand(SyntaxOf(*entry).Usage(topic)));
}

std::string Join(const std::vector<std::string>& tokens, size_t begin, size_t end) {
  std::string text;
  for (size_t i = begin; i < end; ++i) text += (i > begin ? " " : "") + tokens[i];
  return text;
}

// Creates the command and runs DoIt().
Result<std::unique_ptr<Command>> Run(const CommandEntry& entry, Host& host,
                                     const ArgDatabase& args) {
  std::unique_ptr<Command> command = entry.create();
  if (command == nullptr) return Internal(entry.name + ": creator returned no command");
  // The registry is every host's boundary (the CLI, the viewer's console, a
  // script): a command's exception becomes its one-line error here, so a
  // console survives it.
  Status status;
  try {
    status = command->DoIt(args, host);
  } catch (const std::bad_alloc&) {
    status = Internal("out of memory");
  } catch (const std::exception& e) {
    status = Internal(e.what());
  }
  if (status.ok()) return command;
  // The file commands' Run* functions already name themselves ("keys: ..."):
  // one prefix, not "keys: keys: ...".
  const std::string prefix = entry.name + ": ";
  if (status.message().compare(0, prefix.size(), prefix) == 0) return status;
  return status.WithContext(entry.name);
}

}  // namespace

Result<std::unique_ptr<Command>> Execute(const Registry& registry, Host& host,
                                         const std::string& command_line) {
  KEYANIM_ASSIGN_OR_RETURN(std::vector<std::string> tokens, TokenizeCommandLine(command_line));
  if (tokens.empty()) return InvalidArgument("empty command line");
  if (tokens[0] == "help") return Help(registry, Join(tokens, 1, tokens.size()));
  // Longest registered name first: "rig info x.glb" is "rig info", not "rig".
  const CommandEntry* entry = nullptr;
  size_t words = std::min<size_t>(tokens.size(), 3);
  for (; words > 0 && entry == nullptr; --words) {
    entry = registry.FindCommand(Join(tokens, 0, words));
  }
  if (entry == nullptr) {
    return NotFound("unknown command '" + tokens[0] + "' (help lists the commands)");
  }
  ++words;  // the loop decremented once past the match
  return Execute(registry, host, entry->name,
                 std::vector<std::string>(tokens.begin() + words, tokens.end()));
}

Result<std::unique_ptr<Command>> Execute(const Registry& registry, Host& host,
                                         const std::string& name,
                                         const std::vector<std::string>& arguments) {
  const CommandEntry* entry = registry.FindCommand(name);
  if (entry == nullptr) {
    return NotFound("unknown command '" + name + "' (help lists the commands)");
  }
  const Syntax syntax = SyntaxOf(*entry);
  KEYANIM_ASSIGN_OR_RETURN(ArgDatabase args, ParseArguments(entry->name, syntax, arguments));
  return Run(*entry, host, args);
}

Result<std::unique_ptr<Command>> Execute(const Registry& registry, Host& host,
                                         const std::string& name, const ArgDatabase& args) {
  if (name == "help") {
    std::string topic;
    for (int i = 0; i < args.NumArgs(); ++i) topic += (i ? " " : "") + args.Arg(i);
    return Help(registry, topic);
  }
  const CommandEntry* entry = registry.FindCommand(name);
  if (entry == nullptr) {
    return NotFound("unknown command '" + name + "' (help lists the commands)");
  }
  // The caller may have built the database without a Syntax (an adapter's
  // own parser): the defaults come from the registered one.
  const Syntax syntax = SyntaxOf(*entry);
  ArgDatabase copy = args;
  copy.SetSyntax(&syntax);
  return Run(*entry, host, copy);
}

// -------------------------------------------------------------- undo stack

void UndoStack::Push(std::unique_ptr<Command> command) {
  if (command == nullptr || !command->IsUndoable()) return;
  done_.push_back(std::move(command));
  undone_.clear();
}

Status UndoStack::Undo(Host& host) {
  if (done_.empty()) return FailedPrecondition("nothing to undo");
  KEYANIM_RETURN_IF_ERROR(done_.back()->UndoIt(host));
  undone_.push_back(std::move(done_.back()));
  done_.pop_back();
  return Status::Ok();
}

Status UndoStack::Redo(Host& host) {
  if (undone_.empty()) return FailedPrecondition("nothing to redo");
  KEYANIM_RETURN_IF_ERROR(undone_.back()->RedoIt(host));
  done_.push_back(std::move(undone_.back()));
  undone_.pop_back();
  return Status::Ok();
}

void UndoStack::Clear() {
  done_.clear();
  undone_.clear();
}

}  // namespace keyanim::plugin
