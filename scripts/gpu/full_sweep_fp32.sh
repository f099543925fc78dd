#!/usr/bin/env bash
# The CPU full sweep's own configuration (configs/sweeps/full.yaml unchanged: fp32 on the CPU,
# batch 4) on the GPU machine's cores, for init-state blocks the 2-core VM is not running, so
# that its records join results/full. The GPU itself only renders (EGL); the policies run on
# the CPU exactly as on the VM, so config.resolved.yaml and policy_fingerprints.yaml are the
# committed ones (eval refuses the run directory otherwise). What differs is the machine (its
# line in run_info.jsonl), libtorch (the pip package's, not Debian's 1.13) and the renderer
# (NVIDIA's GL, not llvmpipe): no bit-equal records across machines, the same experiment.
#
# Keep the blocks disjoint from the VM's (an episode recorded on both with different outcomes
# makes merge fail): the VM runs `FS_INITS_END=4 scripts/full_sweep.sh`, this runs FS_INITS
# (default 4:20) as `--shard i/FS_PROCS` processes of one job each, for FS_SWEEP_S seconds
# (default 480; SIGINT, then the batch groups in flight finish and are recorded).
# Carried: the tree (all three checkpoints/, results/full/ with its records and any shards/) and
# .gpu-debs from `FS_GPU_GL=egl scripts/gpu/fetch_debs.sh`. Returned: $OUT/full_shards.tar,
# every shard log gzipped. Back here:
#   mkdir -p results/full/shards && tar -xf $FILES_AT/full_shards.tar -C results/full/shards
# and `scripts/full_sweep.sh --report` folds them into results/full/episodes.jsonl.gz.
set -uo pipefail
cd "$(dirname "$0")/../.."
REC=results/full
RUN=/tmp/full_fp32
OUT="${OUT:-/tmp/out}"
source scripts/gpu/env.sh
T0=$(date +%s)
echo "render backend: ${FORESIGHT_GL:-osmesa}; $(nproc) cores"
if [ ! -x build-gpu/app/foresight ]; then
  fs_build_gpu foresight || exit 1
  echo "build: $(( $(date +%s) - T0 )) s"
fi
if [ ! -d "$RUN" ]; then  # a cold machine: seed with everything recorded so far
  mkdir -p "$RUN"
  gunzip -c "$REC/episodes.jsonl.gz" >"$RUN/episodes.jsonl"
  for f in "$REC"/shards/episodes*.jsonl.gz; do
    [ -f "$f" ] && gunzip -c "$f" >"$RUN/$(basename "$f" .gz)"
  done
  cp "$REC/config.resolved.yaml" "$REC/policy_fingerprints.yaml" "$RUN/"
  # this machine's earlier invocations, so the returned run_info keeps them
  [ -f "$REC/shards/run_info.gpu.jsonl" ] && cp "$REC/shards/run_info.gpu.jsonl" "$RUN/run_info.jsonl"
fi
count() { cat "$RUN"/episodes*.jsonl | sort -u | wc -l; }
before=$(count)
n=${FS_PROCS:-$(nproc)}
t=$(date +%s)
for i in $(seq 0 $((n - 1))); do
  timeout --signal=INT --kill-after=90 "${FS_SWEEP_S:-480}" build-gpu/app/foresight eval \
    --config configs/sweeps/full.yaml --jobs 1 --shard "$i/$n" --inits "${FS_INITS:-4:20}" \
    --no-report --out "$RUN" >"/tmp/fp32.$i.log" 2>&1 &
done
wait
after=$(count)
echo "this call: $((after - before)) episodes in $(( $(date +%s) - t )) s; $after records in $RUN"
grep -h "Error\|error:" /tmp/fp32.*.log | sort | uniq -c | head -5
tail -c 300 /tmp/fp32.0.log | tr '\r' '\n' | tail -2
mkdir -p /tmp/fp32_send "$OUT"
rm -f /tmp/fp32_send/*
for f in "$RUN"/episodes.shard-*.jsonl; do
  [ -f "$f" ] && gzip -c "$f" >"/tmp/fp32_send/$(basename "$f").gz"
done
cp "$RUN"/run_info.jsonl /tmp/fp32_send/run_info.gpu.jsonl 2>/dev/null
tar -cf "$OUT/full_shards.tar" -C /tmp/fp32_send .
ls -la "$OUT"
