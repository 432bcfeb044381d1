// Placeholder registration until this command group lands; registers nothing.
#include "cli.h"
namespace keyanim::cli {
void RegisterPredictCommands(CLI::App&, Dispatcher&) {}
}  // namespace keyanim::cli
