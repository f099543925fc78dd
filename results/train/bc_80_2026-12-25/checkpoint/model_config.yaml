name: small
vision:
  image_size_px: 128
  patch_size_px: 16
  width: 192
  depth: 4
  mlp_dim: 576
  num_heads: 3
  layer_norm_eps: 9.9999999999999995e-07
vlm:
  width: 256
  depth: 4
  mlp_dim: 768
  num_heads: 4
  num_kv_heads: 1
  head_dim: 64
  rms_norm_eps: 9.9999999999999995e-07
  rope_base: 10000
expert:
  width: 128
  depth: 4
  mlp_dim: 512
  num_heads: 4
  num_kv_heads: 1
  head_dim: 64
  rms_norm_eps: 9.9999999999999995e-07
  rope_base: 10000
model:
  vocab_size: 1024
  num_cameras: 2
  max_token_len: 32
  action_dim: 32
  proprio_dim: 32
  chunk_len: 10
  num_denoise_steps: 10
  time_min_period: 0.0040000000000000001
  time_max_period: 4
  state_conditioning: false
  future_mask: consistent
  init_std: 0.02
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
  layer_norm_eps: 9.9999999999999995e-07
  logvar_clip: 20
  residual_mean: false
  delta_tokens: false
