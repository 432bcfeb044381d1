// For plugin authors: the entry points a keyanim plugin defines (loader.h).
#pragma once

#include "keyanim/base/status.h"
#include "keyanim/plugin/api/registry.h"

#define KEYANIM_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))

KEYANIM_PLUGIN_EXPORT int keyanimPluginApiVersion();
KEYANIM_PLUGIN_EXPORT keyanim::Status initializePlugin(keyanim::plugin::Registry* registry);
KEYANIM_PLUGIN_EXPORT keyanim::Status uninitializePlugin(keyanim::plugin::Registry* registry);
