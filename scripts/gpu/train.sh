#!/usr/bin/env bash
# Training on the GPU machine (device tool), one call at a time, each under 9 minutes:
#   scripts/gpu/train.sh [next|build|demos|bc|vlash|correction1|correction2|eval]
# `next` (default) builds if needed, generates the demos if missing, then runs the first
# unfinished stage (bc -> vlash -> correction1 -> correction2 -> eval) for what is left of the
# call's budget (FS_TRAIN_MINUTES, default 8), checkpointing with --max-minutes and resuming
# with --resume; call it again until it prints "all stages done". Resumable state stays on the
# warm machine under build-gpu/train-runs/ (too big to bring back); each finished stage's
# exported checkpoint (f16, < 16 MB per file), log.csv and config are copied to
# $OUT/train/<run>/, and eval-correction's report to $OUT/train/correction_eval.md.
set -uo pipefail
STAGE="${1:-next}"
BUDGET_MIN="${FS_TRAIN_MINUTES:-8}"
T0=$(date +%s)
source scripts/gpu/env.sh
OUT="${OUT:-/tmp/out}"
RUNS=build-gpu/train-runs
DATA="${FS_DATA_DIR:-build-gpu/data}"
FS=build-gpu/app/foresight
mkdir -p "$OUT/train" "$RUNS"

left_min() { echo $(( BUDGET_MIN - ($(date +%s) - T0) / 60 )); }

build() {
  fs_build_gpu foresight && test -x "$FS" || { echo "build failed"; exit 1; }
}

demos() {
  # The demo generator resumes per task; run it until every task file is complete.
  local m; m=$(left_min)
  timeout --signal=INT "$(( m * 60 ))" "$FS" demos --jobs 16 --out "$DATA" 2>&1 | tail -5
}

demos_done() { [ "$(find "$DATA" -name '*_demo.hdf5' 2>/dev/null | wc -l)" -ge 40 ]; }

# run_stage <run> <cli words...>: trains until done or out of budget; returns 0 when exported.
run_stage() {
  local run="$1"; shift
  local dir="$RUNS/$run"
  if [ -f "$dir/checkpoint/model.safetensors" ]; then return 0; fi
  local m; m=$(left_min)
  if [ "$m" -lt 1 ]; then return 1; fi
  nvidia-smi --query-gpu=name,memory.used --format=csv,noheader
  "$FS" train "$@" --resume --max-minutes "$m" --no-progress \
      --out "$dir" --set "data.paths=[$DATA]" 2>&1 | tail -20
  cp "$dir/log.csv" "$OUT/train/${run}_log.csv" 2>/dev/null
  if [ -f "$dir/checkpoint/model.safetensors" ]; then
    mkdir -p "$OUT/train/$run"
    cp -r "$dir/checkpoint/." "$OUT/train/$run/"
    ls -la "$OUT/train/$run"
    return 0
  fi
  return 1
}

bc()  { run_stage bc_small bc --config configs/train/bc_small.yaml; }
vlash() { run_stage vlash_small vlash --config configs/train/vlash_small.yaml; }
c1() {
  run_stage correction1_small correction --stage 1 --config configs/train/correction_stage1.yaml \
    --set "init_from=$RUNS/bc_small/checkpoint"
}
c2() {
  run_stage correction2_small correction --stage 2 --config configs/train/correction_stage2.yaml \
    --set "init_from=$RUNS/correction1_small/checkpoint"
}
evalc() {
  "$FS" train eval-correction --config configs/train/correction_stage2.yaml \
    --set "data.paths=[$DATA]" --checkpoint "$RUNS/correction2_small/checkpoint" \
    --out "$OUT/train/correction_eval.md" 2>&1 | tail -20
}

case "$STAGE" in
  build) build ;;
  demos) build; demos ;;
  bc) build; bc ;;
  vlash) build; vlash ;;
  correction1) build; c1 ;;
  correction2) build; c2 ;;
  eval) build; evalc ;;
  next)
    build
    if ! demos_done; then demos; demos_done || { echo "demos incomplete: call again"; exit 0; }; fi
    bc && vlash && c1 && c2 && { [ -f "$OUT/train/correction_eval.md" ] || evalc; } \
      && echo "all stages done"
    ;;
  *) echo "unknown stage $STAGE"; exit 2 ;;
esac
