# Resolved sweep config (every default explicit); rerun with
#   foresight eval --config /tmp/ci_clone/out/default/config.resolved.yaml
# source config: /tmp/ci_clone/configs/sweeps/default.yaml
# git revision: cf60e4471fd7
# machine: vm, 2 cores, Linux 7.3.0-fc-v793 x86_64, OpenBLAS Haswell
# started: 2026-12-25T07:42:27Z
name: default
seed: 0
control_hz: 20
max_policy_steps: 0
batch: 4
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
tasks: [0, 1]
init_states: [0, 1]
methods: [sync, naive_async, rtc, vlash, foresight, foresight_sched]
latency_steps: [1, 5, 9]
expert_latency_steps: auto
sync_latency_steps: [0]
theta: -1
schedulers: {}
theta_ablation:
  suites: [libero_spatial]
  tasks: [0, 1]
  init_states: [0, 1]
  latency_steps: [5]
  thetas: [-0.5, -1, -1.5, -2, -3]
