#include "argv_bridge.h"

#include <map>
#include <memory>
#include <sstream>

namespace keyanim::cli {
namespace {

using plugin::ArgType;
using plugin::FlagSpec;
using plugin::Syntax;

bool IsList(ArgType type) { return type == ArgType::kIntList || type == ArgType::kStringList; }

// What CLI11 collected, kept as text: ParseArguments does the typed checks so
// argv and Maya-style text give the same errors.
struct Collected {
  std::vector<std::pair<const FlagSpec*, std::vector<std::string>>> flags;
  std::vector<std::pair<bool, std::vector<std::string>>> args;  // (is list, values)
  std::vector<std::pair<const FlagSpec*, int64_t>> bools;
};

// CLI11 accepts one-letter short names only; longer Maya-style short names
// ("-cr") stay for exec/script text.
std::string OptionNames(const FlagSpec& f) {
  std::string names = "--" + f.long_name;
  if (f.short_name.size() == 1) names = "-" + f.short_name + "," + names;
  return names;
}

void AddFlag(CLI::App* cmd, const FlagSpec& f, Collected* c) {
  if (f.type == ArgType::kBool) {
    c->bools.emplace_back(&f, 0);
    cmd->add_flag(OptionNames(f), c->bools.back().second, f.help);
    return;
  }
  c->flags.emplace_back(&f, std::vector<std::string>{});
  CLI::Option* opt = cmd->add_option(OptionNames(f), c->flags.back().second, f.help);
  opt->type_name(plugin::ArgTypeName(f.type));
  opt->expected(1);
  if (f.multi_use) opt->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)->expected(1, 1);
  if (f.required) opt->required();
  if (!f.default_value.empty()) opt->default_str(f.default_value);
  if (!f.choices.empty()) {
    std::string list;
    for (const std::string& ch : f.choices) list += (list.empty() ? "" : "|") + ch;
    opt->type_name(list);
  }
}

std::vector<std::string> Tokens(const Collected& c) {
  std::vector<std::string> tokens;
  for (const auto& [spec, count] : c.bools)
    if (count > 0) tokens.push_back("--" + spec->long_name);
  for (const auto& [spec, values] : c.flags)
    for (const std::string& v : values) tokens.push_back("--" + spec->long_name + "=" + v);
  for (const auto& [list, values] : c.args) {
    // A list positional joins its tokens so that "1 5 9" and "1,5,9" agree.
    if (list) {
      std::string joined;
      for (const std::string& v : values) joined += (joined.empty() ? "" : ",") + v;
      if (!joined.empty()) tokens.push_back(joined);
    } else {
      tokens.insert(tokens.end(), values.begin(), values.end());
    }
  }
  return tokens;
}

CLI::App* Group(CLI::App& app, std::map<std::string, CLI::App*>& groups, const std::string& word) {
  auto it = groups.find(word);
  if (it != groups.end()) return it->second;
  CLI::App* g = app.add_subcommand(word, "");  // described by its commands, below
  g->require_subcommand(1);
  groups[word] = g;
  return g;
}

}  // namespace

void AddArgvCommands(CLI::App& app, const plugin::Registry& registry, const ArgvAction& action) {
  std::map<std::string, CLI::App*> groups;
  for (const std::string& name : registry.CommandNames()) {
    const plugin::CommandEntry* entry = registry.FindCommand(name);
    if (!entry->argv_subcommand) continue;
    // The Syntax must outlive the parse (CLI11 keeps pointers into Collected).
    auto syntax = std::make_shared<Syntax>(entry->syntax ? entry->syntax() : Syntax());
    auto collected = std::make_shared<Collected>();
    const size_t space = name.find(' ');
    CLI::App* parent =
        space == std::string::npos ? &app : Group(app, groups, name.substr(0, space));
    const std::string word = space == std::string::npos ? name : name.substr(space + 1);
    CLI::App* cmd = parent->add_subcommand(word, syntax->description());
    // Reserve first: AddFlag keeps references into these vectors.
    collected->flags.reserve(syntax->flags().size());
    collected->bools.reserve(syntax->flags().size());
    collected->args.reserve(syntax->args().size());
    for (const plugin::ArgSpec& a : syntax->args()) {
      collected->args.emplace_back(IsList(a.type), std::vector<std::string>{});
      CLI::Option* opt = cmd->add_option(a.name, collected->args.back().second, a.help);
      opt->type_name(plugin::ArgTypeName(a.type));
      if (!IsList(a.type)) opt->expected(1);
      if (a.required) opt->required();
    }
    for (const FlagSpec& f : syntax->flags()) AddFlag(cmd, f, collected.get());
    cmd->callback([name, syntax, collected, action] { action(name, Tokens(*collected)); });
  }
  // A group's line in --help names its commands: "rig  info | export".
  for (auto& [word, group] : groups) {
    std::string list;
    for (const CLI::App* sub : group->get_subcommands({}))
      list += (list.empty() ? "" : " | ") + sub->get_name();
    group->description(list + " (" + word + " COMMAND --help)");
  }
}

}  // namespace keyanim::cli
