# foresight with the expert's future state (checkpoints/foresight_state_small: stage 1 continued
# with correction.future_state, the schedulers' future_state on; not in the tree since the
# 2026-12-24 set replaced the foresight_small it was made from: remake it first with the command
# in results/foresight_future_state/README.md) at the full sweep's points of
# init states 0-3, Delta 1, 5, 9, on LIBERO-Spatial, -Object and -Goal: same seeds and batch
# groups as configs/sweeps/full.yaml, so every episode pairs with results/full's foresight and
# foresight_sched records (results/foresight_future_state/README.md).
name: future_state_check
seed: 0
control_hz: 20
batch: 4
step_confidence: foresight_sched
policy: {name: pi05, config: {checkpoint: checkpoints/base_small}}
method_policies:
  foresight: {name: pi05, config: {checkpoint: checkpoints/foresight_state_small}}
  foresight_sched: {name: pi05, config: {checkpoint: checkpoints/foresight_state_small}}
schedulers:
  foresight: {future_state: true}
  foresight_sched: {future_state: true}
suites: [libero_spatial, libero_object, libero_goal]
tasks: all
init_states: 4
methods: [foresight, foresight_sched]
latency_steps: [1, 5, 9]
expert_latency_steps: auto
theta: -1.5
