#!/usr/bin/env bash
# Builds Patchwork and runs every test. GUI tests need a display: they run under Xvfb.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
mkdir -p -m 700 /tmp/patchwork-xdg
xvfb-run -a -s "-screen 0 1280x800x24" env XDG_RUNTIME_DIR=/tmp/patchwork-xdg \
  ctest --test-dir build --output-on-failure -j2
