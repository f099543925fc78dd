# The pi0.5 architecture scaled down to train on one H100 in ~15 minutes and run one full
# inference (prefix + 10 Euler steps) on one CPU core in < 50 ms. 2 cameras at 128^2 with
# 16 px patches = 64 tokens each, a 32-token prompt (small shipped tokenizer).
name: small
vision:
  image_size_px: 128
  patch_size_px: 16
  width: 192
  depth: 4
  mlp_dim: 768
  num_heads: 3
vlm:
  width: 256
  depth: 4
  mlp_dim: 1024
  num_heads: 4
  num_kv_heads: 1
  head_dim: 64
expert:
  width: 128
  depth: 4
  mlp_dim: 512
  num_heads: 4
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
  num_reducer_heads: 4
  num_future_heads: 4
  action_embed_dim: 64
  action_encoder_out_dim: 128
  action_encoder_heads: 4
  proprio_embed_dim: 64
  time_embed_dim: 64
  time_fourier_dim: 16
  ffn_multiplier: 4
  max_prefix_len: 10
