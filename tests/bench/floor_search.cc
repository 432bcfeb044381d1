// How low can the span floor of K keys go on a clip, whatever the keys? The
// floor (weights/span_floor.h) is the best any per-frame blend of the truth's
// poses at the keys reaches, so its minimum over key sets bounds every key
// criterion and every weight estimator at K keys (docs/weights.md, "4 keys").
//
//   floor_search [--clips a,b] [--keys 4] [--exhaustive-max 2000] [--restarts 8] [--refine 20]
//
// A clip with at most --exhaustive-max key sets is searched exhaustively;
// longer ones by coordinate descent on the floor from --restarts starts (the
// phase criterion's even keys shifted over the cycle, deterministic), each key
// moved to its best frame in turn until no move lowers the floor. Prints one
// Markdown row per clip: sets evaluated, the lowest floor and its keys, and
// how many evaluated sets have a floor <= 5 deg. The search runs on the plain
// floor; --refine R also gives the best set's refined floor (R re-weighting
// rounds, SpanFloorOptions::refine_iterations): lower than the plain one,
// closer to the true best blend.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ablation_support.h"
#include "keyanim/anim/key_poses.h"
#include "keyanim/weights/span_floor.h"

namespace keyanim {
namespace {

namespace fs = std::filesystem;

struct Search {
  const ClipTruth* d = nullptr;
  int evaluated = 0, at_most_5 = 0;
  std::map<std::vector<int>, double> seen;

  // The plain floor (degrees) of `keys` (sorted, distinct), memoised.
  double Floor(const std::vector<int>& keys) {
    auto it = seen.find(keys);
    if (it != seen.end()) return it->second;
    const double f = Compute(keys, 0);
    ++evaluated;
    at_most_5 += f <= 5.0;
    seen.emplace(keys, f);
    return f;
  }

  // The floor with `refine` re-weighting rounds; 1e9 when it cannot be had.
  double Compute(const std::vector<int>& keys, int refine) const {
    Result<KeyPoses> poses = KeyPosesFromClip(d->truth, keys, nullptr, "floor_search");
    if (!poses.ok()) return 1e9;
    SpanFloorOptions o;
    o.rig_size = d->rig.Size();
    o.refine_iterations = refine;
    Result<SpanFloor> s =
        ComputeSpanFloor(d->rig.skeleton, d->rig.PelvisJoint(), *poses, d->truth, o);
    return s.ok() ? s->floor_deg() : 1e9;
  }
};

// Every K-subset of 0..n-1 in lexicographic order.
void Exhaustive(int n, int k, Search* s, std::vector<int>* best, double* best_floor) {
  std::vector<int> c(k);
  for (int i = 0; i < k; ++i) c[i] = i;
  while (true) {
    const double f = s->Floor(c);
    if (f < *best_floor) *best_floor = f, *best = c;
    int i = k - 1;
    while (i >= 0 && c[i] == n - k + i) --i;
    if (i < 0) return;
    ++c[i];
    for (int j = i + 1; j < k; ++j) c[j] = c[j - 1] + 1;
  }
}

// Coordinate descent from `start`: each key in turn moves to the frame that
// lowers the floor most (others fixed), until a sweep changes nothing.
std::vector<int> Descend(int n, std::vector<int> keys, Search* s) {
  double cur = s->Floor(keys);
  for (bool moved = true; moved;) {
    moved = false;
    for (size_t i = 0; i < keys.size(); ++i)
      for (int f = 0; f < n; ++f) {
        if (std::find(keys.begin(), keys.end(), f) != keys.end()) continue;
        std::vector<int> t = keys;
        t[i] = f;
        std::sort(t.begin(), t.end());
        const double v = s->Floor(t);
        if (v < cur - 1e-12) cur = v, keys = t, moved = true;
      }
  }
  return keys;
}

double Choose(int n, int k) {
  double c = 1;
  for (int i = 0; i < k; ++i) c = c * (n - i) / (i + 1);
  return c;
}

// The lowest floor found on one clip, and how it was searched.
struct Found {
  std::vector<int> keys;
  double floor = 1e9;
  bool exhaustive = false;
};

Found SearchClip(int n, int k, double exhaustive_max, int restarts, Search* s) {
  Found out;
  out.exhaustive = Choose(n, k) <= exhaustive_max;
  if (out.exhaustive) {
    Exhaustive(n, k, s, &out.keys, &out.floor);
    return out;
  }
  for (int r = 0; r < restarts; ++r) {
    std::vector<int> start;  // even over the clip, shifted by r / restarts of a spacing
    for (int i = 0; i < k; ++i) start.push_back((n * i + n * r / restarts) / k % n);
    std::sort(start.begin(), start.end());
    start.erase(std::unique(start.begin(), start.end()), start.end());
    if (static_cast<int>(start.size()) < k) continue;
    const std::vector<int> found = Descend(n, start, s);
    const double f = s->Floor(found);
    if (f < out.floor) out.floor = f, out.keys = found;
  }
  return out;
}

// --clips a,b, else every clip folder of `data`, sorted.
std::vector<std::string> ClipNames(const std::map<std::string, std::string>& args,
                                   const fs::path& data) {
  std::vector<std::string> clips;
  if (args.count("--clips")) {
    const std::string& s = args.at("--clips");
    for (size_t a = 0, b; a <= s.size(); a = b + 1) {
      b = std::min(s.find(',', a), s.size());
      clips.push_back(s.substr(a, b - a));
    }
    return clips;
  }
  for (const auto& e : fs::directory_iterator(data / "clips")) clips.push_back(e.path().filename());
  std::sort(clips.begin(), clips.end());
  return clips;
}

}  // namespace
}  // namespace keyanim

