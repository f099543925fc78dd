// The real-time executor: with a policy comfortably faster than its planned Delta, the
// episode equals the virtual-clock episode at the same Delta; with a slow policy it stalls.
#include <gtest/gtest.h>
#include <unistd.h>

#include "bench/runner/realtime_executor.h"
#include "sim/tasks/task_registry.h"
#include "tests/runner/test_util.h"

namespace foresight {
namespace {

EpisodeSpec Spec(const std::string& method, int delta) {
  EpisodeSpec s;
  s.task_id = sim::FindTask(testing::kTask).id;
  s.method = method;
  s.latency = MakeLatencyModel(delta);
  if (method == "foresight_sched") s.theta = -0.3;
  s.seed = 3;
  return s;
}

nlohmann::json NoWall(const EpisodeRecord& r) {
  nlohmann::json j = ToJson(r);
  j.erase("wall_time_s");
  return j;
}

TEST(Realtime, MatchesVirtualClockWhenOnTime) {
  PolicySpec p = testing::ScriptedSpec();
  p.emulate_vlm_ms = 4;  // a full request ~5 ms against a 4-step (200 ms) plan at 20 Hz
  p.emulate_expert_ms = 1;
  RunnerOptions ro;
  ro.max_policy_steps = 30;
  EpisodeRunner rt_runner(p, ro), sim_runner(testing::ScriptedSpec(), ro);
  RealtimeOptions opt;
  opt.control_hz = 20;
  opt.calibrate = false;
  int compared = 0;
  for (const char* m : {"naive_async", "foresight", "foresight_sched", "rtc"}) {
    SCOPED_TRACE(m);
    const RealtimeResult rt = RunRealtimeEpisode(rt_runner, Spec(m, 4), opt);
    EXPECT_EQ(rt.record.steps, 30);
    EXPECT_EQ(rt.stats.planned_latency_steps, 4);
    EXPECT_FALSE(rt.stats.full_request_ms.empty());
    EXPECT_GE(rt.stats.full_request_ms.front(), 4.0);
    EXPECT_GE(rt.stats.ticks, 30);
    // Under heavy machine load a request may still overrun; only then may records differ.
    if (rt.stats.stall_ticks == 0) {
      EXPECT_EQ(NoWall(rt.record), NoWall(sim_runner.Run(Spec(m, 4))));
      ++compared;
    }
  }
  EXPECT_GT(compared, 0) << "every episode stalled: machine too loaded to compare";
}

TEST(Realtime, CalibratesDeltaAndStallsWhenTooSlow) {
  PolicySpec p = testing::ScriptedSpec();
  p.emulate_vlm_ms = 45;
  p.emulate_expert_ms = 10;
  RunnerOptions ro;
  ro.max_policy_steps = 30;
  EpisodeRunner runner(p, ro);
  RealtimeOptions opt;
  opt.control_hz = 100;
  const RealtimeResult cal = RunRealtimeEpisode(runner, Spec("foresight", 0), opt);
  EXPECT_GE(cal.stats.planned_latency_steps, 6);  // >= 55 ms at 10 ms per tick
  EXPECT_GE(cal.stats.max_effective_delta, 6);
  // planned Delta 1 with a ~55 ms policy: the robot must stall while the policy computes
  opt.calibrate = false;
  const RealtimeResult slow = RunRealtimeEpisode(runner, Spec("foresight", 1), opt);
  EXPECT_GT(slow.stats.stall_ticks, 0);
  EXPECT_GT(slow.stats.ticks, slow.record.steps);
}

}  // namespace
}  // namespace foresight
