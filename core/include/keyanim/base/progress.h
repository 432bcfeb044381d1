// Progress reporting for long core jobs, with no dependency on any host: a job
// calls the callback with the fraction done in [0, 1] and a short label. The
// plugin's TerminalProgress::Callback() returns a compatible std::function.
#pragma once

#include <functional>
#include <string>

namespace keyanim {

// fraction in [0, 1] (non-decreasing within one job), label e.g. "silhouettes".
// An empty std::function means "no progress reporting".
using ProgressFn = std::function<void(double fraction, const std::string& label)>;

}  // namespace keyanim
