// A plugin built against another API version: it has every entry point, but
// keyanimPluginApiVersion() is not the host's, so PluginLibrary::Load must
// refuse it before initializePlugin runs (loader_test.cc). If it did run, the
// command it registers would show it.
#include "keyanim/plugin/api/loader.h"
#include "keyanim/plugin/api/plugin_entry.h"

int keyanimPluginApiVersion() { return keyanim::plugin::kPluginApiVersion + 1; }

keyanim::Status initializePlugin(keyanim::plugin::Registry* registry) {
  keyanim::plugin::CommandEntry entry;
  entry.name = "initializeRanDespiteTheVersion";
  entry.create = [] { return std::unique_ptr<keyanim::plugin::Command>(); };
  return registry->RegisterCommand(entry);
}

keyanim::Status uninitializePlugin(keyanim::plugin::Registry* /*registry*/) {
  return keyanim::Status::Ok();
}
