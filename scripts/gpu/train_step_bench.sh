#!/usr/bin/env bash
# GPU machine (device tool), from the repository root with .gpu-debs carried (checkpoints/ is
# not read: move it aside if the carry is over 64 MiB):
#   builds bench/micro/train_step_bench against pip torch and runs it: training samples/s of
#   configs/train/bc_small.yaml by batch (256, then 64) and optimizer (optim.flat false / true),
#   bf16 autocast, 14 loader workers, synthetic demos, then the optimizer step alone
#   (fs_train_step_bench in scripts/gpu/env.sh; FS_BENCH_FILTER narrows it).
# Writes into $OUT: train_step_bench.txt (the table as it runs, so a call cut short keeps what
# finished) and train_step_bench.json (Google Benchmark's, at the end), build logs on failure.
set -uo pipefail
cd "$(dirname "$0")/../.."
OUT="${OUT:-out/gpu}"
mkdir -p "$OUT"
source scripts/gpu/env.sh
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader | tee "$OUT/gpu.txt"
t0=$(date +%s)
FS_BUILD_LOGS="$OUT" fs_build_gpu -DFORESIGHT_BUILD_TESTS=OFF train_step_bench || exit 1
echo "build: $(( $(date +%s) - t0 )) s" | tee -a "$OUT/gpu.txt"
rm -f "$OUT/cmake.log" "$OUT/build.log"
fs_train_step_bench "$OUT"
