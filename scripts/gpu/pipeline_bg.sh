#!/usr/bin/env bash
# Background half of scripts/gpu/pipeline.sh (started once, in its own process session, so it
# outlives the device call that started it): demos -> BC || VLASH -> correction 1 -> 2 -> eval.
# Stage time limits (minutes) come from the environment, sized so the whole chain fits one
# 30-minute machine: FS_DEMO_MIN 7, FS_BC_MIN 7, FS_C1_MIN 3, FS_C2_MIN 3 (fractions allowed;
# a training limit includes its data loading, 2-3 minutes for 1,680 demos, and stage 2's cache pass),
# FS_EVAL_S 120 for eval-correction (0 skips it), FS_DEMO_PER_TASK 50, and the base model's sync
# eval FS_SYNC_INITS 10 (0 skips it), FS_SYNC_S 420, FS_SYNC_JOBS 12; FS_DEMO_PROCS 14 demo processes. A task's demos land
# in its file only when all of them are done (a stage cut by its limit loses the unfinished
# tasks), so a short budget wants fewer demos per task over all 40 tasks, not 50 over a few.
# Each training stage runs with --export-on-stop, so a stage cut by its limit still leaves its
# checkpoint.
# FS_BASE (a checkpoint directory in the carried tree, e.g. checkpoints/base_small) skips BC,
# VLASH and the base's sync eval and trains the correction stages on that base; FS_C1_INIT
# (default: the base) starts stage 1 elsewhere, e.g. checkpoints/foresight_small to continue
# its reducer and expert, and FS_C1_STEPS sizes stage 1's cosine schedule. FS_BC_ONLY=1 stops
# after BC, VLASH and the base's sync eval.
set -uo pipefail
source scripts/gpu/env.sh
STATE=/tmp/fspipe
DATA=/tmp/fsdata
RUNS=build-gpu/train-runs
FS=build-gpu/app/foresight
mkdir -p "$RUNS" "$DATA"
stamp() { echo "[$(date -u +%T)] $*"; }

stamp "demos"
# One process per shard of the tasks, each with its own resume loop. Until session 6 every
# process segfaulted once per task (the pip libtorch.so's exported std::filesystem::remove_all,
# now replaced by RemoveTree); the resume loop stays as a safety net: `foresight demos`
# resumes from its per-attempt files, so a crash costs one attempt.
demo_end=$(( $(date +%s) + $(awk "BEGIN { print int(${FS_DEMO_MIN:-7} * 60) }") ))
# FS_DART_PER_TASK (default 0: none) more demos a task with DART-style noise on the executed
# actions (FS_DART_NOISE, default 0.2 action units, held 10 steps; `foresight demos
# --action-noise`) from training init states FS_DART_FIRST_INIT (default 500) on, into their own
# directory, which every training stage then reads beside the clean demos. FS_DART_HOLD (default
# 10) steps a draw is held; FS_DART_BURST_GAP > 0 (default 0) makes it perturb-and-recover
# bursts of FS_DART_HOLD steps about that many steps apart (`--noise-burst-gap`);
# FS_DART_TASK_STRIDE S (default 1) gives noisy demos only to tasks whose index in the full
# task list is a multiple of S, so that the others are a control trained in the same round.
DATA_DART=/tmp/fsdata_dart
demo_set() {  # demo_set I N PER_TASK OUT EXTRA-WORDS...
  local i="$1" n="$2" per="$3" out="$4"
  shift 4
  while [ $(( demo_end - $(date +%s) )) -gt 10 ]; do
    timeout --signal=INT $(( demo_end - $(date +%s) )) \
      "$FS" demos --jobs 1 --shard "$i/$n" --per-task "$per" --out "$out" \
      --give-up-after 8 "$@" >>"$STATE/demos.$i.txt" 2>&1
    rc=$?
    [ "$rc" -lt 128 ] && break  # done (0), gave up on some tasks (1), or out of time (124)
    stamp "demos shard $i/$n exited with $rc; resuming" >>"$STATE/demos.$i.txt"
  done
}
demo_shard() {  # demo_shard I N
  demo_set "$1" "$2" "${FS_DEMO_PER_TASK:-50}" "$DATA"
  local stride="${FS_DART_TASK_STRIDE:-1}"
  [ "${FS_DART_PER_TASK:-0}" -gt 0 ] && (
    demo_set "$(( stride * $1 ))" "$(( stride * $2 ))" "$FS_DART_PER_TASK" "$DATA_DART" \
      --action-noise "${FS_DART_NOISE:-0.2}" --first-init "${FS_DART_FIRST_INIT:-500}" \
      --noise-hold "${FS_DART_HOLD:-10}" --noise-burst-gap "${FS_DART_BURST_GAP:-0}")
}
for i in $(seq 0 $(( ${FS_DEMO_PROCS:-14} - 1 ))); do demo_shard "$i" "${FS_DEMO_PROCS:-14}" & done
wait
cat "$STATE"/demos.*.txt >"$STATE/demos.txt"
grep -h "exited with\|fatal signal" "$STATE"/demos.*.txt | head -20
tail -c 2000 "$STATE/demos.txt" | tr '\r' '\n' | tail -15
find "$DATA" -name '*_demo.hdf5' | sort | sed "s|^$DATA/||" >"$STATE/demo_files.txt"
echo "demo files: $(wc -l <"$STATE/demo_files.txt")"
du -sh "$DATA"
DATA_PATHS="$DATA"
if [ "${FS_DART_PER_TASK:-0}" -gt 0 ]; then
  find "$DATA_DART" -name '*_demo.hdf5' | sort | sed "s|^$DATA_DART/|dart/|" >>"$STATE/demo_files.txt"
  echo "DART demo files: $(grep -c '^dart/' "$STATE/demo_files.txt")"
  du -sh "$DATA_DART"
  DATA_PATHS="$DATA,$DATA_DART"
