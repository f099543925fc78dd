# A reduced small-config variant for the CPU pipeline check (configs/train/cpu_single_task.yaml):
# the small architecture at 64 px (16 tokens per camera), 2 layers per stack, so a training
# step fits the 2-core dev machine. Same tokenizer and action/proprio layout as small.yaml.
name: cpu_small
vision:
  image_size_px: 64
  patch_size_px: 16
  width: 128
  depth: 2
  mlp_dim: 512
  num_heads: 2
vlm:
  width: 128
  depth: 2
  mlp_dim: 512
  num_heads: 2
  num_kv_heads: 1
  head_dim: 64
expert:
  width: 64
  depth: 2
  mlp_dim: 256
  num_heads: 2
  num_kv_heads: 1
  head_dim: 64
model:
  vocab_size: 1024
  num_cameras: 2
  max_token_len: 32
  action_dim: 32
  proprio_dim: 32
  chunk_len: 10
  num_denoise_steps: 10
  future_mask: consistent
correction:
  enabled: true
  num_tokens: 4
  num_reducer_heads: 2
  num_future_heads: 2
  action_embed_dim: 32
  action_encoder_out_dim: 64
  action_encoder_heads: 2
  proprio_embed_dim: 32
  time_embed_dim: 32
  time_fourier_dim: 16
  ffn_multiplier: 4
  max_prefix_len: 10
