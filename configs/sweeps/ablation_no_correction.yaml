# Foresight without future correction: the foresight expert gets reducer(H_t) of the stale
# observation itself (pi05 `future: current`, the "no change" predictor) instead of the
# correction module's prediction of reducer(H_{t+Delta}). Compare with foresight's records at
# the same points of the full sweep (results/full/): what the module buys closed-loop, apart
# from what the reducer-conditioned expert does. LIBERO-Spatial, every task, init states 0-3,
# Delta in {1, 5, 9}: 120 episodes.
name: ablation_no_correction
seed: 0
control_hz: 20
batch: 4
policy: {name: pi05, config: {checkpoint: checkpoints/base_small}}
method_policies:
  foresight: {name: pi05, config: {checkpoint: checkpoints/foresight_small, future: current}}
suites: [libero_spatial]
tasks: all
init_states: 4
methods: [foresight]
latency_steps: [1, 5, 9]
theta: -1.5
