// The keyanim plugin's entry points (loader.h): what a host finds by dlsym()
// after dlopen()ing libkeyanim_plugin.so. Everything else in the module is
// hidden (-fvisibility=hidden here, --exclude-libs for the static libraries),
// so two copies of keyanim's code (host and plugin) never interpose.
#include "keyanim/plugin/api/loader.h"
#include "keyanim/plugin/api/plugin_entry.h"
#include "keyanim/plugin/commands.h"

namespace {

// The owner the registry records for our entries. The loader sets the
// library's canonical path as the current owner before initializePlugin; a
// host that calls the entry points directly (a static build) gets this name.
constexpr const char* kFallbackOwner = "keyanim_plugin";

}  // namespace

int keyanimPluginApiVersion() { return keyanim::plugin::kPluginApiVersion; }

keyanim::Status initializePlugin(keyanim::plugin::Registry* registry) {
  if (registry == nullptr) return keyanim::InvalidArgument("initializePlugin: null registry");
  keyanim::plugin::Registry& r = *registry;
  if (r.CurrentOwner().empty()) r.SetCurrentOwner(kFallbackOwner);
  keyanim::Status status = keyanim::plugin::RegisterFileCommands(r);
  if (status.ok()) status = keyanim::plugin::RegisterSceneCommands(r);
  if (!status.ok()) r.DeregisterOwner(r.CurrentOwner());
  return status;
}

keyanim::Status uninitializePlugin(keyanim::plugin::Registry* registry) {
  if (registry == nullptr) return keyanim::InvalidArgument("uninitializePlugin: null registry");
  registry->DeregisterOwner(registry->CurrentOwner().empty() ? kFallbackOwner
                                                             : registry->CurrentOwner());
  return keyanim::Status::Ok();
}
