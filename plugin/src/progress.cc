#include "keyanim/plugin/progress.h"

#include <unistd.h>

#include <algorithm>

namespace keyanim {

TerminalProgress::TerminalProgress(bool quiet)
    : enabled_(!quiet && isatty(fileno(stderr))),
      start_(std::chrono::steady_clock::now()),
      last_(start_ - std::chrono::seconds(1)) {}

TerminalProgress::~TerminalProgress() { Finish(); }

void TerminalProgress::Update(double fraction, const std::string& label) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  // Redrawing every call would cost more than the work on fast loops.
  if (fraction < 1.0 && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  fraction = std::clamp(fraction, 0.0, 1.0);
  const int width = 30, filled = static_cast<int>(fraction * width);
  std::string bar(filled, '=');
  if (filled < width) bar += '>' + std::string(width - filled - 1, ' ');
  const double secs = std::chrono::duration<double>(now - start_).count();
  std::fprintf(stderr, "\r%-24.24s [%s] %3d%% %.1f s", label.c_str(), bar.c_str(),
               static_cast<int>(fraction * 100), secs);
  std::fflush(stderr);
  drawn_ = true;
}

void TerminalProgress::Finish() {
  if (drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

ProgressCallback TerminalProgress::Callback() {
  return [this](double f, const std::string& l) { Update(f, l); };
}

}  // namespace keyanim
