// The batch host's argv form of the registry's file commands: one CLI11
// subcommand per CommandEntry with argv_subcommand set, built from the
// command's Syntax ("rig info" becomes `keyanim rig info`), so `keyanim
// <command> --help` is generated from the same declaration that `exec`,
// `script` and the viewer console parse.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "keyanim/plugin/api/registry.h"

namespace keyanim::cli {

// Called after a successful CLI11 parse with the command's name and its
// arguments re-spelled as tokens ParseArguments() accepts ("--long=value",
// then the positionals): the one typed parse every host shares.
using ArgvAction =
    std::function<void(const std::string& name, const std::vector<std::string>& tokens)>;

// Adds every argv command of `registry` under `app`, in name order.
// Group words ("rig") become subcommands requiring one of their own.
void AddArgvCommands(CLI::App& app, const plugin::Registry& registry, const ArgvAction& action);

}  // namespace keyanim::cli
