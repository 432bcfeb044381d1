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

void RegisterRigCommands(CLI::App& app, Dispatcher& dispatcher);

}  // namespace keyanim::cli
