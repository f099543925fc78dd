#!/usr/bin/env bash
# The main job with its embedded default: installs dependencies, builds, runs `foresight`.
# Extra arguments are passed to the foresight binary.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/install_deps.sh"
"$ROOT/scripts/build.sh" "$ROOT/build" >/dev/null
source "$ROOT/scripts/env.sh"
exec "$ROOT/build/app/foresight" "$@"
