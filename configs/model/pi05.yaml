# pi0.5 at full size (openpi pi05_libero): SigLIP So400m/14 + Gemma-2B VLM + Gemma-300M adaRMS
# expert, ~3.35 B parameters, plus the Jetson-PI correction module (~44 M, launcher values).
# Facts: /work/shared/reference/jetson-pi-and-pi05.md sections 1.2, 3, 4.
name: pi05
vision:
  image_size_px: 224      # 16 x 16 = 256 tokens per camera
  patch_size_px: 14
  width: 1152
  depth: 27
  mlp_dim: 4304
  num_heads: 16
vlm:
  width: 2048
  depth: 18
  mlp_dim: 16384
  num_heads: 8
  num_kv_heads: 1
  head_dim: 256
expert:
  width: 1024
  depth: 18
  mlp_dim: 4096
  num_heads: 8
  num_kv_heads: 1
  head_dim: 256
model:
  vocab_size: 257152
  num_cameras: 3          # base, left wrist, right wrist (masked for LIBERO)
  max_token_len: 200      # openpi libero; use 48 or 64 as a fixed padded prompt for latency
  action_dim: 32
  proprio_dim: 32
  chunk_len: 10
  num_denoise_steps: 10
  future_mask: consistent
correction:
  enabled: true
  num_tokens: 4
  num_reducer_heads: 8    # the launcher's value (serving code silently used 4)
  num_future_heads: 8
  action_embed_dim: 128
  action_encoder_out_dim: 384
  action_encoder_heads: 4
  proprio_embed_dim: 128
  time_embed_dim: 128
  time_fourier_dim: 16
  ffn_multiplier: 4
  max_prefix_len: 10