int main(int argc, char** argv) {
  using namespace keyanim;
  std::map<std::string, std::string> args;
  for (int i = 1; i + 1 < argc; i += 2) args[argv[i]] = argv[i + 1];
  const fs::path data = KEYANIM_TEST_DATA_DIR;
  if (!fs::is_directory(data / "clips")) {
    std::fprintf(stderr, "floor_search: no shared data at %s\n", data.c_str());
    return 77;
  }
  const auto num = [&](const char* flag, double fallback) {
    return args.count(flag) ? std::stod(args[flag]) : fallback;
  };
  const int k = static_cast<int>(num("--keys", 4));
  const double exhaustive_max = num("--exhaustive-max", 2000);
  const int restarts = static_cast<int>(num("--restarts", 8));
  const int refine = static_cast<int>(num("--refine", 20));
  const std::vector<std::string> clips = ClipNames(args, data);
  std::printf(
      "| clip | frames | K | search | sets evaluated | lowest plain floor | its keys | its "
      "refined floor | sets <= 5 deg (plain) | s |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& clip : clips) {
    int n = 0;
    Result<ClipTruth> d = LoadTruth(data / "clips" / clip, &n);
    if (!d.ok()) {
      std::fprintf(stderr, "%s: %s\n", clip.c_str(), d.status().message().c_str());
      continue;
    }
    const auto t0 = std::chrono::steady_clock::now();
    Search s;
    s.d = &*d;
    const Found found = SearchClip(n, k, exhaustive_max, restarts, &s);
    const double refined = s.Compute(found.keys, refine);
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::string keys;
    for (int f : found.keys) keys += (keys.empty() ? "" : ", ") + std::to_string(f);
    const std::string search =
        found.exhaustive ? "exhaustive" : fmt::format("descent x{}", restarts);
    std::printf("| %s | %d | %d | %s | %d | %.2f | {%s} | %.2f | %d | %.0f |\n", clip.c_str(), n, k,
                search.c_str(), s.evaluated, found.floor, keys.c_str(), refined, s.at_most_5, secs);
    std::fflush(stdout);
  }
  return 0;
}
