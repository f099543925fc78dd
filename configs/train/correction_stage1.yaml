# Correction-aware training, stage 1: the token reducer + action expert (VLM frozen unless
# correction.train_vlm) learn to act on reducer(H_{t+delta}) of the true future observation,
# targets a_{t+delta..t+delta+H-1}, delta ~ U{1..10}. Starts from the BC checkpoint.
run: correction1_small
mode: correction1
model_config: configs/model/small.yaml
tokenizer_config: configs/tokenizer/small.yaml
init_from: results/train/bc_small/checkpoint
steps: 4000
batch_size: 64
seed: 42
workers: 14
prefetch_batches: 32
device: auto
bf16_autocast: true
log_every: 50
checkpoint_every: 1000
export_dtype: f16
data:
  paths: [data]
  held_out_episodes: 2
  load_threads: 8
optim:
  lr: 3.0e-4
  min_lr_ratio: 0.1
  warmup_steps: 200
  weight_decay: 1.0e-10
  grad_clip_norm: 1.0
  ema_decay: 0.999
correction:
  delta_max: 10
  train_vlm: false
  # The expert is told Delta (a learned table added to its future tokens; not in Jetson-PI):
  # without it the expert aims at a middle offset and fails most at small Delta
  # (results/foresight_delta_tokens/README.md). false gives Jetson-PI's expert.
  delta_tokens: true
