# Resolved sweep config (every default explicit); rerun with
#   foresight eval --config /tmp/ev_s1cur/config.resolved.yaml
# source config: /tmp/new_s1_current.yaml
# git revision: 08ae207df95c-dirty
# machine: vm, 2 cores, Linux 6.18.44-fc-v1607 x86_64, OpenBLAS SkylakeX
# started: 2026-12-15T08:15:48Z
name: new_stage1_current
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
      checkpoint: /tmp/c1new
      future: current
suites: [libero_spatial]
tasks: all
init_states: [0, 1, 2, 3]
methods: [foresight]
latency_steps: [1, 5, 9]
expert_latency_steps: auto
sync_latency_steps: [0]
theta: -1.5
schedulers: {}
