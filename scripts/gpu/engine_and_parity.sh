#!/usr/bin/env bash
# One device call: build (CUDA engine on), the HF-transformers parity check (parity.md), then
# scripts/gpu/engine_bench.sh with what is left of BUDGET_S (its build is then a no-op; it writes
# 7 files, parity.md is the 8th). If the CUDA engine build broke the foresight binary, parity
# builds its own CPU-engine binary (build-gpu-plain).
set -u
OUT="${OUT:-out/gpu}"
mkdir -p "$OUT"
T0=$(date +%s)
BUDGET_S=${BUDGET_S:-470}
source scripts/gpu/env.sh
fs_build_gpu -k -DFORESIGHT_WITH_CUDA=ON foresight policy_engine_test engine_bench
echo "build: $(( $(date +%s) - T0 )) s"
FS=build-gpu/app/foresight
if [ ! -x "$FS" ]; then
  FS_BUILD_LOGS=/tmp/plain fs_build_gpu -B build-gpu-plain foresight
  FS=build-gpu-plain/app/foresight
fi
DUMP=/tmp/fs_parity/parity_dump.safetensors
timeout 60 "$FS" model dump-parity --out "$DUMP" &&
  PYTHONUNBUFFERED=1 timeout 120 python3 policy/parity/parity.py --dump "$DUMP" \
    --out "$OUT/parity.md" --device cuda >/tmp/parity.log 2>&1
grep -E "^\||Result" "$OUT/parity.md" 2>/dev/null || tail -20 /tmp/parity.log
LEFT=$(( BUDGET_S - ($(date +%s) - T0) ))
echo "parity done at $(( $(date +%s) - T0 )) s; engine bench gets ${LEFT} s"
BUDGET_S=$LEFT OUT="$OUT" bash scripts/gpu/engine_bench.sh >/dev/null 2>&1
cat "$OUT/summary.md" 2>/dev/null
grep -E "^\|" "$OUT/latency_pi05.md" 2>/dev/null | head -30
echo "engine_and_parity: $(( $(date +%s) - T0 )) s"
