# Correction-aware training, stage 2: the correction module (reducer frozen) predicts
# reducer(H_{t+delta}) from H_t, q_t and the committed a_t..a_{t+delta-1}; confidence trained by
# the paper's L_pred + lambda |c + L_pred| (correction.confidence_loss: nll for Jetson-PI's
# Gaussian NLL). reducer(H) is cached per frame (VLM and reducer are frozen).
run: correction2_small
mode: correction2
model_config: configs/model/small.yaml
tokenizer_config: configs/tokenizer/small.yaml
init_from: results/train/correction1_small/checkpoint
steps: 8000
batch_size: 128
seed: 42
workers: 8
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
  confidence_loss: paper
  confidence_lambda: 0.1
  cache_hidden: true
  residual_mean: true  # predict the change from reducer(H_t) (mean_head zeroed at the start)
