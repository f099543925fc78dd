# The default evaluation: a few tasks per suite, a few init states, Delta in {1, 5, 9}, every
# method, plus a small theta ablation. `foresight eval` with no flags runs this.
# Format: bench/sweep/sweep_config.h.
name: default
seed: 0
control_hz: 20
# Each worker runs 4 episodes at once and batches their policy calls: 24% less CPU per episode
# than 1 on the 2-core VM (results/perf/harness.md); the records depend on it (BatchGroups).
batch: 4
# pi0.5 small trained here (checkpoints/README.md): BC for sync, naive async and RTC; VLASH and
# the foresight methods get their own fine-tunes.
policy: {name: pi05, config: {checkpoint: checkpoints/base_small}}
method_policies:
  vlash: {name: pi05, config: {checkpoint: checkpoints/vlash_small}}
  foresight: {name: pi05, config: {checkpoint: checkpoints/foresight_small}}
  foresight_sched: {name: pi05, config: {checkpoint: checkpoints/foresight_small}}
suites: [libero_spatial, libero_object, libero_goal, libero_10]
tasks: [0, 1]
init_states: 2
methods: [sync, naive_async, rtc, vlash, foresight, foresight_sched]
latency_steps: [1, 5, 9]
expert_latency_steps: auto
sync_latency_steps: [0]
theta: -0.5
theta_ablation:
  suites: [libero_spatial]
  latency_steps: [5]
  thetas: [-0.2, -0.35, -0.5, -0.65, -0.8]
