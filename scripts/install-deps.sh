#!/usr/bin/env bash
# Installs every build and test dependency of foldkit from Debian 12 packages (run as root).
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends \
  cmake ninja-build ccache g++ pkg-config git ca-certificates \
  libopenmesh-dev libtinygltf-dev libdraco-dev libmeshoptimizer-dev nlohmann-json3-dev libstb-dev libcgal-dev libgmp-dev libmpfr-dev \
  libeigen3-dev libcli11-dev libtbb-dev libtomlplusplus-dev \
  libompl-dev libboost-filesystem-dev libboost-serialization-dev libboost-system-dev \
  libcairo2-dev libpng-dev libjpeg62-turbo-dev fonts-dejavu-core poppler-utils \
  libusb-1.0-0-dev umockdev libumockdev-dev \
  libbullet-dev \
  googletest libgtest-dev libgmock-dev libbenchmark-dev \
  pybind11-dev python3-dev python3-numpy python3-pytest \
  clang libclang-rt-14-dev clang-format-14
# foldkit serve (docs/serve.md): cpp-httplib; Node for the page's npm packages (three.js) and
# for its browser test (playwright-core driving Debian's chromium headless).
apt-get install -y -qq --no-install-recommends libcpp-httplib-dev chromium nodejs
command -v npm >/dev/null || apt-get install -y -qq --no-install-recommends npm
(cd "$(dirname "$0")/../web" && npm ci --no-audit --no-fund)
