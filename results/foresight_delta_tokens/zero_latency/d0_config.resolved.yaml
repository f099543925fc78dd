# Resolved sweep config (every default explicit); rerun with
#   foresight eval --config /tmp/diag/d0/config.resolved.yaml
# source config: /tmp/diag/d0.yaml
# git revision: 5fa55325717e-dirty
# machine: vm, 2 cores, Linux 6.18.44-fc-v4990 x86_64, OpenBLAS SkylakeX
# started: 2026-12-22T13:39:41Z
name: diag_zero_latency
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
      future: current
  vlash:
    name: pi05
    config:
      checkpoint: checkpoints/vlash_small
suites: [libero_spatial]
tasks: all
init_states: [0, 1, 2, 3]
methods: [vlash, foresight]
latency_steps: [0]
expert_latency_steps: auto
sync_latency_steps: [0]
theta: -1.5
schedulers:
  vlash:
    exec_horizon: 5
  foresight:
    exec_horizon: 5
