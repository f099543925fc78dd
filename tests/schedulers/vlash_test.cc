// The VLASH future-state estimate and the state passed to the policy.
#include <gtest/gtest.h>

#include <cmath>

#include "policy/schedulers/vlash/future_state.h"
#include "tests/schedulers/test_world.h"

namespace foresight::testing {
namespace {

// The controller's nominal scaling: round numbers for the arithmetic below.
constexpr FutureStateConfig kNominal{0.05, 0.5};

TEST(FutureState, NoActionsLeavesStateUnchanged) {
  const Proprio q{0.1, 0.2, 0.3, 1.0, -2.0, 0.5, 0.03, 0.02};
  EXPECT_EQ(EstimateFutureProprio(q, {}), q);
}

TEST(FutureState, PositionSumsClippedDeltasFingersUnchanged) {
  const Proprio q{0.1, 0.2, 0.3, 0, 0, 0, 0.03, 0.02};
  const ActionChunk a = {{1, -0.5, 0, 0, 0, 0, 1}, {2.0, 0, -3.0, 0, 0, 0, 1}};
  const Proprio f = EstimateFutureProprio(q, a, kNominal);
  EXPECT_NEAR(f[0], 0.1 + 0.05 + 0.05, 1e-12);  // 2.0 is clipped to 1
  EXPECT_NEAR(f[1], 0.2 - 0.025, 1e-12);
  EXPECT_NEAR(f[2], 0.3 - 0.05, 1e-12);
  EXPECT_EQ(f[6], 0.03);
  EXPECT_EQ(f[7], 0.02);
}

// Observations carry robosuite's axis-angle (angle 2 acos(w), up to 2 pi); near pi (gripper
// down) the estimate must keep that representation, not jump to the shorter rotation's.
TEST(FutureState, KeepsTheObservationsAxisAngleRepresentation) {
  const Proprio q{0, 0, 0, 0.3, -3.4, 0.1, 0, 0};  // angle ~3.42 > pi
  const ActionChunk still = {{0, 0, 0, 0, 0, 0, 1}, {0, 0, 0, 0, 0, 0, 1}};
  const Proprio f = EstimateFutureProprio(q, still);
  for (int k = 3; k < 6; ++k) EXPECT_NEAR(f[k], q[k], 1e-9) << k;
  const Proprio g = EstimateFutureProprio(q, {{0, 0, 0, 0, 0.05, 0, 1}});
  EXPECT_NEAR(g[4], q[4] + 0.05 * FutureStateConfig{}.rot_scale_rad, 1e-3);
}

TEST(FutureState, RotationsComposeInTheWorldFrame) {
  // about one axis the angles add: 0.3 + 2 * 0.5 * 0.4
  const Proprio q{0, 0, 0, 0, 0, 0.3, 0, 0};
  const ActionChunk a = {{0, 0, 0, 0, 0, 0.4, 0}, {0, 0, 0, 0, 0, 0.4, 0}};
  const Proprio f = EstimateFutureProprio(q, a, kNominal);
  EXPECT_NEAR(f[3], 0.0, 1e-12);
  EXPECT_NEAR(f[5], 0.7, 1e-12);
  // world-frame order: R = Rx(0.5) * Rz(pi/2) maps the body x axis to Rx(0.5) * y
  const Proprio q2{0, 0, 0, 0, 0, M_PI / 2, 0, 0};
  const Proprio f2 = EstimateFutureProprio(q2, {{0, 0, 0, 1, 0, 0, 0}}, kNominal);
  const double r[3] = {f2[3], f2[4], f2[5]};
  const double angle = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  const double k[3] = {r[0] / angle, r[1] / angle, r[2] / angle};
  // Rodrigues: v' = v cos + (k x v) sin + k (k . v)(1 - cos), v = x axis
  const double c = std::cos(angle), s = std::sin(angle);
  const double v[3] = {c + k[0] * k[0] * (1 - c), k[2] * s + k[1] * k[0] * (1 - c),
                       -k[1] * s + k[2] * k[0] * (1 - c)};
  EXPECT_NEAR(v[0], 0.0, 1e-9);
  EXPECT_NEAR(v[1], std::cos(0.5), 1e-9);
  EXPECT_NEAR(v[2], std::sin(0.5), 1e-9);
}

TEST(Vlash, PolicyGetsTheStateAtChunkStart) {
  // the test world moves exactly as the estimate (position only), so the state passed with
  // the request at t equals the world's proprio at t + Delta
  const int delta = 4;
  // (the test world integrates 0.05 m per unit action: the estimate is told so)
  const Trace tr = RunEpisode("vlash", "{pos_scale_m: 0.05}", MakeLatencyModel(delta), 50, 4);
  ASSERT_GE(tr.calls.size(), 3u);
  TestWorld replay;
  std::vector<Proprio> world_q;
  for (const Action& a : tr.actions) {
    world_q.push_back(replay.CurrentProprio());
    replay.Apply(a);
  }
  for (size_t k = 0; k < tr.calls.size(); ++k) {
    const auto& r = tr.stats.requests[k];
    EXPECT_TRUE(tr.calls[k].used_state);
    EXPECT_EQ(tr.calls[k].tag, static_cast<double>(r.issue_step));  // images stay at t
    if (r.release_step < 50) {
      for (int j = 0; j < 3; ++j)
        EXPECT_NEAR(tr.calls[k].proprio[j], world_q[r.release_step][j], 1e-12);
    }
  }
  // no dropping: chunk index 0 runs at the release step; every chunk runs in full (s = H)
  EXPECT_EQ(tr.stats.requests[1].issue_step, delta + 10 - delta);
  EXPECT_EQ(tr.stats.pause_steps, delta);
}

}  // namespace
}  // namespace foresight::testing
