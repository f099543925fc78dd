#!/usr/bin/env bash
# The full sweep (configs/sweeps/full.yaml, 38,400 episodes, batch 4) on this machine's CPU,
# coarse to fine across sessions: init states 0-3 of every task, then 4-7, ..., 16-19
# (`foresight eval --inits`), so that after each block a complete table with 4, 8, ... episodes
# per task and cell exists. A block is 7,680 episodes: about 4 h on the 2-core VM (2,700
# episodes/h on Spatial's short episodes).
#
# The records live in results/full/episodes.jsonl.gz (committed); the run directory
# $FS_RUN_DIR (default /tmp/full) is unpacked from it when it has no records. Each call runs
# for FS_SWEEP_S seconds (default 7200) and is then interrupted (SIGINT: the batch groups in
# flight finish and are recorded, run_info.jsonl marks the invocation "interrupted", and the
# next call resumes after them; were it killed, a half-written last line would be dropped on
# resume and unfinished groups run again), packs the records back into results/full/ and writes the report of what is there (report.md, table1.*,
# per_task.csv, metrics.csv, plots/), that of init states 0-3 alone in block_0-3/, and the
# balanced one in balanced/ (`report --inits balanced`: per suite, its longest fully recorded
# prefix of init states, so a suite filled further than the others reports all it has).
# Then: git add results/full && git commit.
#   FS_JOBS      worker threads (default 2)
#   FS_BLOCK     init states per block (default 4; keep it a multiple of the batch size)
#   FS_INITS_START start at this init state (default 0; a multiple of FS_BLOCK)
#   FS_INITS_END stop before this init state (default 20): with scripts/gpu/full_sweep_fp32.sh
#                running the later blocks on the GPU machine's cores, the VM keeps to its own
#   results/full/shards/  shard logs that machine returned: copied into the run directory
#                first, then folded into episodes.jsonl.gz by the pack step below and removed
#   FS_RERUN_CHANGED=1  after a checkpoint was retrained in place: the first eval sets the
#                records of the methods it serves aside (run dir's superseded/) and runs them
#                again, instead of refusing the run directory
#   --report     only pack and report, run nothing
# OpenBLAS: the run takes the AVX-512 kernels where the CPU has them (1.17x on this VM's sweep,
# results/perf/harness.md), whatever OPENBLAS_CORETYPE the environment pinned; each invocation's
# kernel set is in run_info.jsonl's machine line.
set -uo pipefail
cd "$(dirname "$0")/.."
REC=results/full
RUN="${FS_RUN_DIR:-/tmp/full}"
BLOCK="${FS_BLOCK:-4}"
INITS=20  # configs/sweeps/full.yaml's init_states
unset OPENBLAS_CORETYPE
source scripts/env.sh
BIN=build/app/foresight
[ -x "$BIN" ] || { echo "$BIN is missing: run scripts/build.sh build first"; exit 1; }
mkdir -p "$REC" "$RUN"

if ! ls "$RUN"/episodes*.jsonl >/dev/null 2>&1 && [ -f "$REC/episodes.jsonl.gz" ]; then
  gunzip -c "$REC/episodes.jsonl.gz" >"$RUN/episodes.jsonl"
  cp "$REC/config.resolved.yaml" "$REC/policy_fingerprints.yaml" "$RUN/"
  [ -f "$REC/run_info.jsonl" ] && cp "$REC/run_info.jsonl" "$RUN/"
  echo "unpacked $(wc -l <"$RUN/episodes.jsonl") records into $RUN"
fi
for f in "$REC"/shards/episodes*.jsonl.gz; do  # a returned log is a superset of its last copy
  [ -f "$f" ] && gunzip -c "$f" >"$RUN/$(basename "$f" .gz)"
done
if [ -f "$REC/shards/run_info.gpu.jsonl" ]; then  # that machine's invocations, each line once
  touch "$RUN/run_info.jsonl"
  grep -vxFf "$RUN/run_info.jsonl" "$REC/shards/run_info.gpu.jsonl" >>"$RUN/run_info.jsonl"
fi

if [ "${1:-}" != --report ]; then
  deadline=$(( $(date +%s) + ${FS_SWEEP_S:-7200} ))
  for ((b = ${FS_INITS_START:-0}; b < ${FS_INITS_END:-$INITS}; b += BLOCK)); do
    left=$(( deadline - $(date +%s) ))
    [ "$left" -gt 0 ] || break
    # a finished block is skipped in seconds: every one of its points is already recorded
    rerun=()
    [ "${FS_RERUN_CHANGED:-0}" = 1 ] && rerun=(--rerun-changed)
    timeout --signal=INT "$left" "$BIN" eval --config configs/sweeps/full.yaml --out "$RUN" \
      --jobs "${FS_JOBS:-2}" --inits "$b:$((b + BLOCK))" --no-report "${rerun[@]}"
    rc=$?
    [ "$rc" -eq 124 ] && break           # out of time
    [ "$rc" -eq 0 ] || { echo "eval failed (exit $rc)"; exit "$rc"; }
  done
fi

# Pack: one file, ordered as the sweep's points, missing points counted.
"$BIN" eval merge "$RUN" || exit 1
gzip -9 -c "$RUN/episodes.jsonl" >"$REC/episodes.jsonl.gz.tmp" &&
  mv "$REC/episodes.jsonl.gz.tmp" "$REC/episodes.jsonl.gz" || exit 1
cp "$RUN/config.resolved.yaml" "$RUN/policy_fingerprints.yaml" "$REC/"
# The returned shard logs are in episodes.jsonl.gz now: drop them, so the tree the GPU machine's
# calls carry (64 MiB in all) does not hold every record twice; its next call starts new logs.
rm -f "$REC"/shards/episodes*.jsonl.gz
# run_info.jsonl: one line per invocation, an interrupted one included
[ -f "$RUN/run_info.jsonl" ] && cp "$RUN/run_info.jsonl" "$REC/"
"$BIN" report "$RUN" || exit 1
rm -rf "$REC/plots"
cp -r "$RUN"/report.md "$RUN"/table1.md "$RUN"/table1.csv "$RUN"/per_task.csv \
  "$RUN"/metrics.csv "$RUN"/plots "$REC/"
[ -f "$RUN/gaps.csv" ] && cp "$RUN/gaps.csv" "$REC/"  # when foresight_sched and a reference ran
# The first block alone (init states 0..BLOCK-1 of every task), complete before the rest: its
# suite averages weigh every task alike, unlike a table of unevenly filled later blocks.
first="block_0-$((BLOCK - 1))"
"$BIN" report "$RUN" --inits "0:$BLOCK" --out "$RUN/$first" || exit 1
rm -rf "${REC:?}/$first" && cp -r "$RUN/$first" "$REC/"
"$BIN" report "$RUN" --inits balanced --out "$RUN/balanced" || exit 1
rm -rf "${REC:?}/balanced" && cp -r "$RUN/balanced" "$REC/"
echo "results/full: $(gunzip -c "$REC/episodes.jsonl.gz" | wc -l) of 38,400 episodes"
