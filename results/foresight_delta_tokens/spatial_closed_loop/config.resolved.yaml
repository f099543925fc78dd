# Resolved sweep config (every default explicit); rerun with
#   foresight eval --config /tmp/diag/fs_new/config.resolved.yaml
# source config: /tmp/diag/fs_new.yaml
# git revision: e7fae1fb08f1-dirty
# machine: vm, 2 cores, Linux 6.18.44-fc-v4990 x86_64, OpenBLAS SkylakeX
# started: 2026-12-22T14:28:53Z
name: full_delta_tokens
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
      checkpoint: /tmp/c1d/stage1b
  foresight_sched:
    name: pi05
    config:
      checkpoint: /tmp/c1d/stage1b
suites: [libero_spatial]
tasks: all
init_states: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]
methods: [foresight, foresight_sched]
latency_steps: [1, 2, 3, 4, 5, 6, 7, 8, 9]
expert_latency_steps: auto
sync_latency_steps: [0]
theta: -1.5
schedulers: {}
