#!/usr/bin/env bash
# The farm path for real: a single-node Slurm cluster on this machine (tests/farm/
# slurm_cluster.sh), scripts/render-slurm.sh submitting a 16-tile render with one task killed
# by the failure drill, then the same command again redoing only that task; the stitched frame
# against a single-process render, byte for byte; a 4-frame turntable likewise, frame by frame.
# Usage: slurm_farm_test.sh PATCHWORK_CLI SCENES_DIR. Where Slurm and munge are not installed or
# it is not run as root, it skips (exit 0, saying so) on a developer's machine and fails in CI
# (CI=true, or PATCHWORK_REQUIRE_FARM=1): scripts/setup.sh installs them there, so a missing
# tool is a broken install step, not a reason to stay green.
set -u
cli=$(realpath "$1")
scenes=$(realpath "$2")
here=$(cd "$(dirname "$0")" && pwd)
submit=$here/../../scripts/render-slurm.sh
cannot() { # cannot REASON: skip here, fail where the farm must run
    if [ "${CI:-}" = true ] || [ "${PATCHWORK_REQUIRE_FARM:-0}" = 1 ]; then
        echo "farm: FAILED ($1; CI runs this test)"; exit 1
    fi
    echo "farm: SKIPPED ($1)"; exit 0
}
for tool in slurmctld slurmd sbatch munged; do
    command -v "$tool" >/dev/null || cannot "$tool not installed"
done
[ "$(id -u)" = 0 ] || cannot "the test cluster's slurmd needs root"

tmp=$(mktemp -d)
cluster=$tmp/cluster
trap 'bash "$here/slurm_cluster.sh" stop "$cluster"; rm -rf "$tmp"' EXIT
SLURM_CONF=$(bash "$here/slurm_cluster.sh" start "$cluster") || { echo "FAIL: the test cluster did not start"; exit 1; }
export SLURM_CONF
failures=0
passes=0
pass() { passes=$((passes + 1)); }
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

scene=$scenes/32-patches.s3d
frame=(--size 320x240 --spp 4 --seed 7)
start=$(date +%s%N)
PATCHWORK_FARM_DRILL_KILL=5 bash "$submit" "$scene" "$tmp/out.png" --tiles 16 "${frame[@]}" \
    --cli "$cli" --wait >"$tmp/first.log" 2>&1
status=$?
if [ "$status" = 1 ] && grep -q "1_5 .*FAILED" "$tmp/first.log" && grep -q "stitch .*CANCELLED" "$tmp/first.log" &&
    grep -q "Run the same command again" "$tmp/first.log" && [ ! -e "$tmp/out.png" ]; then pass; else
    fail "the drilled run: exit $status, expected 1 with task 5 FAILED, the stitch CANCELLED and no image"; cat "$tmp/first.log"; fi
tiles=$(ls "$tmp"/.patchwork-farm-out/tiles | wc -l)
[ "$tiles" = 15 ] && pass || fail "$tiles tiles after the drill, expected the 15 not killed"
bash "$submit" "$scene" "$tmp/out.png" --tiles 16 "${frame[@]}" --cli "$cli" --wait >"$tmp/second.log" 2>&1
status=$?
if [ "$status" = 0 ] && grep -q "1 of 16 task(s) to render (5)" "$tmp/second.log" && grep -q "stitch .*COMPLETED" "$tmp/second.log"; then
    pass; else fail "the second run: exit $status, expected only task 5 and the stitch"; cat "$tmp/second.log"; fi
farm_ms=$((($(date +%s%N) - start) / 1000000))
start=$(date +%s%N)
"$cli" render "$scene" -o "$tmp/single.png" "${frame[@]}" >/dev/null 2>&1
single_ms=$((($(date +%s%N) - start) / 1000000))
if cmp -s "$tmp/single.png" "$tmp/out.png"; then pass; else fail "the stitched frame differs from the single-process render"; fi
if ls "$tmp/.patchwork-farm-out/logs" | grep -q "_5.log"; then pass; else fail "no per-task log for task 5"; fi

# A 4-frame turntable, one task per frame, each frame as one process renders it.
bash "$submit" "$scene" "$tmp/turn.####.png" --frames 0-3 --size 160x120 --cli "$cli" --wait >"$tmp/turn.log" 2>&1
status=$?
[ "$status" = 0 ] && pass || { fail "turntable: exit $status"; cat "$tmp/turn.log"; }
for k in 0 1 2 3; do
    "$cli" render "$scene" -o "$tmp/single-turn.png" --size 160x120 --turntable 4 --frame "$k" >/dev/null 2>&1
    if cmp -s "$tmp/single-turn.png" "$tmp/turn.000$k.png"; then pass; else fail "turntable frame $k differs from one process's"; fi
done
# Everything there: submitting again renders nothing and says so.
bash "$submit" "$scene" "$tmp/turn.####.png" --frames 0-3 --size 160x120 --cli "$cli" --wait >"$tmp/again.log" 2>&1
grep -q "all 4 task(s) already rendered" "$tmp/again.log" && pass || { fail "a complete turntable was rendered again"; cat "$tmp/again.log"; }

echo "farm: 16 tiles on the test cluster (two runs, one task killed) ${farm_ms} ms, one process ${single_ms} ms"
echo "farm: $passes passed, $failures failed"
[ "$failures" -eq 0 ]
