# A tiny pi0.5 for unit tests (same architecture, every dimension minimal but non-degenerate).
name: tiny
vision:
  image_size_px: 32
  patch_size_px: 8
  width: 32
  depth: 2
  mlp_dim: 64
  num_heads: 2
vlm:
  width: 48
  depth: 2
  mlp_dim: 96
  num_heads: 2
  num_kv_heads: 1
  head_dim: 16
expert:
  width: 32
  depth: 2
  mlp_dim: 64
  num_heads: 2
  num_kv_heads: 1
  head_dim: 16
model:
  vocab_size: 64
  num_cameras: 2
  max_token_len: 8
  action_dim: 32
  proprio_dim: 32
  chunk_len: 6
  num_denoise_steps: 10
correction:
  enabled: true
  num_tokens: 4
  num_reducer_heads: 2
  num_future_heads: 2
  action_embed_dim: 16
  action_encoder_out_dim: 24
  action_encoder_heads: 2
  proprio_embed_dim: 16
  time_embed_dim: 16
  time_fourier_dim: 16
  ffn_multiplier: 4
  max_prefix_len: 6
