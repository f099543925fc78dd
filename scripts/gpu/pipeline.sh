#!/usr/bin/env bash
# The whole GPU session in one warm machine (device tool), from the repository root with
# .gpu-debs carried. Call it again and again (each call < 10 minutes) until it prints
# "pipeline: all done":
#   first call: builds, starts scripts/gpu/pipeline_bg.sh in its own process session (demos ->
#               BC and VLASH in parallel -> correction stages 1, 2 -> eval-correction; FS_TRAIN_BENCH=1
#               runs bench/micro/train_step_bench before it), then runs
#               the model check (CUDA tests, HF parity, bf16 timings) in the foreground;
#   later calls: wait for the background stages, printing their progress.
# FS_SKIP_MODEL_CHECK=1 leaves the model check out (the first call then waits too), for a short
# device budget: the check's CUDA tests compete with demo generation for the cores.
# The correction checkpoints are deltas against bc_small (policy/train/checkpoint.h), so each
# file stays far below 16 MiB; ship them with base.txt pointing at the shipped BC checkpoint.
# Every call copies what has finished into $OUT (at most 8 files a call, each < 16 MiB):
#   model/{gpu_model.md,parity.md,log.txt,tests.txt}        (first call)
#   train/<run>.model.safetensors, <run>.correction.safetensors, <run>.meta.tar, correction_eval.md,
#   demos.txt, base_sync.tar (the base model's sync eval run directory)
# A file already returned by an earlier call is not sent again (recorded in $STATE/sent).
# The machine is lost when idle for 30 s, so nothing here survives a gap between calls.
# The carried tree must stay under 64 MiB: the tracked checkpoints/ (31 MB) plus the OSMesa
# .gpu-debs (41 MB) do not fit, so with those move checkpoints/ aside for device calls (`mv
# checkpoints /tmp/ck_aside`, back with `git checkout checkpoints`). The EGL-only debs
# (`FS_GPU_GL=egl scripts/gpu/fetch_debs.sh`, 9 MB; rendering through NVIDIA's EGL, checked on
# an H100 in results/perf/gpu_sweep_probe.md) fit beside all of checkpoints/, which FS_BC_INIT
# can then warm-start from.
set -uo pipefail
T0=$(date +%s)
CALL_S=${FS_CALL_S:-560}
OUT="${OUT:-/tmp/out}"
STATE=/tmp/fspipe
mkdir -p "$STATE" "$OUT"
source scripts/gpu/env.sh
left() { echo $((CALL_S - ($(date +%s) - T0))); }

checked=0  # 1 when this call ran the model check (it used the call's time)
if [ ! -f "$STATE/started" ]; then
  nvidia-smi --query-gpu=name,memory.total --format=csv,noheader
  echo "cores: $(nproc)  git: $(git rev-parse --short HEAD 2>/dev/null || echo '?')  gdb: $(command -v gdb || echo none)"
  t=$(date +%s)
  targets=(foresight)  # the CUDA tests only when the model check runs (saves build time)
  [ "${FS_SKIP_MODEL_CHECK:-0}" != 1 ] && targets+=(policy_device_test policy_model_test)
  [ "${FS_TRAIN_BENCH:-0}" = 1 ] && targets+=(train_step_bench)
  FS_BUILD_LOGS="$STATE" fs_build_gpu -k "${targets[@]}"
  echo "build: $(( $(date +%s) - t )) s"
  [ -x build-gpu/app/foresight ] || { tail -40 "$STATE/build.log"; exit 1; }
  # FS_TRAIN_BENCH=1: bench/micro/train_step_bench (optim.flat against per-tensor AdamW, batch
  # 256 and 64) before the demos take the cores, into $OUT/train_step_bench.{txt,json}.
  if [ "${FS_TRAIN_BENCH:-0}" = 1 ] && [ -x build-gpu/bench/micro/train_step_bench ]; then
    fs_train_step_bench "$OUT" 240
    # FS_BC_FLAT=auto trains with whichever optimizer the bench found faster at batch 256
    # (flat only when it is at least 5% faster: the per-tensor loop trained every checkpoint
    # before 2026-12-25; without FS_BC_FLAT the config's default, flat, applies).
    python3 - "$OUT/train_step_bench.json" >"$STATE/optim_flat" <<'PY' || echo false >"$STATE/optim_flat"
