// Synthetic demonstrations for the training tests: a coloured square whose position follows
// the integrated actions, so images, proprio and actions are consistent and learnable.
#ifndef FORESIGHT_TESTS_TRAIN_FIXTURE_H_
#define FORESIGHT_TESTS_TRAIN_FIXTURE_H_

#include <cmath>
#include <vector>

#include "core/rng.h"
#include "policy/train/demo_source.h"

namespace foresight::train::testing {

inline ImageU8 SquareImage(int size, double x, double y, int colour) {
  ImageU8 im;
  im.width = im.height = size;
  im.channels = 3;
  im.pixels.assign(size * size * 3, 40);
  const int cx = static_cast<int>((x * 0.5 + 0.5) * (size - 1));
  const int cy = static_cast<int>((y * 0.5 + 0.5) * (size - 1));
  for (int dy = -3; dy <= 3; ++dy)
    for (int dx = -3; dx <= 3; ++dx) {
      const int px = cx + dx, py = cy + dy;
      if (px < 0 || py < 0 || px >= size || py >= size) continue;
      std::uint8_t* p = &im.pixels[(py * size + px) * 3];
      p[0] = colour == 0 ? 230 : 30;
      p[1] = 60;
      p[2] = colour == 0 ? 30 : 230;
    }
  return im;
}

// `tasks` tasks x `episodes` episodes of `length` frames each.
inline std::vector<DemoEpisode> MakeFixture(int tasks, int episodes, int length, int size = 32,
                                            std::uint64_t seed = 1) {
  const char* instructions[] = {"pick up the red block", "put the blue block in the bowl",
                                "open the drawer"};
  std::vector<DemoEpisode> out;
  for (int k = 0; k < tasks; ++k) {
    for (int e = 0; e < episodes; ++e) {
      Rng rng(SeedFor({seed, static_cast<std::uint64_t>(k), static_cast<std::uint64_t>(e)}));
      DemoEpisode ep;
      ep.task = "task" + std::to_string(k);
      ep.instruction = instructions[k % 3];
      double x = rng.Uniform(-0.8, 0.8), y = rng.Uniform(-0.8, 0.8);
      const double tx = k % 2 == 0 ? 0.6 : -0.6, ty = k % 3 == 0 ? -0.5 : 0.5;
      for (int t = 0; t < length; ++t) {
        Action a{};
        a[0] = 0.2 * (tx - x);
        a[1] = 0.2 * (ty - y);
        a[2] = 0.05 * std::sin(0.3 * t);
        a[6] = t < length / 2 ? -1.0 : 1.0;
        Proprio q{};
        q[0] = x;
        q[1] = y;
        q[2] = 0.1 * t / length;
        q[6] = a[6] > 0 ? 0.01 : 0.04;
        q[7] = -q[6];
        ep.agentview.push_back(SquareImage(size, x, y, k % 2));
        ep.wrist.push_back(SquareImage(size, y, x, 1 - k % 2));
        ep.proprio.push_back(q);
        ep.actions.push_back(a);
        x += a[0];
        y += a[1];
      }
      out.push_back(std::move(ep));
    }
  }
  return out;
}

}  // namespace foresight::train::testing

#endif  // FORESIGHT_TESTS_TRAIN_FIXTURE_H_
