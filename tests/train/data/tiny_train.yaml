# Tiny training run for tests/train: the tiny model on the in-memory fixture, CPU, fp32.
run: test_tiny
mode: bc
model_config: configs/model/tiny.yaml
tokenizer_config: tests/train/data/tiny_tokenizer.yaml
steps: 30
batch_size: 4
seed: 7
workers: 2
prefetch_batches: 3
torch_threads: 1
device: cpu
log_every: 5
checkpoint_every: 10
data:
  held_out_episodes: 1
augment:
  enabled: true
  max_shift_px: 2
optim:
  lr: 3.0e-3
  warmup_steps: 5
  ema_decay: 0.99
vlash:
  max_offset: 3
correction:
  delta_max: 4
