// Placeholder registration until this command group lands; registers nothing.
#include "cli.h"
namespace keyanim::cli { void RegisterRigCommands(CLI::App&, Dispatcher&) {} }
