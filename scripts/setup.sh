#!/usr/bin/env bash
# One command on a fresh Debian 12 machine (as root): install the dependencies, build, and run
# the main job — the human-organs lesson kit — into out/organs-kit/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
./build/src/foldkit kit templates/kits/human-organs.toml -o out/organs-kit --jobs "$(nproc)"
echo "Done: open out/organs-kit/ (kit PDF, SVGs, plotter jobs, nets, report.json)."
