#!/usr/bin/env bash
# Builds (if needed) and runs the whole test suite through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
ctest --test-dir "${FOLDKIT_BUILD_DIR:-build}" --output-on-failure -j"$(nproc)" "$@"
