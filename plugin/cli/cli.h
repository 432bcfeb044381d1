// The `keyanim` command line: each command group registers its subcommands on
// the CLI11 app; a subcommand's callback stores the action main() runs, so the
// parse and the work are separate and every error is one line on stderr.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

#include "keyanim/base/status.h"

namespace keyanim::cli {

struct Dispatcher {
  std::function<Status()> action;
  bool quiet = false;
};

// One function per command group, each in its own file (plugin/cli/<group>_commands.cc).
void RegisterRigCommands(CLI::App& app, Dispatcher& dispatcher);      // rig info, rig export
void RegisterVideoCommands(CLI::App& app, Dispatcher& dispatcher);    // silhouettes
void RegisterModelCommands(CLI::App& app, Dispatcher& dispatcher);    // analyze, keys
void RegisterPredictCommands(CLI::App& app, Dispatcher& dispatcher);  // predict, evaluate, run
void RegisterViewerCommands(CLI::App& app, Dispatcher& dispatcher);   // view, render
void RegisterCyclesCommands(CLI::App& app, Dispatcher& dispatcher);   // cycles, loop, report

}  // namespace keyanim::cli
