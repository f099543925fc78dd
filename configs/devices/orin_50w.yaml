# Device latency profile (see orin_30w.yaml for the format and how it becomes steps).
# Source: Jetson-PI paper, tables tab:latency_breakdown_vla (naive) and tab:latency_breakdown
# (the optimisations stacked in turn). Not measured by foresight.
device: orin_50w
description: NVIDIA Jetson AGX Orin 64 GB, 50 W power mode
source: jetson-pi-paper tables tab:latency_breakdown_vla, tab:latency_breakdown
hardware: {bandwidth_gb_s: 204.8, tops: 275, max_power_w: 50}
paths:
  naive: {vit_ms: 152.3, llm_ms: 631.0, expert_ms: 536.8, total_ms: 1420.8}
  graph_reuse: {vit_ms: 79.5, llm_ms: 212.6, expert_ms: 184.0, total_ms: 476.1}
  optimized: {vit_ms: 79.5, llm_ms: 210.3, expert_ms: 123.1, total_ms: 412.9}
