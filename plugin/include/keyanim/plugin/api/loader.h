// Loading a plugin by path at run time (dlopen), like Maya's loadPlugin.
//
// A plugin is a shared library exporting, with C linkage:
//   int keyanimPluginApiVersion();              // must equal kPluginApiVersion
//   keyanim::Status initializePlugin(keyanim::plugin::Registry* registry);
//   keyanim::Status uninitializePlugin(keyanim::plugin::Registry* registry);
// (KEYANIM_PLUGIN_EXPORT in plugin_entry.h declares them.) Host and plugin
// are built from the same headers by the same compiler: the C++ types in the
// signatures are part of the API version.
#pragma once

#include <memory>
#include <string>

#include "keyanim/base/status.h"
#include "keyanim/plugin/api/registry.h"

namespace keyanim::plugin {

inline constexpr int kPluginApiVersion = 1;

class PluginLibrary {
 public:
  // dlopen()s `path` and calls its initializePlugin(registry). Errors, each
  // one line starting with the path: no such file; not loadable (dlerror's
  // reason); missing entry point (names it); API version mismatch; already
  // loaded into this registry; initializePlugin's own error (whatever it
  // registered is then removed and the library closed).
  static Result<std::unique_ptr<PluginLibrary>> Load(const std::string& path, Registry& registry);
  // Calls uninitializePlugin, deregisters what remains of the plugin's
  // entries, dlclose()s. The host must first drop every Command (undo stack)
  // and Node the plugin created: their code is in the library.
  Status Unload();
  ~PluginLibrary();  // Unload() if still loaded (errors ignored)

  const std::string& path() const { return path_; }

 private:
  PluginLibrary() = default;
  std::string path_;  // canonical
  void* handle_ = nullptr;
  Registry* registry_ = nullptr;
};

// Where hosts look for the keyanim plugin: $KEYANIM_PLUGIN if set, else
// libkeyanim_plugin.so next to the running executable, else
// <exe dir>/../lib/keyanim/libkeyanim_plugin.so (installed layout).
std::string DefaultPluginPath();

}  // namespace keyanim::plugin