import json, sys
rate = {b["name"].split("/")[2]: b.get("samples_per_s", 0)
        for b in json.load(open(sys.argv[1]))["benchmarks"] if b["name"].startswith("BM_TrainStep/256/")}
print("true" if rate.get("1", 0) >= 1.05 * rate.get("0", float("inf")) else "false")
PY
    echo "optim.flat for FS_BC_FLAT=auto: $(cat "$STATE/optim_flat")"
  fi
  touch "$STATE/started"
  setsid nohup bash scripts/gpu/pipeline_bg.sh >"$STATE/bg.log" 2>&1 </dev/null &
  echo "background pipeline started (pid $!)"
  if [ "${FS_SKIP_MODEL_CHECK:-0}" != 1 ]; then
    mkdir -p "$OUT/model"
    BUDGET_S=$(( $(left) - 30 )) OUT="$OUT/model" bash scripts/gpu/model_check.sh >/dev/null 2>&1
    tail -25 "$OUT/model/gpu_model.md"
    grep -E "rel|max" "$OUT/model/parity.md" | head -20
    tail -3 "$STATE/bg.log"
    checked=1
  fi
fi
if [ "$checked" = 0 ]; then
  # Wait for progress, leaving time to copy files back.
  while [ "$(left)" -gt 25 ] && [ ! -f "$STATE/all.done" ]; do
    sleep 20
    echo "--- $(date -u +%T) $(tail -c 300 "$STATE/bg.log" | tr '\r' '\n' | tail -2 | tr '\n' ' ')"
  done
fi

# Copy what has finished and was not sent before.
touch "$STATE/sent"
cp "$STATE/bg.log" "$OUT/bg.log" 2>/dev/null
sent=$(find "$OUT" -type f | wc -l)
pending=0  # finished files left for the next call (at most 8 files come back per call)
send() {  # send SRC NAME
  grep -qxF "$2" "$STATE/sent" && return 0
  [ -f "$1" ] || return 0
  [ "$sent" -ge 8 ] && { pending=1; return 0; }
  mkdir -p "$OUT/train"
  cp "$1" "$OUT/train/$2" && echo "$2" >>"$STATE/sent" && sent=$((sent + 1))
}
for run in bc_small vlash_small correction2_small; do
  d="$PWD/build-gpu/train-runs/$run"  # absolute: tar -C below changes directory first
  [ -f "$STATE/$run.done" ] || continue
  if ! grep -qxF "$run.meta.tar" "$STATE/sent"; then
    tar -cf "$STATE/$run.meta.tar" -C "$STATE" demo_files.txt \
      -C "$d" log.csv $(cd "$d" && ls loss.png 2>/dev/null) \
      -C checkpoint $(cd "$d/checkpoint" && ls | grep -v safetensors)
  fi
  send "$d/checkpoint/model.safetensors" "$run.model.safetensors"
  send "$d/checkpoint/correction.safetensors" "$run.correction.safetensors"
  send "$STATE/$run.meta.tar" "$run.meta.tar"
done
send "$STATE/correction_eval.md" correction_eval.md
[ -f "$STATE/demos.done" ] && send "$STATE/demos.txt" demos.txt
[ -f "$STATE/sync.done" ] && send "$STATE/base_sync.tar" base_sync.tar
ls -la "$OUT" "$OUT/train" 2>/dev/null
[ -f "$STATE/all.done" ] && [ "$pending" = 0 ] && echo "pipeline: all done"
exit 0
