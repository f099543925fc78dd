#!/usr/bin/env bash
# GPU machine (device tool), from the repository root with .gpu-debs carried:
#   builds foresight with the CUDA engine paths (-DFORESIGHT_WITH_CUDA=ON) against pip torch,
#   runs the engine equivalence tests (CUDA cases included), the Python eager peer baseline and
#   `foresight bench latency` on the full pi0.5 (2 cameras at 224^2, prompt padded to 48, 10 steps,
#   bf16), and the Google Benchmark engine target.
# Writes into $OUT (7 files): log.txt (everything), summary.md (step table), tests.txt (gtest),
# python_eager.json (peer row), latency_pi05.md (the ablation table), device_profile.yaml
# (configs/devices format, from the bench output), gbench.txt (Google Benchmark, small config).
# Never stops at the first failure. Budget: < 8 minutes (BUDGET_S, default 450 s).
set -u
OUT="${OUT:-out/gpu}"
mkdir -p "$OUT"
LOG="$OUT/log.txt"
SUMMARY_MD="$OUT/summary.md"
: >"$LOG"
exec > >(tee -a "$LOG") 2>&1
T_START=$(date +%s)
BUDGET_S=${BUDGET_S:-450}
declare -a SUMMARY=()

source scripts/gpu/step.sh

source scripts/gpu/env.sh
echo "date: $(date -u +%FT%TZ)  git: $(git rev-parse --short HEAD 2>/dev/null || echo '?')"
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
python3 -c 'import torch;print("torch",torch.__version__,"cuda",torch.version.cuda,"avail",torch.cuda.is_available())'
GPU_NAME="$(nvidia-smi --query-gpu=name --format=csv,noheader | head -1)"

# Full pi0.5 at the latency setting of the issue.
PI05_ARGS=(--config configs/model/pi05.yaml --cameras 2 --prompt-len 48 --valid-tokens 12 --steps 10)

# --- build ------------------------------------------------------------------------------------
# -k: a target that fails to compile does not stop the others.
step build 420 bash scripts/gpu/build.sh -k -DFORESIGHT_WITH_CUDA=ON foresight policy_engine_test \
  engine_bench
FS=build-gpu/app/foresight
[ -x "$FS" ] || FS="$(find build-gpu -type f -name foresight -perm -u+x | head -1)"

# --- equivalence tests (CUDA cases must run, not skip) ----------------------------------------
TEST_BIN="$(find build-gpu -type f -name policy_engine_test -perm -u+x | head -1)"
if [ -n "$TEST_BIN" ]; then
  step test:engine 150 "$TEST_BIN" --gtest_color=no >"$OUT/tests.txt" 2>&1
  cat "$OUT/tests.txt"
  if grep -q "CUDA not available" "$OUT/tests.txt"; then
    SUMMARY+=("| test:engine CUDA cases       | SKIPPED(!)   |     -s |")
  fi
else
  SUMMARY+=("| test:engine                  | NOT BUILT    |     -s |")
fi

# --- peer baseline: Python PyTorch eager, same shapes ------------------------------------------
step python-eager 120 python3 bench/latency/pytorch_eager.py "${PI05_ARGS[@]}" --device cuda \
  --dtype bf16 --repeats 20 --warmup 3 --json "$OUT/python_eager.json"
PY_ARGS=()
[ -f "$OUT/python_eager.json" ] && PY_ARGS=(--python-json "$OUT/python_eager.json")

# --- foresight bench latency: the ablation table and the device profile -------------------------
if [ -x "${FS:-}" ]; then
  MEM="$(mktemp)"
  nvidia-smi --query-gpu=memory.used --format=csv,noheader,nounits -lms 100 >"$MEM" 2>/dev/null &
  SMI_PID=$!
  step bench:latency 240 "$FS" bench latency "${PI05_ARGS[@]}" --device cuda --dtype bf16 \
    --repeats 30 --warmup 5 "${PY_ARGS[@]}" --out "$OUT/latency_pi05.md" \
    --profile-out "$OUT/device_profile.yaml" --profile-id h100 \
    --machine-note "$GPU_NAME, device tool (one GPU, nothing else running)"
  kill "$SMI_PID" 2>/dev/null
  wait "$SMI_PID" 2>/dev/null
  if [ -f "$OUT/latency_pi05.md" ]; then
    echo "" >>"$OUT/latency_pi05.md"
    echo "nvidia-smi memory.used peak during the bench (whole GPU, incl. CUDA context): $(sort -n "$MEM" | tail -1) MiB" >>"$OUT/latency_pi05.md"
  fi
  rm -f "$MEM"
else
  SUMMARY+=("| bench:latency                | NO BINARY    |     -s |")
fi

# --- Google Benchmark target (small config; CUDA events) ---------------------------------------
GB_BIN="$(find build-gpu -type f -name engine_bench -perm -u+x | head -1)"
if [ -n "$GB_BIN" ]; then
  step gbench 90 "$GB_BIN" --benchmark_min_time=0.2 >"$OUT/gbench.txt" 2>&1
  cat "$OUT/gbench.txt"
fi

# --- summary ----------------------------------------------------------------------------------
{
  echo "# engine_bench.sh on $GPU_NAME ($(date -u +%FT%TZ), git $(git rev-parse --short HEAD 2>/dev/null || echo '?'))"
  echo
  echo "| step                         | status       | time   |"
  echo "|------------------------------|--------------|--------|"
  printf '%s\n' "${SUMMARY[@]}"
  echo
  echo "total $(($(date +%s) - T_START)) s"
} | tee "$SUMMARY_MD"
grep -E "\[  (PASSED|FAILED|SKIPPED) " "$OUT/tests.txt" 2>/dev/null | head -20
sleep 1  # let tee flush log.txt
exit 0
