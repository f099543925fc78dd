#!/usr/bin/env bash
# The full sweep (configs/sweeps/full.yaml, 38,400 episodes) on the GPU machine, a piece per
# device call and across sessions: about 4 h of device time at the probe's 9,000 episodes/h,
# against 30 minutes of device time a session.
#
# Its records are CUDA bf16 at batch 8, so they live apart from the CPU run's results/full.
# Carried: the tree with all three checkpoints/ and results/full_gpu/ (the records so far, committed
# as gzipped shard logs), and .gpu-debs made with `FS_GPU_GL=egl scripts/gpu/fetch_debs.sh`
# (9 MB: EGL rendering, no OSMesa) so that everything fits the 64 MiB carry.
# Each call: builds foresight once per machine, seeds /tmp/full_gpu with the carried records, runs
# FS_PROCS shard processes (`foresight eval --shard i/N`, batch FS_BATCH on CUDA in FS_DTYPE)
# for FS_SWEEP_S seconds, and returns every shard log that grew, gzipped, with the run's
# config.resolved.yaml and policy_fingerprints.yaml, in $OUT/full_records.tar. Back here:
#   tar -xf $FILES_AT/full_records.tar -C results/full_gpu && git add results/full_gpu && git commit
# A run resumes from whatever it finds (episode logs are append-only; a group of batched points
# cut short runs again whole but appends only its missing records), so a call may die at any
# moment without losing more than its unfinished batch groups. When the sweep is complete:
#   scripts/gpu/full_sweep.sh --report   (here, on the CPU: unzip, merge, report)
# Defaults: FS_SWEEP_S 480, FS_PROCS 12, FS_BATCH 8, FS_DTYPE bf16.
set -uo pipefail
cd "$(dirname "$0")/../.."
REC=results/full_gpu
RUN=/tmp/full_gpu
OUT="${OUT:-/tmp/out}"

unpack() {  # the committed records into $RUN
  mkdir -p "$RUN"
  for f in "$REC"/episodes*.jsonl.gz; do
    [ -f "$f" ] || continue
    gunzip -c "$f" >"$RUN/$(basename "$f" .gz)"
  done
  for f in config.resolved.yaml policy_fingerprints.yaml; do
    [ -f "$REC/$f" ] && cp "$REC/$f" "$RUN/"
  done
}

if [ "${1:-}" = --report ]; then
  source scripts/env.sh
  rm -rf "$RUN" && unpack
  build/app/foresight eval merge "$RUN" && build/app/foresight report "$RUN" || exit 1
  cp -r "$RUN"/report.md "$RUN"/table1.* "$RUN"/per_task.csv "$RUN"/metrics.csv "$RUN"/plots "$REC/"
  exit 0
fi

source scripts/gpu/env.sh
T0=$(date +%s)
nvidia-smi --query-gpu=name,memory.total --format=csv,noheader
echo "render backend: ${FORESIGHT_GL:-osmesa}; git $(git rev-parse --short HEAD 2>/dev/null)"
for c in base_small vlash_small foresight_small; do
  [ -f "checkpoints/$c/model.safetensors" ] || { echo "checkpoints/$c is not in the tree"; exit 1; }
done
if [ ! -x build-gpu/app/foresight ]; then
  fs_build_gpu foresight || exit 1
  echo "build: $(( $(date +%s) - T0 )) s"
fi
[ -d "$RUN" ] || unpack
before=$(cat "$RUN"/episodes*.jsonl 2>/dev/null | wc -l)

n=${FS_PROCS:-12}
dev="device: cuda, dtype: ${FS_DTYPE:-bf16}"
pol() { echo "{name: pi05, config: {checkpoint: checkpoints/$1, $dev}}"; }
sets=(--set "policy=$(pol base_small)" --set "batch=${FS_BATCH:-8}"
      --set "method_policies={vlash: $(pol vlash_small), foresight: $(pol foresight_small), foresight_sched: $(pol foresight_small)}")
t=$(date +%s)
for i in $(seq 0 $((n - 1))); do
  timeout --signal=INT "${FS_SWEEP_S:-480}" build-gpu/app/foresight eval \
    --config configs/sweeps/full.yaml --jobs 1 --shard "$i/$n" --no-report --out "$RUN" \
    "${sets[@]}" >"/tmp/full.$i.log" 2>&1 &
done
wait
after=$(cat "$RUN"/episodes*.jsonl 2>/dev/null | wc -l)
wall=$(( $(date +%s) - t ))
echo "this call: $((after - before)) episodes in $wall s; $after of 38,400 recorded"
grep -h "Error\|error:" /tmp/full.*.log | sort | uniq -c | head -5
tail -c 300 /tmp/full.0.log | tr '\r' '\n' | tail -2

# At most 8 files come back from a call: one tar of the shard logs that grew (gzipped), with
# the run's config.resolved.yaml and policy_fingerprints.yaml.
mkdir -p /tmp/full_send "$OUT"
rm -f /tmp/full_send/*
for f in "$RUN"/episodes*.jsonl; do
  name="$(basename "$f").gz"
  # unchanged since it was carried: no need to send it back
  [ -f "$REC/$name" ] && cmp -s <(gunzip -c "$REC/$name") "$f" && continue
  gzip -c "$f" >"/tmp/full_send/$name"
done
cp "$RUN"/config.resolved.yaml "$RUN"/policy_fingerprints.yaml /tmp/full_send/ 2>/dev/null
tar -cf "$OUT/full_records.tar" -C /tmp/full_send .
ls -la /tmp/full_send "$OUT"
