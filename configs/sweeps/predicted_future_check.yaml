# foresight whose stage-1 expert was trained on the correction module's own predictions
# (checkpoints/foresight_pred_small: foresight_small + 4,000 stage-1 steps with
# correction.future_state and correction.predicted_future: 1, the schedulers' future_state on)
# at the points of configs/sweeps/future_state_check.yaml: the full sweep's init states 0-3,
# Delta 1, 5, 9, Spatial / Object / Goal, same seeds and batch groups, so every episode pairs
# with results/full's and results/foresight_future_state's (results/foresight_predicted_future/).
# The checkpoint is not committed (a regression): make it first with the training command in
# results/foresight_predicted_future/README.md and `cp -r /tmp/runs/c1fp/checkpoint
# checkpoints/foresight_pred_small`.
name: predicted_future_check
seed: 0
control_hz: 20
batch: 4
step_confidence: foresight_sched
policy: {name: pi05, config: {checkpoint: checkpoints/base_small}}
method_policies:
  foresight: {name: pi05, config: {checkpoint: checkpoints/foresight_pred_small}}
  foresight_sched: {name: pi05, config: {checkpoint: checkpoints/foresight_pred_small}}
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
