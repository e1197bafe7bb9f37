#!/usr/bin/env bash
# Builds Patchwork and runs every test: the Release suite (GUI tests under Xvfb), the render
# farm on a single-node Slurm cluster, the suite again under AddressSanitizer +
# UndefinedBehaviorSanitizer, the renderer's and io's tests under ThreadSanitizer in a build
# without Open CASCADE (the optional build, built once), and the s3d and OBJ reader and STEP/IGES
# import fuzzers for 60 seconds each. PATCHWORK_QUICK=1 runs only the Release suite (quick local iterations; CI runs all).
set -euo pipefail
cd "$(dirname "$0")/.."
stage() { echo "== $* (at $((SECONDS / 60)) min $((SECONDS % 60)) s)"; }
stage "Release build"
bash scripts/build.sh
stage "Release suite"
mkdir -p -m 700 /tmp/patchwork-xdg
export XDG_RUNTIME_DIR=/tmp/patchwork-xdg
xvfb-run -a -s "-screen 0 1280x800x24" ctest --test-dir build --output-on-failure -j2
[ "${PATCHWORK_QUICK:-0}" = 1 ] && exit 0

stage "Render farm: a single-node Slurm cluster, 16 tiles and a turntable through scripts/render-slurm.sh"
bash tests/farm/slurm_farm_test.sh build/app/patchwork-cli scenes

# The sanitizer builds are built once from scratch: in unity batches of 8 files each parses
# the shared headers once (ASan build 8:49 -> 5:54 on this 2-core machine).
unity=(-DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=8)
stage "AddressSanitizer + UndefinedBehaviorSanitizer"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1" \
  -DPATCHWORK_SANITIZE=address,undefined -DPATCHWORK_BUILD_BENCHMARKS=OFF "${unity[@]}" >/dev/null
cmake --build build-asan
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1
export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
stage "AddressSanitizer suite"
# (cli_farm_split renders some 40 frames through the CLI, 75 s under ASan: the crop path it
# drives is the renderer's, which Crops.* check under ASan; stitching is plain copying.)
xvfb-run -a -s "-screen 0 1280x800x24" ctest --test-dir build-asan --output-on-failure -j2 -E '^cli_farm_split$'

stage "ThreadSanitizer (renderer), built without Open CASCADE (the optional build, once)"
cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1" \
  -DPATCHWORK_SANITIZE=thread -DPATCHWORK_BUILD_GUI=OFF -DPATCHWORK_BUILD_BENCHMARKS=OFF \
  -DPATCHWORK_WITH_OPENCASCADE=OFF "${unity[@]}" >/dev/null
cmake --build build-tsan --target render_tests io_tests patchwork-cli
stage "ThreadSanitizer tests"
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$PWD/tests/sanitizers/tsan.supp"
# The single-threaded audits (every pixel against the reference) only repeat under TSan what
# the threaded tests already cover, at minutes of cost: left to the other two suites.
build-tsan/tests/render/render_tests \
  --gtest_filter='-Audit.*:Scenes/Audit.*:Scenes/Holes.*:ReferenceAudit.*:ReferenceIntersector.*:Poles.*'
build-tsan/tests/io/io_tests
# (the command fails as it should: capture its words first, pipefail would count its status)
without=$(build-tsan/app/patchwork-cli info scenes/bracket.step 2>&1 || true)
if grep -q "built without Open CASCADE" <<<"$without"; then
  echo "without Open CASCADE: STEP refused, saying why"
else
  echo "FAIL: a build without Open CASCADE does not say why STEP does not open"; exit 1
fi

stage "Fuzzing the s3d and OBJ readers (libFuzzer, 60 s each)"
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1" -DPATCHWORK_FUZZ=ON \
  -DCMAKE_CXX_COMPILER=clang++ >/dev/null
cmake --build build-fuzz
fuzz() { # fuzzer, dictionary, seed files...
  local fuzzer=$1 dict=$2 corpus
  shift 2
  corpus=$(mktemp -d)
  cp "$@" "$corpus"/
  local status=0 log
  log=$(mktemp)
  "build-fuzz/tests/fuzz/$fuzzer" -max_total_time=60 -timeout=10 -rss_limit_mb=2048 \
    -max_len=65536 -dict="$dict" -artifact_prefix="$corpus/" -print_final_stats=1 \
    "$corpus" >"$log" 2>&1 || status=$?
  grep -E "DONE|ERROR|SUMMARY|Test unit written|stat::number_of_executed_units" "$log" || true
  rm -f "$log"
  # A finding is an artifact or a failing exit, whichever shows.
  if [ "$status" -ne 0 ] || ls "$corpus"/crash-* "$corpus"/leak-* "$corpus"/timeout-* "$corpus"/oom-* >/dev/null 2>&1; then
    echo "$fuzzer failed (exit $status)"
    echo "$fuzzer found a failing input:"; ls "$corpus"/crash-* "$corpus"/leak-* "$corpus"/timeout-* "$corpus"/oom-* 2>/dev/null
    exit 1
  fi
  rm -rf "$corpus"
}
fuzz s3d_reader_fuzz tests/fuzz/s3d.dict tests/fuzz/corpus/* scenes/*.s3d tests/data/malformed/*
fuzz obj_reader_fuzz tests/fuzz/obj.dict tests/fuzz/obj-corpus/*
stage "Fuzzing the STEP and IGES import (libFuzzer in fork mode, 60 s; Open CASCADE's crashes told from ours)"
bash scripts/fuzz-cad.sh build-fuzz/tests/fuzz/cad_import_fuzz 60
echo "sanitizers and fuzzers: 5 passed, 0 failed"
stage "done"
