# Device latency profile (see orin_30w.yaml for the format and how it becomes steps).
# Source: Jetson-PI paper, table tab:latency_breakdown_vla (pi0.5, naive PyTorch).
device: a6000
description: NVIDIA RTX A6000
source: jetson-pi-paper table tab:latency_breakdown_vla
hardware: {bandwidth_gb_s: 768, tops: 309, max_power_w: 300}
paths:
  naive: {vit_ms: 23.8, llm_ms: 51.2, expert_ms: 50.2, total_ms: 128.2}
