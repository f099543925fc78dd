#!/usr/bin/env bash
# One device call: continue correction stage 1 of checkpoints/foresight_small on the GPU machine
# with extra training options, keeping its stage-2 module as it is. The default options give
# the expert the delta table (correction.delta_tokens) and keep the reducer frozen
# (correction.train_reducer=false), so the shipped correction module's targets do not move.
# Steps: build (once per machine), FS_DEMO_PER_TASK demos of every task in 14 shard processes
# for at most FS_DEMO_S seconds, stage 1 for at most FS_C1_MIN minutes (exported on stop), and
# the export into $OUT/stage1/ (model.safetensors, a delta on checkpoints/base_small;
# correction.safetensors; meta.tar: configs, norm stats, log.csv, train.log, demo list). Back here: copy them into checkpoints/foresight_small, write
# "../base_small" into its base.txt, keep its demo_files_stage1.txt history in the README.
# Defaults: FS_DEMO_PER_TASK 20, FS_DEMO_S 170, FS_C1_MIN 4.5, FS_C1_STEPS 3700,
# FS_C1_SET "correction.delta_tokens=true correction.train_reducer=false".
set -uo pipefail
cd "$(dirname "$0")/../.."
T0=$(date +%s)
OUT="${OUT:-/tmp/out}"
STATE=/tmp/fsc1
DATA=/tmp/fsdata
FS=build-gpu/app/foresight
mkdir -p "$STATE" "$DATA" "$OUT/stage1"
source scripts/gpu/env.sh
stamp() { echo "[$(date -u +%T)] $*"; }

nvidia-smi --query-gpu=name,memory.total --format=csv,noheader
echo "cores: $(nproc)  git: $(git rev-parse --short HEAD 2>/dev/null || echo '?')"
if [ ! -x "$FS" ]; then
  FS_BUILD_LOGS="$STATE" fs_build_gpu foresight || exit 1
  stamp "build: $(( $(date +%s) - T0 )) s"
fi

if [ ! -f "$STATE/demos.done" ]; then
  n=14
  for i in $(seq 0 $((n - 1))); do
    timeout --signal=INT "${FS_DEMO_S:-170}" "$FS" demos --jobs 1 --shard "$i/$n" \
      --per-task "${FS_DEMO_PER_TASK:-20}" --out "$DATA" --give-up-after 8 \
      >"$STATE/demos.$i.txt" 2>&1 &
  done
  wait
  find "$DATA" -name '*_demo.hdf5' | sort | sed "s|^$DATA/||" >"$STATE/demo_files.txt"
  stamp "demos: $(wc -l <"$STATE/demo_files.txt") files, $(du -sh "$DATA" | cut -f1)"
  touch "$STATE/demos.done"
fi

sets=()
for s in ${FS_C1_SET:-correction.delta_tokens=true correction.train_reducer=false}; do
  sets+=(--set "$s")
done
stamp "stage 1 (${FS_C1_MIN:-4.5} min): ${sets[*]}"
"$FS" train correction --stage 1 --config configs/train/correction_stage1.yaml \
  --set init_from=checkpoints/foresight_small --set export_base=checkpoints/base_small \
  --set "steps=${FS_C1_STEPS:-3700}" --set "data.paths=[$DATA]" "${sets[@]}" \
  --max-minutes "${FS_C1_MIN:-4.5}" --export-on-stop --no-progress --out "$STATE/c1" \
  >"$STATE/c1.log" 2>&1
tail -6 "$STATE/c1.log"
ck="$STATE/c1/checkpoint"
[ -f "$ck/model.safetensors" ] || { echo "no export"; exit 1; }
# Few files come back per call: the weights, and everything else in one tar.
cp "$ck"/*.safetensors "$OUT/stage1/"
cp "$STATE/c1.log" "$STATE/c1/train.log"
tar -cf "$OUT/stage1/meta.tar" -C "$ck" $(cd "$ck" && ls | grep -v safetensors) \
  -C "$STATE/c1" log.csv train.log -C "$STATE" demo_files.txt
ls -la "$OUT/stage1"
stamp "done in $(( $(date +%s) - T0 )) s"
