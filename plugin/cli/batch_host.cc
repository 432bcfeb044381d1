#include "batch_host.h"

#include <cstdio>

namespace keyanim::cli {

BatchHost::BatchHost(const plugin::Registry* registry, bool quiet)
    : SceneHost(registry), progress_(quiet) {
  SetQuiet(quiet);
}

void BatchHost::Message(plugin::MessageLevel level, const std::string& text) {
  switch (level) {
    case plugin::MessageLevel::kInfo:
      if (!Quiet()) PrintResult(text);
      break;
    case plugin::MessageLevel::kWarning:
      std::fprintf(stderr, "keyanim: warning: %s\n", text.c_str());
      break;
    case plugin::MessageLevel::kError:
      std::fprintf(stderr, "keyanim: error: %s\n", text.c_str());
      break;
  }
}

void PrintResult(const std::string& result) {
  if (result.empty()) return;
  std::fputs(result.c_str(), stdout);
  if (result.back() != '\n') std::fputc('\n', stdout);
  std::fflush(stdout);
}

}  // namespace keyanim::cli
