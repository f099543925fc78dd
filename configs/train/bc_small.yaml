# Behaviour cloning of the small pi0.5 on all 40 tasks' demos (one multi-task, language-
# conditioned model, chunk H = 10, prompt = instruction). Sized for ~15 min on one H100 with
# bf16 autocast (scripts/gpu/train.sh); samples/s is in results/train/bc_small/log.csv.
run: bc_small
mode: bc
model_config: configs/model/small.yaml
tokenizer_config: configs/tokenizer/small.yaml
steps: 15000
batch_size: 64
seed: 42
workers: 14
prefetch_batches: 32
device: auto
bf16_autocast: true
log_every: 50
checkpoint_every: 1000
export_dtype: f16          # keeps the exported checkpoint under 16 MB
data:
  paths: [data]
  held_out_episodes: 2     # per task, for the correction evaluation
  load_threads: 8
augment:
  enabled: true
  max_shift_px: 8
  brightness: 0.1
  contrast: 0.1
optim:
  lr: 3.0e-4
  min_lr_ratio: 0.1
  warmup_steps: 500
  beta1: 0.9
  beta2: 0.95
  weight_decay: 1.0e-10
  grad_clip_norm: 1.0
  ema_decay: 0.999
