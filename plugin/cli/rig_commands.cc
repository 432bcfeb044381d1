#include "cli.h"
namespace keyanim::cli { void RegisterRigCommands(CLI::App&, Dispatcher&) {} }
