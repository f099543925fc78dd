# Resolved sweep config (every default explicit); rerun with
#   foresight eval --config /tmp/pfc/config.resolved.yaml
# source config: /work/main/configs/sweeps/predicted_future_check.yaml
# git revision: 4c4acc794525-dirty
# machine: vm, 2 cores, Linux 7.3.0-fc-v793 x86_64, OpenBLAS Haswell
# started: 2026-12-24T06:11:25Z
name: predicted_future_check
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
      checkpoint: checkpoints/foresight_pred_small
  foresight_sched:
    name: pi05
    config:
      checkpoint: checkpoints/foresight_pred_small
suites: [libero_spatial, libero_object, libero_goal]
tasks: all
init_states: [0, 1, 2, 3]
methods: [foresight, foresight_sched]
latency_steps: [1, 5, 9]
expert_latency_steps: auto
sync_latency_steps: [0]
theta: -1.5
schedulers:
  foresight:
    future_state: true
  foresight_sched:
    future_state: true
