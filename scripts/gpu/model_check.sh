#!/usr/bin/env bash
# GPU machine (device tool), from the repository root with .gpu-debs carried:
#   builds foresight + the model tests against pip torch, runs the CUDA device tests, the
#   HF-transformers parity check on CUDA, and times the full and small pi0.5 on CUDA in bf16.
# Writes into $OUT: log.txt (everything), gpu_model.md (timings + summary), parity.md,
# tests.txt (gtest output).
# Never stops at the first failure; prints a summary table at the end. Budget: < 8 minutes.
set -u
OUT="${OUT:-out/gpu}"
mkdir -p "$OUT"
LOG="$OUT/log.txt"
MD="$OUT/gpu_model.md"
: >"$LOG"
exec > >(tee -a "$LOG") 2>&1
T_START=$(date +%s)
BUDGET_S=${BUDGET_S:-450}  # whole script; each step's timeout is cut to what is left
declare -a SUMMARY=()

source scripts/gpu/step.sh

source scripts/gpu/env.sh
echo "date: $(date -u +%FT%TZ)  git: $(git rev-parse --short HEAD 2>/dev/null || echo '?')"
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
python3 -c 'import torch,transformers;print("torch",torch.__version__,"cuda",torch.version.cuda,"avail",torch.cuda.is_available(),"transformers",transformers.__version__)'
GPU_NAME="$(nvidia-smi --query-gpu=name --format=csv,noheader | head -1)"

# --- build ------------------------------------------------------------------------------------
# -k: a target that fails to compile does not stop the others.
step build 420 bash scripts/gpu/build.sh -k foresight policy_device_test policy_model_test
FS=build-gpu/app/foresight
[ -x "$FS" ] || FS="$(find build-gpu -type f -name foresight -perm -u+x | head -1)"
echo "foresight binary: ${FS:-none}"

# --- tests ------------------------------------------------------------------------------------
TEST_BIN="$(find build-gpu -type f -name policy_device_test -perm -u+x | head -1)"
if [ -n "$TEST_BIN" ]; then
  step test:device 120 "$TEST_BIN" --gtest_color=no >"$OUT/tests.txt" 2>&1
  cat "$OUT/tests.txt"
  # A torch build whose CUDA library was not linked in would silently skip every CUDA case.
  if grep -q "CUDA not available" "$OUT/tests.txt"; then
    SUMMARY+=("| test:device CUDA cases       | SKIPPED(!)   |     -s |")
  fi
else
  SUMMARY+=("| test:device                  | NOT BUILT    |     -s |")
fi
# --- timings ----------------------------------------------------------------------------------
{
  echo "# pi0.5 forward on $GPU_NAME (random weights, batch 1)"
  echo
  echo "- date: $(date -u +%FT%TZ), git $(git rev-parse --short HEAD 2>/dev/null || echo '?')"
  echo "- $(python3 -c 'import torch;print("torch", torch.__version__, "CUDA", torch.version.cuda)' 2>&1)"
  echo "- wall-clock times with torch::cuda::synchronize() at region boundaries; median after warm-up"
  echo "- peak memory: nvidia-smi memory.used sampled every 100 ms (whole GPU, incl. CUDA context)"
} >"$MD"
forward() {  # forward CONFIG DTYPE TIMEOUT
  local cfg="$1" dtype="$2" limit="$3" name tmp mem pid
  name="forward:$(basename "$cfg" .yaml):$dtype"
  tmp="$(mktemp)"
  mem="$(mktemp)"
  nvidia-smi --query-gpu=memory.used --format=csv,noheader,nounits -lms 100 >"$mem" 2>/dev/null &
  pid=$!
  # Into a file, not a pipe: step must run in this shell to record its summary row.
  step "$name" "$limit" "$FS" model forward --config "$cfg" --device cuda --dtype "$dtype" \
    --repeats 20 >"$tmp" 2>&1
  cat "$tmp"
  kill "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  {
    echo
    echo "## \`foresight model forward --config $cfg --device cuda --dtype $dtype --repeats 20\`"
    echo
    echo '```'
    grep -v '^===' "$tmp"
    echo '```'
    echo "peak GPU memory used: $(sort -n "$mem" | tail -1) MiB"
  } >>"$MD"
  rm -f "$tmp" "$mem"
}
if [ -x "${FS:-}" ]; then
  forward configs/model/pi05.yaml bf16 240
else
  SUMMARY+=("| forward                      | NO BINARY    |     -s |")
fi

# --- parity vs Hugging Face transformers --------------------------------------------------------
PARITY_DUMP=/tmp/fs_parity/parity_dump.safetensors  # ~25 MB: kept out of $OUT
if [ -x "${FS:-}" ]; then
  step dump-parity 120 "$FS" model dump-parity --out "$PARITY_DUMP"
fi
if [ -f "$PARITY_DUMP" ]; then
  step parity:cuda 180 python3 policy/parity/parity.py --dump "$PARITY_DUMP" \
    --out "$OUT/parity.md" --device cuda
  rm -f "$PARITY_DUMP"
else
  SUMMARY+=("| parity:cuda                  | NO DUMP      |     -s |")
fi

if [ -x "${FS:-}" ]; then
  forward configs/model/small.yaml bf16 90
  forward configs/model/small.yaml fp32 90
fi


# Last, as it matters least: the CPU model tests against torch 2.x (SDPA path on the CPU).
MODEL_TEST_BIN="$(find build-gpu -type f -name policy_model_test -perm -u+x | head -1)"
if [ -n "$MODEL_TEST_BIN" ]; then
  step test:model_cpu 150 "$MODEL_TEST_BIN" --gtest_color=no --gtest_brief=1 >"$OUT/tmp_model.txt" 2>&1
  cat "$OUT/tmp_model.txt" | tee -a "$OUT/tests.txt"
  rm -f "$OUT/tmp_model.txt"
else
  SUMMARY+=("| test:model_cpu               | NOT BUILT    |     -s |")
fi

# --- summary ----------------------------------------------------------------------------------
{
  echo
  echo "## Summary ($(($(date +%s) - T_START)) s total)"
  echo
  echo "| step                         | status       | time   |"
  echo "|------------------------------|--------------|--------|"
  printf '%s\n' "${SUMMARY[@]}"
} | tee -a "$MD"
grep -E "rel\. error|^Result|PASS|FAIL" "$OUT/parity.md" 2>/dev/null | tail -4
grep -E "vs cpu|\[  (PASSED|FAILED|SKIPPED) " "$LOG" | head -20
sleep 1  # let tee flush log.txt
exit 0
