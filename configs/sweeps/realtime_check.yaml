# Real-time executor vs virtual clock (`foresight eval --realtime`): the scripted policy with an
# emulated device latency (real sleeps) so Delta comes from measured wall time.
name: realtime_check
seed: 0
control_hz: 20
max_policy_steps: 120  # the fake policy never succeeds: 6 s of robot time per episode is enough
policy:
  name: scripted
  emulate_latency_ms: {vlm_ms: 120, expert_ms: 60, correction_ms: 5}
suites: [libero_spatial, libero_goal]
tasks: [0]
init_states: 2
methods: [sync, naive_async, rtc, vlash, foresight, foresight_sched]
latency_steps: [4]
sync_latency_steps: [4]
theta: -1.5  # the rule of configs/sweeps/default.yaml for the 2026-12-23 set, which made its results (-1.0 since)
