# Resolved sweep config (every default explicit); rerun with
#   foresight eval --config /tmp/full/config.resolved.yaml
# source config: /work/main/configs/sweeps/full.yaml
# git revision: d1921dff0c14
# machine: vm, 2 cores, Linux 6.18.44-fc-v4990 x86_64, OpenBLAS SkylakeX
# started: 2026-12-22T11:25:47Z
name: full
seed: 0
control_hz: 20
max_policy_steps: 0
batch: 4
step_confidence: foresight_sched
policy:
  name: pi05
  config:
    checkpoint: checkpoints/base_small
method_policies:
  foresight:
    name: pi05
    config:
      checkpoint: checkpoints/foresight_small
  foresight_sched:
    name: pi05
    config:
      checkpoint: checkpoints/foresight_small
  vlash:
    name: pi05
    config:
      checkpoint: checkpoints/vlash_small
suites: [libero_spatial, libero_object, libero_goal, libero_10]
tasks: all
init_states: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]
methods: [sync, naive_async, rtc, vlash, foresight, foresight_sched]
latency_steps: [1, 2, 3, 4, 5, 6, 7, 8, 9]
expert_latency_steps: auto
sync_latency_steps: [0]
theta: -1.5
schedulers: {}
theta_ablation:
  suites: [libero_spatial]
  tasks: all
  init_states: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]
  latency_steps: [5]
  thetas: [-0.5, -1, -1.25, -1.75, -2, -2.5, -3, -4]
