# Real-time executor vs virtual clock with the shipped pi0.5 small checkpoints on this machine's
# CPU (`foresight eval --realtime --config configs/sweeps/realtime_pi05_cpu.yaml`): Delta comes
# from the measured latency of real inference, not from emulated sleeps. Spatial and Goal, where
# the base model succeeds in about half of the default sweep's episodes, so the success
# columns can differ.
name: realtime_pi05_cpu
seed: 0
control_hz: 20
policy: {name: pi05, config: {checkpoint: checkpoints/base_small}}
method_policies:
  vlash: {name: pi05, config: {checkpoint: checkpoints/vlash_small}}
  foresight: {name: pi05, config: {checkpoint: checkpoints/foresight_small}}
  foresight_sched: {name: pi05, config: {checkpoint: checkpoints/foresight_small}}
suites: [libero_spatial, libero_goal]
tasks: [0]
init_states: 2
methods: [sync, naive_async, rtc, vlash, foresight, foresight_sched]
latency_steps: [1]
sync_latency_steps: [1]
theta: -1.5  # the rule of configs/sweeps/default.yaml for the 2026-12-23 set, which made its results (-1.0 since)
