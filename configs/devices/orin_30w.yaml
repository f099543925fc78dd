# Device latency profile: pi0.5 component latencies on one device, per execution path.
# A profile plus a control frequency gives the evaluation harness its latency in control steps:
#   delta = ceil(total_ms * control_hz / 1000), delta_ae = ceil(expert_ms * control_hz / 1000).
# Source: Jetson-PI paper (../shared/reference/jetson-pi-paper.tex), table
# "tab:latency_breakdown_vla" (pi0.5 row, naive PyTorch). Not measured by foresight.
device: orin_30w
description: NVIDIA Jetson AGX Orin, 30 W power mode
source: jetson-pi-paper table tab:latency_breakdown_vla
hardware: {bandwidth_gb_s: 204.8, tops: 200, max_power_w: 30}
paths:
  naive: {vit_ms: 329.0, llm_ms: 858.2, expert_ms: 1102.2, total_ms: 2289.4}
