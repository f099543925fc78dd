# The whole Table 1 analogue: 4 suites x 10 tasks x 20 init states x Delta = 1..9 x every
# method, Sync on top, plus the theta ablation on LIBERO-Spatial at Delta = 5 (the paper's
# Figure: success rate and control frequency vs theta). 36,800 + 1,600 episodes (the ablation's
# foresight points at Delta = 5 are the main table's). On this CPU: `scripts/full_sweep.sh`,
# over several sessions, init states 0-3 of every task first, then 4-7, ... (`--inits`), so a
# complete, coarser table exists early; its records go to results/full.
name: full
seed: 0
control_hz: 20
# 4 episodes per worker, policy calls batched (24% less CPU than unbatched here); 4 divides the
# 20 init states, so every batch group lies inside one --inits block of 4
batch: 4
# 38,400 records: the per-step confidence series only where the report plots it (foresight_sched)
step_confidence: foresight_sched
policy: {name: pi05, config: {checkpoint: checkpoints/base_small}}
method_policies:
  vlash: {name: pi05, config: {checkpoint: checkpoints/vlash_small}}
  foresight: {name: pi05, config: {checkpoint: checkpoints/foresight_small}}
  foresight_sched: {name: pi05, config: {checkpoint: checkpoints/foresight_small}}
suites: [libero_spatial, libero_object, libero_goal, libero_10]
tasks: all
init_states: 20
methods: [sync, naive_async, rtc, vlash, foresight, foresight_sched]
latency_steps: [1, 2, 3, 4, 5, 6, 7, 8, 9]
expert_latency_steps: auto
sync_latency_steps: [0]
theta: -1.0  # as configs/sweeps/default.yaml explains (-1.5 in results/full, the 2026-12-23 set)
theta_ablation:
  suites: [libero_spatial]
  latency_steps: [5]
  thetas: [-0.5, -1.25, -1.5, -1.75, -2.0, -2.5, -3.0, -4.0]
