#!/usr/bin/env bash
# One device call: can the GPU machine render with EGL (scripts/gpu/egl_probe.py), and what
# harness throughput does a sharded, batched CUDA sweep reach there (for planning the full sweep)?
# Needs .gpu-debs carried and checkpoints/base_small in the tree. With the OSMesa debs (41 MB)
# move vlash_small and foresight_small aside (the tree must stay under 64 MiB); with the EGL-only
# debs (`FS_GPU_GL=egl scripts/gpu/fetch_debs.sh`, 11 MB) all three fit, and every method of the
# full sweep runs on its own checkpoint. Env: PROBE_SWEEP_S (default 200), PROBE_PROCS (12),
# PROBE_BATCH (8), PROBE_DTYPE (bf16), PROBE_METHODS ("sync, naive_async, rtc"; VLASH and the
# foresight methods need their checkpoints in the tree). Writes $OUT/{egl.txt,sweep.md,sweep.tar}.
set -uo pipefail
OUT="${OUT:-/tmp/out}"
mkdir -p "$OUT"
source scripts/gpu/env.sh
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
python3 scripts/gpu/egl_probe.py >"$OUT/egl.txt" 2>&1
echo "egl probe rc $?"; tail -4 "$OUT/egl.txt"
t=$(date +%s)
fs_build_gpu foresight || exit 1
echo "build: $(( $(date +%s) - t )) s"
n=${PROBE_PROCS:-12}
cfg=/tmp/sweep_probe.yaml
cat >"$cfg" <<YAML
name: sweep_probe
seed: 0
control_hz: 20
policy: {name: pi05, config: {checkpoint: checkpoints/base_small, device: cuda, dtype: ${PROBE_DTYPE:-bf16}}}
suites: [libero_spatial, libero_object, libero_goal, libero_10]
tasks: all
init_states: 2
methods: [${PROBE_METHODS:-sync, naive_async, rtc}]
latency_steps: [1, 5, 9]
sync_latency_steps: [0]
batch: ${PROBE_BATCH:-8}
YAML
if [ -d checkpoints/vlash_small ] && [ -d checkpoints/foresight_small ]; then
  mp="{name: pi05, config: {device: cuda, dtype: ${PROBE_DTYPE:-bf16}, checkpoint: checkpoints"
  cat >>"$cfg" <<YAML
method_policies:
  vlash: $mp/vlash_small}}
  foresight: $mp/foresight_small}}
  foresight_sched: $mp/foresight_small}}
YAML
fi
echo "render backend: ${FORESIGHT_GL:-osmesa}"
t=$(date +%s)
shards=()
for i in $(seq 0 $((n - 1))); do
  timeout "${PROBE_SWEEP_S:-200}" build-gpu/app/foresight eval --config "$cfg" --jobs 1 \
    --shard "$i/$n" --no-report --out /tmp/sweep_probe >/tmp/sweep.$i.log 2>&1 &
  shards+=($!)
done
# Where the time goes: GPU utilisation and CPU busy share every 10 s while the shards run.
(
  prev=($(head -1 /proc/stat))
  while sleep 10; do
    cur=($(head -1 /proc/stat))
    busy=$(( (cur[1]+cur[2]+cur[3]+cur[6]+cur[7]) - (prev[1]+prev[2]+prev[3]+prev[6]+prev[7]) ))
    idle=$(( (cur[4]+cur[5]) - (prev[4]+prev[5]) ))
    echo "$(date -u +%T) cpu $(( 100 * busy / (busy + idle + 1) ))% gpu $(nvidia-smi \
      --query-gpu=utilization.gpu,memory.used --format=csv,noheader)"
    prev=("${cur[@]}")
  done
) >"$OUT/util.txt" 2>&1 &
monitor=$!
wait "${shards[@]}"
kill "$monitor" 2>/dev/null
wall=$(( $(date +%s) - t ))
build-gpu/app/foresight eval merge /tmp/sweep_probe >/tmp/merge.log 2>&1
eps=$(cat /tmp/sweep_probe/episodes.jsonl 2>/dev/null | wc -l)
{
  echo "# GPU sweep probe"
  echo "$(nvidia-smi --query-gpu=name --format=csv,noheader), $(nproc) cores, git $(git rev-parse --short HEAD 2>/dev/null)"
  echo "$n processes x batch ${PROBE_BATCH:-8}, dtype ${PROBE_DTYPE:-bf16}: $eps episodes in $wall s = $(( eps * 3600 / (wall > 0 ? wall : 1) )) episodes/h"
  grep -h "error\|Error" /tmp/sweep.*.log | head -5
  tail -c 400 /tmp/sweep.0.log | tr '\r' '\n' | tail -3
  echo "utilisation (every 10 s):"; cat "$OUT/util.txt"
} | tee "$OUT/sweep.md"
tar -cf "$OUT/sweep.tar" -C /tmp sweep_probe sweep.0.log merge.log 2>/dev/null
ls -la "$OUT"
