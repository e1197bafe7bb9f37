#!/usr/bin/env bash
# Installs missing packages, then configures and builds Patchwork in Release into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build
