# The base model's synchronous success rate (issue #5's target: >= 90% per suite over the 50
# eval init states): every task of every suite, sync only. `init_states: 50` is the full
# measurement (2,000 episodes); scripts/gpu/pipeline_bg.sh runs it with fewer on the GPU
# machine's cores (--set init_states=N).
# Format: bench/sweep/sweep_config.h.
name: base_sync
seed: 0
control_hz: 20
policy: {name: pi05, config: {checkpoint: checkpoints/base_small}}
suites: [libero_spatial, libero_object, libero_goal, libero_10]
tasks: all
init_states: 50
methods: [sync]
latency_steps: [0]
sync_latency_steps: [0]
