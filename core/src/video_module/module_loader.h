// Private to core: finding and loading the video module (video_module.h has
// the contract users see).
#pragma once

#include <string>
#include <vector>

#include "keyanim/base/status.h"
#include "video_module_api.h"

namespace keyanim::internal {

// The loaded module's table, loading it on the first call (thread-safe; a
// failure is remembered, so every later call returns the same error without
// trying again).
Result<const VideoModuleApi*> VideoModule();

// The table of the module at `path`, uncached (for tests: a missing file, a
// library without the entry point, another version). Errors name `path`.
Result<const VideoModuleApi*> OpenVideoModule(const std::string& path);

// The paths VideoModule() tries, in order (video_module.h).
std::vector<std::string> VideoModuleCandidates();

// The path the module was loaded from ("" before it is loaded).
std::string LoadedVideoModulePath();

}  // namespace keyanim::internal
