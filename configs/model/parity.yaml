# Parity check against Hugging Face transformers (policy/parity/parity.py): the full model's
# per-layer structure (SigLIP head_dim 72; Gemma 8 query heads, 1 KV head, head_dim 256) at
# reduced width and depth, so the exchanged safetensors file stays ~25 MB.
name: parity
vision:
  image_size_px: 56       # 4 x 4 patches of 14 px
  patch_size_px: 14
  width: 288              # 4 heads x 72, as So400m's 16 x 72
  depth: 2
  mlp_dim: 1076
  num_heads: 4
vlm:
  width: 256
  depth: 2
  mlp_dim: 1024
  num_heads: 8
  num_kv_heads: 1
  head_dim: 256
expert:
  width: 128
  depth: 2
  mlp_dim: 512
  num_heads: 8
  num_kv_heads: 1
  head_dim: 256
model:
  vocab_size: 512
  num_cameras: 2
  max_token_len: 24
correction:
  enabled: false
