#!/usr/bin/env bash
# Configures and builds foldkit (Release) into build/ (or $FOLDKIT_BUILD_DIR).
# FOLDKIT_WERROR=ON (CI: .ci/run) makes compiler warnings errors; unset, the option keeps the
# build directory's setting (OFF in a new one).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${FOLDKIT_BUILD_DIR:-build}"
WERROR=()
if [[ -n "${FOLDKIT_WERROR:-}" ]]; then WERROR=(-DFOLDKIT_WERROR="$FOLDKIT_WERROR"); fi
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release "${WERROR[@]}" "$@"
cmake --build "$BUILD_DIR" -j"$(nproc)"
