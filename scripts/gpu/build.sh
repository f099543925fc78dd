#!/usr/bin/env bash
# fs_build_gpu (scripts/gpu/env.sh) as a command, for callers that run it under `timeout`
# (step.sh): bash scripts/gpu/build.sh [-B DIR] [-k] [-DVAR=VALUE]... TARGET...
set -uo pipefail
cd "$(dirname "$0")/../.."
source scripts/gpu/env.sh
fs_build_gpu "$@"
