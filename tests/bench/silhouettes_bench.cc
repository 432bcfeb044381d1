// Decode-only vs full silhouette extraction of the same clip, side by side
// in one run (issue 3 target: silhouettes >= 0.5x the decode-only rate).
// Prints the median frames per second of each and their ratio.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "keyanim/video/frame_source.h"
#include "keyanim/video/silhouettes.h"

namespace {

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double Seconds(const std::chrono::steady_clock::time_point& t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int Run(const std::string& clip, int repeats) {
  std::vector<double> decode_fps, sil_fps;
  std::string method;
  for (int r = 0; r < repeats; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    auto src = keyanim::FrameSource::Open(clip);
    if (!src.ok()) return std::fprintf(stderr, "%s\n", src.status().message().c_str()), 1;
    keyanim::Image f;
    int n = 0;
    while (*(*src)->Next(&f)) ++n;
    decode_fps.push_back(n / Seconds(t0));
    t0 = std::chrono::steady_clock::now();
    auto s = keyanim::ExtractSilhouettes(clip, {});
    if (!s.ok()) return std::fprintf(stderr, "%s\n", s.status().message().c_str()), 1;
    sil_fps.push_back(s->size() / Seconds(t0));
    method = keyanim::MethodName(s->method);
  }
  const double d = Median(decode_fps), s = Median(sil_fps);
  std::printf(
      "%-60s method %-10s decode %7.0f fps  silhouettes %7.0f fps  ratio %.2f (target >= 0.5) %s\n",
      clip.c_str(), method.c_str(), d, s, s / d, s / d >= 0.5 ? "OK" : "BELOW TARGET");
  return 0;
}

}  // namespace

// Usage: silhouettes_bench [CLIP ...] (default: the bundled plate clip and,
// when the shared data is present, one clip per method family).
int main(int argc, char** argv) {
  std::vector<std::string> clips(argv + 1, argv + argc);
  if (clips.empty()) {
    clips.push_back(std::string(KEYANIM_TEST_ASSETS_DIR) +
                    "/clips/horse_breed_gallop_plate/clip.mp4");
    const std::string data = KEYANIM_TEST_DATA_DIR;
    for (const char* c : {"horse_breed_gallop_static", "horse_breed_gallop_pan"}) {
      const std::string p = data + "/clips/" + c + "/clip.mp4";
      if (!data.empty() && std::filesystem::exists(p)) clips.push_back(p);
    }
  }
  int rc = 0;
  for (const std::string& c : clips) rc |= Run(c, 7);
  return rc;
}
