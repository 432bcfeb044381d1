#include "module_loader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "keyanim/video/video_module.h"

namespace keyanim::internal {
namespace {

namespace fs = std::filesystem;

// The directory of the executable or shared library this code is linked
// into: the module is installed beside it.
std::string OwnDirectory() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&OwnDirectory), &info) == 0 || info.dli_fname == nullptr)
    return "";
  std::error_code ec;
  // The main program's name may be relative to the directory it started in.
  fs::path own = fs::weakly_canonical(fs::path(info.dli_fname), ec);
  if (ec || !fs::is_regular_file(own, ec)) own = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : own.parent_path().string();
}

struct Loaded {
  std::once_flag once;
  Status status = Status::Ok();
  const VideoModuleApi* api = nullptr;
  std::string path;
};

Loaded& State() {
  static Loaded* state = new Loaded;  // never destroyed: the module is never unloaded
  return *state;
}

}  // namespace

Result<const VideoModuleApi*> OpenVideoModule(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    return FailedPrecondition("the video module " + path + " is missing");
  // RTLD_LOCAL: the module's OpenCV stays private to it. RTLD_NOW: a library
  // it needs but cannot find is reported here, not at some later call. The
  // path is made absolute: dlopen searches the library path for a bare name.
  const std::string absolute = fs::absolute(path, ec).string();
  void* handle = dlopen(ec ? path.c_str() : absolute.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    return FailedPrecondition("the video module " + path +
                              " cannot be loaded: " + (why ? why : "unknown error"));
  }
  auto entry = reinterpret_cast<VideoModuleEntryFn>(dlsym(handle, kVideoModuleEntry));
  if (entry == nullptr)
    return FailedPrecondition(path + " is not a keyanim video module (no " +
                              std::string(kVideoModuleEntry) + ")");
  const VideoModuleApi* api = entry();
  if (api == nullptr || api->version != kVideoModuleApiVersion ||
      api->size != sizeof(VideoModuleApi))
    return FailedPrecondition(path + " is a video module of another keyanim build (API version " +
                              std::to_string(api ? api->version : 0) + ", expected " +
                              std::to_string(kVideoModuleApiVersion) + ")");
  return api;
}

std::vector<std::string> VideoModuleCandidates() {
  if (const char* env = std::getenv("KEYANIM_VIDEO_MODULE"); env && *env) return {env};
  std::vector<std::string> paths;
  if (const std::string dir = OwnDirectory(); !dir.empty())
    paths.push_back((fs::path(dir) / kVideoModuleFileName).string());
#ifdef KEYANIM_VIDEO_MODULE_BUILD_PATH
  if (paths.empty() || paths.front() != KEYANIM_VIDEO_MODULE_BUILD_PATH)
    paths.push_back(KEYANIM_VIDEO_MODULE_BUILD_PATH);
#endif
  return paths;
}

Result<const VideoModuleApi*> VideoModule() {
  Loaded& s = State();
  std::call_once(s.once, [&s] {
    const std::vector<std::string> candidates = VideoModuleCandidates();
    s.status = FailedPrecondition("no path to look for the video module at");
    for (const std::string& path : candidates) {
      std::error_code ec;
      // A missing file at the first place is expected (a test in the build
      // tree): try the next; any other failure is the answer.
      if (!fs::is_regular_file(path, ec) && &path != &candidates.back()) continue;
      Result<const VideoModuleApi*> api = OpenVideoModule(path);
      if (api.ok()) {
        s.api = *api, s.path = path, s.status = Status::Ok();
      } else {
        s.status = api.status();
      }
      return;
    }
  });
  if (!s.status.ok()) {
    const char* env = std::getenv("KEYANIM_VIDEO_MODULE");
    return Status(s.status.code(),
                  s.status.message() + (env && *env ? " (the path KEYANIM_VIDEO_MODULE names)"
                                                    : " (build the target keyanim_video, or set "
                                                      "KEYANIM_VIDEO_MODULE to its path)"));
  }
  return s.api;
}

std::string LoadedVideoModulePath() {
  Loaded& s = State();
  return s.api ? s.path : std::string();
}

}  // namespace keyanim::internal

namespace keyanim {

Result<std::string> LoadVideoModule() {
  KEYANIM_RETURN_IF_ERROR(internal::VideoModule().status());
  return internal::LoadedVideoModulePath();
}

}  // namespace keyanim
