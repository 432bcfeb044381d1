// Progress reporting for long jobs: a bar on a terminal, silent otherwise.
#pragma once

#include <chrono>
#include <cstdio>
#include <functional>
#include <string>

namespace keyanim {

// What long-running core jobs call: fraction in [0, 1], a short label.
using ProgressCallback = std::function<void(double fraction, const std::string& label)>;

// Draws "label [=====>    ]  42% 1.2 s" on stderr when stderr is a terminal
// (and not `quiet`), at most every 100 ms; Finish() ends the line.
class TerminalProgress {
 public:
  explicit TerminalProgress(bool quiet = false);
  ~TerminalProgress();
  void Update(double fraction, const std::string& label);
  void Finish();
  ProgressCallback Callback();

 private:
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace keyanim
