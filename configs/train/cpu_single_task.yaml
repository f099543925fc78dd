# CPU check that the pipeline learns: BC of a reduced small pi0.5 (cpu_model.yaml) on one task
# (libero_spatial/00_between_plate_ramekin, 20 demos: `foresight demos --task libero_spatial/0
# --per-task 20`), fp32, about 15 minutes on the 2-core dev machine (shared; ~4 s/step). Loss curve:
# results/train/cpu_single_task/loss.png.
run: cpu_single_task
mode: bc
model_config: configs/train/cpu_model.yaml
tokenizer_config: configs/tokenizer/small.yaml
steps: 200
batch_size: 8
seed: 42
workers: 1
prefetch_batches: 4
torch_threads: 2
device: cpu
log_every: 10
checkpoint_every: 50
export_dtype: f16
data:
  paths: [data/libero_spatial]
  max_tasks: 1
  held_out_episodes: 2
  load_threads: 1
augment:
  enabled: true
  max_shift_px: 8
optim:
  lr: 5.0e-4
  warmup_steps: 20
  min_lr_ratio: 0.1
  ema_decay: 0.995
