#!/usr/bin/env bash
# Run here: turns what scripts/gpu/pipeline.sh returned (<dir>/train/<run>.{model,correction}
# .safetensors and <run>.meta.tar) into the shipped checkpoints/ layout:
#   bc_small -> checkpoints/base_small, vlash_small -> checkpoints/vlash_small,
#   correction2_small -> checkpoints/foresight_small (a delta on base_small: base.txt rewritten
#   to ../base_small; the delta pins its base's hash, so both must come from the same run).
# A run missing from <dir> leaves its checkpoint as it is. Usage: adopt_trained.sh <dir>...
set -euo pipefail
cd "$(dirname "$0")/../.."
# The last of the given directories whose train/ holds FILE (files may come back over several
# device calls, each in its own directory).
returned() {  # returned FILE DIR...
  local file="$1" found="" d
  for d in "${@:2}"; do [ -f "$d/train/$file" ] && found="$d/train/$file"; done
  echo "$found"
}
adopt() {  # adopt RUN NAME DIR...
  local run="$1" name="$2" model meta correction tmp f
  model=$(returned "$run.model.safetensors" "${@:3}")
  [ -n "$model" ] || { echo "adopt: $run not returned; checkpoints/$name unchanged"; return 0; }
  meta=$(returned "$run.meta.tar" "${@:3}")
  [ -n "$meta" ] || { echo "adopt: $run.meta.tar missing (configs, norm stats)"; exit 1; }
  correction=$(returned "$run.correction.safetensors" "${@:3}")
  # Staged beside checkpoints/ and swapped in whole: a missing file leaves the old one intact.
  tmp=$(mktemp -d checkpoints/.adopt.XXXXXX)
  trap "rm -rf '$tmp'" EXIT
  mkdir "$tmp/meta" "$tmp/ck"
  tar -xf "$meta" -C "$tmp/meta"
  cp "$model" "$tmp/ck/model.safetensors"
  [ -z "$correction" ] || cp "$correction" "$tmp/ck/correction.safetensors"
  for f in model_config.yaml norm_stats.json train_config.yaml log.csv; do
    [ -f "$tmp/meta/$f" ] || { echo "adopt: $meta holds no $f; checkpoints/$name unchanged"; exit 1; }
    cp "$tmp/meta/$f" "$tmp/ck/"
  done
  [ ! -f "$tmp/meta/base.txt" ] || echo "../base_small" >"$tmp/ck/base.txt"
  [ ! -f "$tmp/meta/demo_files.txt" ] || cp "$tmp/meta/demo_files.txt" "$tmp/ck/"
  rm -rf "checkpoints/$name" && mv "$tmp/ck" "checkpoints/$name"
  [ ! -f "$tmp/meta/loss.png" ] || cp "$tmp/meta/loss.png" "results/train/${name}_loss.png"
  rm -rf "$tmp"
  trap - EXIT
  echo "adopt: $run -> checkpoints/$name ($(du -sh "checkpoints/$name" | cut -f1))"
}
adopt bc_small base_small "$@"
adopt vlash_small vlash_small "$@"
adopt correction2_small foresight_small "$@"
