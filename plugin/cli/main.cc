// keyanim: the batch host. Parses argv, runs one command, prints errors as one
// line "keyanim: error: <file>: <problem>" and exits non-zero.
#include <cstdio>

#include "cli.h"

int main(int argc, char** argv) {
  CLI::App app{
      "keyanim: monocular animal video -> key frames -> animation of your rig.\n"
      "Run 'keyanim <command> --help' for a command's options."};
  app.require_subcommand(1);
  keyanim::cli::Dispatcher dispatcher;
  app.add_flag("-q,--quiet", dispatcher.quiet, "No progress bars or informational output");
  app.set_version_flag("--version", "keyanim 0.1.0");
  keyanim::cli::RegisterRigCommands(app, dispatcher);
  keyanim::cli::RegisterVideoCommands(app, dispatcher);
  keyanim::cli::RegisterModelCommands(app, dispatcher);
  keyanim::cli::RegisterPredictCommands(app, dispatcher);
  keyanim::cli::RegisterViewerCommands(app, dispatcher);
  keyanim::cli::RegisterCyclesCommands(app, dispatcher);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (!dispatcher.action) {
    std::fprintf(stderr, "keyanim: error: no command given (see keyanim --help)\n");
    return 2;
  }
  const keyanim::Status status = dispatcher.action();
  if (!status.ok()) {
    std::fprintf(stderr, "keyanim: error: %s\n", status.message().c_str());
    return 1;
  }
  return 0;
}
