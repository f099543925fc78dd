// The VLASH future-state estimate's default scaling matches how far the arm really moves: it is
// checked against an expert rollout in the real simulator, so a controller change that moves
// the gain shows up here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "policy/schedulers/vlash/future_state.h"
#include "sim/expert/expert_runner.h"
#include "sim/tasks/init_generation.h"
#include "sim/tasks/task_registry.h"

namespace foresight::sim {
namespace {

struct Fit {
  double gain = 0;        // least-squares slope: measured motion / estimated motion
  double mean_error = 0;  // mean |p_{t+k} - estimate| (m)
};

Fit FitPosition(const std::vector<Proprio>& q, const std::vector<Action>& a, int k,
                const FutureStateConfig& config) {
  double sxy = 0, sxx = 0, err = 0;
  int n = 0;
  for (size_t t = 0; t + k < q.size(); ++t) {
    const ActionChunk committed(a.begin() + t, a.begin() + t + k);
    const Proprio est = EstimateFutureProprio(q[t], committed, config);
    double e2 = 0;
    for (int c = 0; c < 3; ++c) {
      const double x = est[c] - q[t][c], y = q[t + k][c] - q[t][c];
      sxy += x * y;
      sxx += x * x;
      e2 += (est[c] - q[t + k][c]) * (est[c] - q[t + k][c]);
    }
    err += std::sqrt(e2);
    ++n;
  }
  return {sxy / sxx, err / n};
}

TEST(FutureStateCalibration, DefaultScaleTracksTheArmsMeasuredMotion) {
  const TaskSpec& task = FindTask("libero_spatial/0");
  const InitState init = GenerateInitState(task, SeedStream::kEval, 0);
  auto scene = SceneFor(task, init);
  Episode episode(scene, init);
  std::vector<Proprio> q;
  const ExpertEpisodeResult r =
      RunExpertEpisode(episode, {}, [&](Episode& ep) { q.push_back(ep.Observe(false).proprio); });
  const std::vector<Action>& a = r.actions;
  ASSERT_GT(q.size(), 60u);
  const Fit fit = FitPosition(q, a, 5, FutureStateConfig{});
  const Fit nominal = FitPosition(q, a, 5, FutureStateConfig{0.05, 0.5});
  std::printf("k = 5: gain %.3f, mean error %.4f m (nominal scale: gain %.3f, %.4f m)\n", fit.gain,
              fit.mean_error, nominal.gain, nominal.mean_error);
  EXPECT_GT(fit.gain, 0.75) << "the arm moves further than the estimate says";
  EXPECT_LT(fit.gain, 1.33) << "the arm moves less than the estimate says";
  EXPECT_LT(fit.mean_error, 0.5 * nominal.mean_error)
      << "default " << fit.mean_error << " m vs nominal " << nominal.mean_error << " m";
}

}  // namespace
}  // namespace foresight::sim
