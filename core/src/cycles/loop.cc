#include "keyanim/cycles/loop.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace keyanim {

Status LoopOptions::Validate() const {
  if (length < 0 || length == 1) return InvalidArgument("loop options: length must be 0 or >= 2");
  return Status::Ok();
}

std::vector<Transform> SampleClip(const Clip& clip, double t) {
  const int last = clip.num_frames() - 1;
  t = std::clamp(t, 0.0, static_cast<double>(last));
  const int i = std::min(static_cast<int>(std::floor(t)), std::max(0, last - 1));
  const double f = last == 0 ? 0 : t - i;
  const auto& a = clip.frames[i];
  const auto& b = clip.frames[std::min(i + 1, last)];
  std::vector<Transform> out(a.size());
  for (size_t j = 0; j < a.size(); ++j) {
    out[j].translation = (1 - f) * a[j].translation + f * b[j].translation;
    out[j].scale = (1 - f) * a[j].scale + f * b[j].scale;
    out[j].rotation = a[j].rotation.slerp(f, b[j].rotation).normalized();
  }
  return out;
}

namespace {

// Phase-by-phase mean of `samples[k][l]` (K spans x L+1 phases of poses).
std::vector<std::vector<Transform>> MeanPoses(
    const std::vector<std::vector<std::vector<Transform>>>& samples) {
  const size_t k = samples.size(), len = samples[0].size(), joints = samples[0][0].size();
  std::vector<std::vector<Transform>> mean(len, std::vector<Transform>(joints));
  for (size_t l = 0; l < len; ++l)
    for (size_t j = 0; j < joints; ++j) {
      const Eigen::Quaterniond& ref = samples[0][l][j].rotation;
      Eigen::Vector4d q = Eigen::Vector4d::Zero();
      Eigen::Vector3d t = Eigen::Vector3d::Zero(), s = Eigen::Vector3d::Zero();
      for (size_t c = 0; c < k; ++c) {
        const Transform& x = samples[c][l][j];
        const double sign = x.rotation.coeffs().dot(ref.coeffs()) < 0 ? -1 : 1;
        q += sign * x.rotation.coeffs();
        t += x.translation / k;
        s += x.scale / k;
      }
      mean[l][j].rotation = Eigen::Quaterniond(q.normalized());  // coeffs order x, y, z, w
      mean[l][j].translation = t;
      mean[l][j].scale = s;
    }
  return mean;
}

double MaxAngle(const std::vector<Transform>& a, const std::vector<Transform>& b) {
  double worst = 0;
  for (size_t j = 0; j < a.size(); ++j)
    worst = std::max(worst, AngleBetweenDeg(a[j].rotation, b[j].rotation));
  return worst;
}

}  // namespace

Result<LoopResult> MeanCycleLoop(const Clip& clip, const std::vector<double>& begins,
                                 const std::vector<double>& ends, const LoopOptions& options) {
  KEYANIM_RETURN_IF_ERROR(options.Validate());
  if (begins.empty() || begins.size() != ends.size())
    return InvalidArgument("loop: " + std::to_string(begins.size()) + " span starts and " +
                           std::to_string(ends.size()) + " ends (need at least one span)");
  const int n = clip.num_frames();
  double total = 0;
  for (size_t i = 0; i < begins.size(); ++i) {
    if (!(begins[i] >= 0 && begins[i] < ends[i] && ends[i] <= n - 1 + 1e-9))
      return InvalidArgument("loop: cycle " + std::to_string(i) + " [" + std::to_string(begins[i]) +
                             ", " + std::to_string(ends[i]) + "] is outside the animation's " +
                             std::to_string(n) + " frames");
    total += ends[i] - begins[i];
  }
  const int len = options.length > 0
                      ? options.length
                      : std::max(2, static_cast<int>(std::lround(total / begins.size())));
  std::vector<std::vector<std::vector<Transform>>> samples;
  for (size_t i = 0; i < begins.size(); ++i) {
    std::vector<std::vector<Transform>> span;
    for (int l = 0; l <= len; ++l)
      span.push_back(SampleClip(clip, begins[i] + l * (ends[i] - begins[i]) / len));
    samples.push_back(std::move(span));
  }
  std::vector<std::vector<Transform>> mean = MeanPoses(samples);
  LoopResult r;
  r.cycles = static_cast<int>(begins.size());
  r.join_deg = MaxAngle(mean[len], mean[0]);
  mean.pop_back();  // phase 1 is phase 0 of the next cycle: the closing key
  for (int l = 0; l + 1 < len; ++l)
    r.max_step_deg = std::max(r.max_step_deg, MaxAngle(mean[l], mean[l + 1]));
  r.seam_step_deg = std::max(r.max_step_deg, MaxAngle(mean[len - 1], mean[0]));
  r.clip.name = clip.name.empty() ? "loop" : clip.name + "_loop";
  r.clip.fps = clip.fps;
  r.clip.frames = std::move(mean);
  r.clip.has_translation = clip.has_translation;
  return r;
}

}  // namespace keyanim
