# Device latency profile (see orin_30w.yaml for the format and how it becomes steps).
# Source: Jetson-PI paper, tables tab:latency_breakdown_vla and tab:latency_breakdown.
device: thor
description: NVIDIA Jetson Thor
source: jetson-pi-paper tables tab:latency_breakdown_vla, tab:latency_breakdown
hardware: {bandwidth_gb_s: 273, tops: 510, max_power_w: 130}
paths:
  naive: {vit_ms: 61.7, llm_ms: 187.0, expert_ms: 209.2, total_ms: 457.9}
  graph_reuse: {vit_ms: 51.6, llm_ms: 159.2, expert_ms: 161.3, total_ms: 372.1}
  optimized: {vit_ms: 51.6, llm_ms: 156.2, expert_ms: 101.7, total_ms: 309.5}
