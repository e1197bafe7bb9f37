#!/usr/bin/env bash
# Builds Patchwork and opens the demo scene (until the editor lands: prints its summary).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
if [ -x build/app/patchwork ]; then
  exec build/app/patchwork "${@:-scenes/two-patches.s3d}"
fi
exec build/app/patchwork-cli info "${@:-scenes/two-patches.s3d}"
