run: cpu_single_task
mode: bc
model_config: configs/train/cpu_model.yaml
tokenizer_config: configs/tokenizer/small.yaml
init_from: ""
steps: 200
batch_size: 8
seed: 42
workers: 1
prefetch_batches: 4
torch_threads: 2
device: cpu
bf16_autocast: true
log_every: 10
checkpoint_every: 50
export_dtype: f16
data:
  paths:
    - data/libero_spatial
  max_tasks: 1
  max_episodes_per_task: 0
  held_out_episodes: 2
  load_threads: 1
augment:
  enabled: true
  max_shift_px: 8
  brightness: 0.10000000000000001
  contrast: 0.10000000000000001
optim:
  lr: 0.00050000000000000001
  min_lr_ratio: 0.10000000000000001
  warmup_steps: 20
  beta1: 0.90000000000000002
  beta2: 0.94999999999999996
  eps: 1e-08
  weight_decay: 1e-10
  grad_clip_norm: 1
  ema_decay: 0.995
vlash:
  max_offset: 10
correction:
  delta_max: 10
  train_vlm: false
  confidence_loss: paper
  confidence_lambda: 0.10000000000000001
  cache_hidden: true
