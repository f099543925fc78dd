#!/usr/bin/env bash
# Device tool, from the repository root with .gpu-debs carried: builds foresight and runs
# `foresight demos` (PROBE_JOBS, default 1 thread; resumed after every crash) for PROBE_S
# seconds, to catch the segfault that only this machine shows (session 6: about one per task,
# at pc 0, threads or not). The binary's crash report (core/crash_report.h) prints the pc, the
# loaded-object addresses above sp (the caller of a null function pointer first) and the stack
# into $OUT/demos.txt; $OUT/stacks.txt collects them.
set -uo pipefail
T0=$(date +%s)
PROBE_S=${PROBE_S:-120}
OUT="${OUT:-/tmp/out}"
mkdir -p "$OUT"
source scripts/gpu/env.sh
echo "cores: $(nproc)  gdb: $(command -v gdb || echo none)"
fs_build_gpu -DFORESIGHT_BUILD_TESTS=OFF -DFORESIGHT_BUILD_BENCH=OFF foresight || exit 1
echo "build: $(( $(date +%s) - T0 )) s"
end=$(( $(date +%s) + PROBE_S ))
crashes=0
while [ $(( end - $(date +%s) )) -gt 5 ]; do
  timeout --signal=INT $(( end - $(date +%s) )) build-gpu/app/foresight demos --jobs "${PROBE_JOBS:-1}" \
    --per-task "${PROBE_PER_TASK:-3}" --out /tmp/probe_data --give-up-after 8 >>"$OUT/demos.txt" 2>&1
  rc=$?
  [ "$rc" -lt 128 ] && break
  crashes=$((crashes + 1))
  echo "[$(date -u +%T)] demos exited with $rc; resuming"
done
echo "crashes: $crashes; task files: $(find /tmp/probe_data -name '*_demo.hdf5' | wc -l)"
tr '\r' '\n' <"$OUT/demos.txt" | awk '/fatal signal/,/end of stack/' >"$OUT/stacks.txt"
head -c 6000 "$OUT/stacks.txt"
tr '\r' '\n' <"$OUT/demos.txt" | tail -5