fi
touch "$STATE/demos.done"

train() {  # train RUN MINUTES CLI-WORDS...
  local run="$1" min="$2"
  shift 2
  stamp "train $run ($min min)"
  "$FS" train "$@" --max-minutes "$min" --export-on-stop --no-progress \
    --out "$RUNS/$run" --set "data.paths=[$DATA_PATHS]" >"$STATE/$run.log" 2>&1
  tail -5 "$STATE/$run.log"
  [ -f "$RUNS/$run/checkpoint/model.safetensors" ] && touch "$STATE/$run.done"
}

# FS_BC_INIT (a checkpoint directory in the carried tree, e.g. checkpoints/base_small) warm-starts
# BC from an earlier session's export: device sessions are short, so training continues across
# them (its normalisation statistics are kept, trainer.cc); FS_VLASH_INIT does the same for
# VLASH. FS_BC_STEPS sets both runs' step count, so that the cosine schedule decays within
# FS_BC_MIN instead of being cut at a high learning rate (~16 steps/s each on an H100).
# FS_BC_FIT=1 passes --fit-schedule: the run times its warm-up and cuts FS_BC_STEPS (then a
# ceiling) to what ends inside FS_BC_MIN, for a machine whose speed is not known in advance.
# FS_BC_BATCH sets both runs' batch size; FS_NO_VLASH=1 trains BC alone, with all 14 workers.
# FS_VLASH_ONLY=1 trains VLASH alone (14 workers) and stops: VLASH catching up with a base that
# was trained on its own, on the same recipe (FS_BC_STEPS, FS_BC_BATCH; leave FS_BC_FIT off and
# give the base's fitted step count, so both see the same samples).
# FS_BC_SET: more KEY=VALUE overrides for both runs, space-separated (e.g. "optim.lr=6e-4
# prefetch_batches=8" for batch 1024, whose float batches are 400 MB each).
bc_args=(${FS_BC_STEPS:+--set "steps=$FS_BC_STEPS"} ${FS_BC_BATCH:+--set "batch_size=$FS_BC_BATCH"})
for kv in ${FS_BC_SET:-}; do bc_args+=(--set "$kv"); done
[ "${FS_BC_FIT:-0}" = 1 ] && bc_args+=(--fit-schedule)
# FS_BC_FLAT=true|false sets both runs' optim.flat; auto takes pipeline.sh's bench verdict
# (FS_TRAIN_BENCH=1), false without one.
flat="${FS_BC_FLAT:-}"
[ "$flat" = auto ] && flat=$(cat "$STATE/optim_flat" 2>/dev/null || echo false)
[ -n "$flat" ] && bc_args+=(--set "optim.flat=$flat")
workers=7
[ "${FS_NO_VLASH:-0}" = 1 ] || [ "${FS_VLASH_ONLY:-0}" = 1 ] && workers=14
if [ "${FS_VLASH_ONLY:-0}" = 1 ]; then
  train vlash_small "${FS_BC_MIN:-7}" vlash --config configs/train/vlash_small.yaml \
    --set workers=$workers ${FS_VLASH_INIT:+--set "init_from=$FS_VLASH_INIT"} "${bc_args[@]}"
  stamp "all done (FS_VLASH_ONLY)"
  touch "$STATE/all.done"
  exit 0
