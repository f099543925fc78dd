# Device latency profile (see orin_30w.yaml for the format and how it becomes steps).
# Source: Jetson-PI paper, table tab:latency_breakdown_vla (pi0.5, naive PyTorch).
device: rtx4090
description: NVIDIA GeForce RTX 4090
source: jetson-pi-paper table tab:latency_breakdown_vla
hardware: {bandwidth_gb_s: 1024, tops: 309, max_power_w: 450}
paths:
  naive: {vit_ms: 13.2, llm_ms: 35.9, expert_ms: 25.2, total_ms: 76.4}
