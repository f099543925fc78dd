run: bc_small
mode: bc
model_config: configs/model/small.yaml
tokenizer_config: configs/tokenizer/small.yaml
init_from: results/train/bc_80_2026-12-25/checkpoint
export_base: ""
steps: 2351
batch_size: 256
seed: 42
workers: 14
prefetch_batches: 32
torch_threads: 0
device: auto
bf16_autocast: true
log_every: 50
checkpoint_every: 1000
export_dtype: f16
expert_only: false
cache_prefix: false
data:
  paths:
    - /tmp/fsdata
    - /tmp/fsdata_dart
  max_tasks: 0
  max_episodes_per_task: 0
  held_out_episodes: 2
  load_threads: 8
augment:
  enabled: true
  max_shift_px: 8
  brightness: 0.10000000000000001
  contrast: 0.10000000000000001
optim:
  lr: 0.00029999999999999997
  min_lr_ratio: 0.10000000000000001
  warmup_steps: 500
  beta1: 0.90000000000000002
  beta2: 0.94999999999999996
  eps: 1e-08
  weight_decay: 1e-10
  grad_clip_norm: 1
  ema_decay: 0.999
  flat: true
vlash:
  max_offset: 10
correction:
  delta_max: 10
  train_vlm: false
  train_reducer: true
  confidence_loss: paper
  confidence_lambda: 0.10000000000000001
  cache_hidden: true
  residual_mean: false
  delta_tokens: false
  future_state: false
  predicted_future: 0
