// Private to core: run one job on a few threads, each with its own scratch.
#pragma once

#include <algorithm>
#include <system_error>
#include <thread>
#include <vector>

namespace keyanim::internal {

// The lanes for a job asking for `requested` threads: 0 means one per core.
inline int LaneCount(int requested) {
  if (requested > 0) return requested;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

// Calls body(lane) for lane = 0 .. lanes - 1, lane 0 on the calling thread,
// and returns when all have returned. `body` must not throw.
//
// Why not a thread pool library or cv::parallel_for_: the callers are plain
// C++ (no OpenCV in core's generic code), they need the lane index to pick
// their own scratch buffers (a frame-sized workspace per lane, allocated
// once), and a batch of frames costs milliseconds, so creating a thread per
// batch (~50 us) is noise.
// If the system refuses a thread, its lanes run on the calling thread
// instead: slower, same result, no exception out of the library.
template <typename Body>
void RunLanes(int lanes, Body&& body) {
  std::vector<std::thread> threads;
  int started = 1;
  for (; started < lanes; ++started) {
    try {
      threads.emplace_back([&body, l = started] { body(l); });
    } catch (const std::system_error&) {
      break;
    }
  }
  body(0);
  for (int l = started; l < lanes; ++l) body(l);
  for (std::thread& t : threads) t.join();
}

}  // namespace keyanim::internal
