#!/usr/bin/env bash
# Run here: turns what scripts/gpu/pipeline.sh returned (<dir>/train/<run>.{model,correction}
# .safetensors and <run>.meta.tar) into the shipped checkpoints/ layout:
#   bc_small -> checkpoints/base_small, vlash_small -> checkpoints/vlash_small,
#   correction2_small -> checkpoints/foresight_small (a delta on base_small: base.txt rewritten
#   to ../base_small; the delta pins its base's hash, so both must come from the same run).
# A run missing from <dir> leaves its checkpoint as it is. Usage: adopt_trained.sh <dir>...
set -euo pipefail
cd "$(dirname "$0")/../.."
adopt() {  # adopt RUN NAME
  local run="$1" name="$2" src="" d
  for d in "${@:3}"; do [ -f "$d/train/$run.model.safetensors" ] && src="$d/train"; done
  [ -n "$src" ] || { echo "adopt: $run not returned; checkpoints/$name unchanged"; return 0; }
  local meta=""
  for d in "${@:3}"; do [ -f "$d/train/$run.meta.tar" ] && meta="$d/train/$run.meta.tar"; done
  [ -n "$meta" ] || { echo "adopt: $run.meta.tar missing (configs, norm stats)"; exit 1; }
  local tmp
  tmp=$(mktemp -d)
  tar -xf "$meta" -C "$tmp"
  rm -rf "checkpoints/$name" && mkdir -p "checkpoints/$name"
  cp "$src/$run.model.safetensors" "checkpoints/$name/model.safetensors"
  [ -f "$src/$run.correction.safetensors" ] &&
    cp "$src/$run.correction.safetensors" "checkpoints/$name/correction.safetensors"
  for f in model_config.yaml norm_stats.json train_config.yaml log.csv; do
    cp "$tmp/$f" "checkpoints/$name/"
  done
  [ -f "$tmp/base.txt" ] && echo "../base_small" >"checkpoints/$name/base.txt"
  [ -f "$tmp/loss.png" ] && cp "$tmp/loss.png" "results/train/${name}_loss.png"
  [ -f "$tmp/demo_files.txt" ] && cp "$tmp/demo_files.txt" "checkpoints/$name/demo_files.txt"
  rm -rf "$tmp"
  echo "adopt: $run -> checkpoints/$name ($(du -sh "checkpoints/$name" | cut -f1))"
}
adopt bc_small base_small "$@"
adopt vlash_small vlash_small "$@"
adopt correction2_small foresight_small "$@"
