#!/usr/bin/env bash
# Runs every test: installs dependencies, builds, runs CTest.
# FORESIGHT_BUILD_DIR and FORESIGHT_CMAKE_ARGS select another build (CI uses them for ASan).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${FORESIGHT_BUILD_DIR:-$ROOT/build}"
"$ROOT/scripts/install_deps.sh"
# shellcheck disable=SC2086
"$ROOT/scripts/build.sh" "$BUILD_DIR" ${FORESIGHT_CMAKE_ARGS:-}
source "$ROOT/scripts/env.sh"
cd "$BUILD_DIR"
ctest --output-on-failure -j "${FORESIGHT_TEST_JOBS:-$(nproc)}" ${FORESIGHT_CTEST_ARGS:-}
