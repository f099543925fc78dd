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
# Algorithm 1 skips the VLM when the confidence (the head's estimate of -L_pred) is above theta,
# so theta lives on the shipped module's error scale: minus about its mean held-out error at
# Delta = 1 (results/train/correction_eval.md), i.e. skip when the prediction is expected to be
# as good as a one-step-ahead one. Recalibrate from that table when the module changes (kept
# while the rule moves it by 0.1 or so): -1.0 since 2026-12-24 (error 0.93 on the module
# retrained on the batch-256 base; 0.84 on the 2026-12-25 one, kept so that +sched's episodes
# pair with the previous set's, and the ablation runs -0.5 too), -1.5 before (1.38 since
# 2026-12-23, 1.58 before that);
# at -0.5 (the value before 2026-12-15) the confidence almost never got above theta.
theta: -1.0
theta_ablation:
  suites: [libero_spatial]
  latency_steps: [5]
  thetas: [-0.5, -1.0, -1.5, -2.0, -3.0]
