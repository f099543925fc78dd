// Synthetic demonstrations for the training benchmarks: random 128 px images, actions and
// proprio. A batch's cost depends on the image size, the augmentation and the model, not on
// what the pixels show, so these time the loader and the step as real demos would.
#ifndef FORESIGHT_BENCH_MICRO_SYNTHETIC_DEMOS_H_
#define FORESIGHT_BENCH_MICRO_SYNTHETIC_DEMOS_H_

#include <string>
#include <utility>
#include <vector>

#include "core/rng.h"
#include "policy/train/demo_source.h"

namespace foresight::train {

inline ImageU8 RandomImage(int size, Rng& rng) {
  ImageU8 im;
  im.width = im.height = size;
  im.pixels.resize(static_cast<size_t>(size) * size * 3);
  for (auto& p : im.pixels) p = static_cast<std::uint8_t>(rng.Below(256));
  return im;
}

// `episodes` of `length` frames over 4 tasks, seed 7.
inline std::vector<DemoEpisode> SyntheticDemos(int episodes, int length, int size) {
  std::vector<DemoEpisode> out;
  Rng rng(7);
  for (int e = 0; e < episodes; ++e) {
    DemoEpisode ep;
    ep.task = "task" + std::to_string(e % 4);
    ep.instruction = "put the bowl on the plate " + std::to_string(e % 4);
    for (int t = 0; t < length; ++t) {
      Action a{};
      Proprio q{};
      for (auto& v : a) v = rng.Uniform(-1, 1);
      for (auto& v : q) v = rng.Uniform(-1, 1);
      ep.actions.push_back(a);
      ep.proprio.push_back(q);
      ep.agentview.push_back(RandomImage(size, rng));
      ep.wrist.push_back(RandomImage(size, rng));
    }
    out.push_back(std::move(ep));
  }
  return out;
}

}  // namespace foresight::train

#endif  // FORESIGHT_BENCH_MICRO_SYNTHETIC_DEMOS_H_
