# Resolved sweep config (every default explicit); rerun with
#   foresight eval --config /tmp/rec_sync/config.resolved.yaml
# source config: /work/main/configs/sweeps/base_sync.yaml
# git revision: cfd882c4d32b-dirty
# machine: vm, 2 cores, Linux 6.18.44-fc-v5701 x86_64, OpenBLAS Haswell
# started: 2026-12-25T13:41:25Z
name: base_sync
seed: 0
control_hz: 20
max_policy_steps: 0
batch: 4
policy:
  name: pi05
  config:
    checkpoint: /work/stash/recovery
suites: [libero_spatial, libero_object, libero_goal, libero_10]
tasks: all
init_states: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]
methods: [sync]
latency_steps: [0]
expert_latency_steps: auto
sync_latency_steps: [0]
theta: -0.5
schedulers: {}
