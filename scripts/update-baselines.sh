#!/usr/bin/env bash
# Regenerates the shading baselines (tests/data/baselines) on purpose, after a change that is
# meant to change the pictures, and shows what changed: the largest difference of each image
# against the committed one (idiff), then git's summary. Review, then commit the new images.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build --target render_tests
before=$(mktemp -d)
cp tests/data/baselines/*.png "$before"/ 2>/dev/null || true
PATCHWORK_UPDATE_BASELINES=1 build/tests/render/render_tests --gtest_filter='Shading/OwnOutputRegression.*' >/dev/null
for f in tests/data/baselines/*.png; do
  name=$(basename "$f")
  if [ -f "$before/$name" ]; then
    echo "== $name"; idiff -fail 1 -warn 1 "$before/$name" "$f" | grep -E "Mean|Max|PASS|FAIL|WARN" || true
  else
    echo "== $name (new)"
  fi
done
rm -rf "$before"
git status --short tests/data/baselines