fi
if [ -z "${FS_BASE:-}" ]; then
  train bc_small "${FS_BC_MIN:-7}" bc --config configs/train/bc_small.yaml --set workers=$workers \
    ${FS_BC_INIT:+--set "init_from=$FS_BC_INIT"} "${bc_args[@]}" &
  if [ "${FS_NO_VLASH:-0}" != 1 ]; then
    train vlash_small "${FS_BC_MIN:-7}" vlash --config configs/train/vlash_small.yaml \
      --set workers=$workers ${FS_VLASH_INIT:+--set "init_from=$FS_VLASH_INIT"} "${bc_args[@]}" &
  fi
  wait
fi
BASE="${FS_BASE:-$RUNS/bc_small/checkpoint}"

# The base model's sync success over every task (configs/sweeps/base_sync.yaml) on the CPU
# cores, beside the correction stages on the GPU. Cut by FS_SYNC_S, it keeps the finished
# episodes (the sweep log is append-only); `foresight report` tabulates them.
sync_eval() {  # one process per shard, as the demos (threads rendering in one process crash)
  stamp "sync eval (${FS_SYNC_INITS:-10} inits per task)"
  local n="${FS_SYNC_JOBS:-12}"
  for i in $(seq 0 $((n - 1))); do
    timeout "${FS_SYNC_S:-420}" "$FS" eval --config configs/sweeps/base_sync.yaml \
      --set "init_states=${FS_SYNC_INITS:-10}" --jobs 1 --shard "$i/$n" --no-report \
      --set "policy={name: pi05, config: {checkpoint: $BASE}}" \
      --out "$STATE/base_sync" >"$STATE/sync.$i.log" 2>&1 &
  done
  wait
  "$FS" eval merge "$STATE/base_sync" >"$STATE/sync.log" 2>&1
  "$FS" report "$STATE/base_sync" >>"$STATE/sync.log" 2>&1
  tail -c 3000 "$STATE/sync.log" | tr '\r' '\n' | tail -12
  cat "$STATE"/sync.*.log >>"$STATE/sync.log"
  cp "$STATE/sync.log" "$STATE/base_sync/"
  tar -cf "$STATE/base_sync.tar" -C "$STATE" base_sync && touch "$STATE/sync.done"
}
# FS_BC_ONLY=1: a candidate base (and VLASH) with its sync eval, no correction stages: a
# base trained on is worth the correction stages' retraining only when its sync success moves.
if [ "${FS_BC_ONLY:-0}" = 1 ]; then
  [ "${FS_SYNC_INITS:-10}" -gt 0 ] && [ -f "$STATE/bc_small.done" ] && sync_eval
  stamp "all done (FS_BC_ONLY)"
  touch "$STATE/all.done"
  exit 0
fi
# The sync eval waits for stage 1 to log its first steps: stage 1 first decodes every demo
# (2-3 minutes for 1,680 demos, 1.9 GB), and on 2026-12-23 the eval's 12 processes beside
# that loading left stage 1 1,207 steps of its 5 minutes.
if [ "${FS_SYNC_INITS:-10}" -gt 0 ] && [ -f "$STATE/bc_small.done" ]; then
  (
    for _ in $(seq 60); do  # the first data row (the header comes first)
      [ "$(wc -l <"$RUNS/correction1_small/log.csv" 2>/dev/null || echo 0)" -ge 2 ] && break
      sleep 5
    done
    sync_eval
  ) &
fi
train correction1_small "${FS_C1_MIN:-3}" correction --stage 1 \
  --config configs/train/correction_stage1.yaml --set "init_from=${FS_C1_INIT:-$BASE}" \
  --set "export_base=$BASE" ${FS_C1_STEPS:+--set "steps=$FS_C1_STEPS"}
train correction2_small "${FS_C2_MIN:-3}" correction --stage 2 \
  --config configs/train/correction_stage2.yaml \
  --set "init_from=$RUNS/correction1_small/checkpoint" \
  --set "export_base=$BASE"
stamp "eval-correction"
[ "${FS_EVAL_S:-120}" -gt 0 ] && timeout "${FS_EVAL_S:-120}" "$FS" train eval-correction --config configs/train/correction_stage2.yaml \
  --set "data.paths=[$DATA]" --checkpoint "$RUNS/correction2_small/checkpoint" \
  --out "$STATE/correction_eval.md" 2>&1 | tail -20
wait  # the sync eval
stamp "all done"
touch "$STATE/all.done"
