# Device latency profile measured by `foresight bench latency` (see orin_30w.yaml for the
# format). Written from the bench output; re-run the command below to refresh it.
device: h100
description: "NVIDIA H100 80GB HBM3"
source: "foresight bench latency --config configs/model/pi05.yaml --device cuda --dtype bf16 --prompt-len 48 --valid-tokens 12 --cameras 2 --steps 10 --repeats 30 --warmup 5 --out results/latency/h100_pi05.md --profile-out configs/devices/h100.yaml --profile-id h100 --python-json results/latency/h100_python_eager.json --machine-note NVIDIA H100 80GB HBM3, device tool (one GPU, nothing else running)"
paths:
  naive: {vit_ms: 16.628, llm_ms: 66.306, expert_ms: 114.027, total_ms: 197.885}
  naive_bf16: {vit_ms: 9.023, llm_ms: 13.833, expert_ms: 139.294, total_ms: 161.903}
  static_shapes: {vit_ms: 9.032, llm_ms: 11.297, expert_ms: 133.083, total_ms: 154.102}
  static_buffers: {vit_ms: 9.476, llm_ms: 12.274, expert_ms: 139.957, total_ms: 162.396}
  fused_attention: {vit_ms: 6.713, llm_ms: 11.670, expert_ms: 130.049, total_ms: 148.551}
  cuda_graphs: {vit_ms: 3.507, llm_ms: 7.659, expert_ms: 38.461, total_ms: 49.599}
  optimized: {vit_ms: 3.577, llm_ms: 7.795, expert_ms: 35.595, total_ms: 46.960}
