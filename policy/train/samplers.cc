#include "policy/train/samplers.h"

#include <algorithm>
#include <tuple>

#include "core/error.h"

namespace foresight::train {

void FillTargets(int start, int length, int chunk_len, SampleAlignment& s) {
  s.target_start = start;
  s.target_frames.resize(chunk_len);
  s.step_valid.resize(chunk_len);
  for (int i = 0; i < chunk_len; ++i) {
    const int f = start + i;
    s.target_frames[i] = std::min(f, length - 1);
    s.step_valid[i] = f < length ? 1 : 0;
  }
}

void MaskAfterPerturbation(const std::vector<std::uint8_t>& perturbed, SampleAlignment& s) {
  if (perturbed.empty()) return;
  bool seen = false;
  for (size_t i = 0; i < s.step_valid.size(); ++i) {
    if (seen) s.step_valid[i] = 0;
    const size_t f = static_cast<size_t>(s.target_start) + i;
    if (f < perturbed.size() && perturbed[f]) seen = true;
  }
}

SampleAlignment AlignBc(int episode, int t, int length, int chunk_len) {
  FS_CHECK(t >= 0 && t < length, "frame ", t, " outside an episode of ", length, " frames");
  SampleAlignment s;
  s.episode = episode;
  s.image_t = s.state_t = t;
  FillTargets(t, length, chunk_len, s);
  return s;
}

SampleAlignment AlignVlash(int episode, int t, int k, int length, int chunk_len) {
  FS_CHECK(t >= 0 && t < length && k >= 0, "bad VLASH sample t=", t, " k=", k, " length=", length);
  k = std::min(k, length - 1 - t);
  SampleAlignment s;
  s.episode = episode;
  s.image_t = t;
  s.state_t = t + k;
  s.offset = k;
  FillTargets(t + k, length, chunk_len, s);
  return s;
}

SampleAlignment AlignCorrection(int episode, int t, int delta, int length, int chunk_len) {
  FS_CHECK(t >= 0 && delta >= 1 && t + delta < length, "bad correction sample t=", t,
           " delta=", delta, " length=", length);
  SampleAlignment s;
  s.episode = episode;
  s.image_t = s.state_t = t;
  s.offset = delta;
  s.future_image_t = t + delta;
  for (int i = 0; i < delta; ++i) s.committed_frames.push_back(t + i);
  FillTargets(t + delta, length, chunk_len, s);
  return s;
}

FrameSampler::FrameSampler(std::vector<int> episodes, std::vector<int> lengths)
    : episodes_(std::move(episodes)), lengths_(std::move(lengths)) {
  FS_CHECK(!episodes_.empty(), "no training episodes");
  std::int64_t total = 0;
  for (int e : episodes_) {
    FS_CHECK(e >= 0 && e < static_cast<int>(lengths_.size()), "episode index ", e, " out of range");
    total += lengths_[e];
    cum_.push_back(total);
  }
  FS_CHECK(total > 0, "training episodes have no frames");
}

std::pair<int, int> FrameSampler::DrawFrame(Rng& rng) const {
  const std::int64_t f = static_cast<std::int64_t>(rng.Below(cum_.back()));
  const size_t i = std::upper_bound(cum_.begin(), cum_.end(), f) - cum_.begin();
  const std::int64_t start = i == 0 ? 0 : cum_[i - 1];
  return {episodes_[i], static_cast<int>(f - start)};
}

std::tuple<int, int, int> FrameSampler::DrawWithDelta(Rng& rng, int delta_max) const {
  int longest = 0;
  for (int e : episodes_) longest = std::max(longest, lengths_[e]);
  FS_CHECK(longest >= 2, "correction training needs an episode of at least 2 frames");
  int delta = 1 + static_cast<int>(rng.Below(delta_max));
  delta = std::min(delta, longest - 1);
  // Frames with t + delta < length: length - delta per episode.
  std::int64_t total = 0;
  for (int e : episodes_) total += std::max(0, lengths_[e] - delta);
  std::int64_t f = static_cast<std::int64_t>(rng.Below(total));
  for (int e : episodes_) {
    const int n = std::max(0, lengths_[e] - delta);
    if (f < n) return {e, static_cast<int>(f), delta};
    f -= n;
  }
  throw Error("DrawWithDelta: unreachable");
}

}  // namespace foresight::train
