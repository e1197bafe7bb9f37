#!/usr/bin/env bash
# Fuzzes the STEP and IGES import (tests/fuzz/CadImportFuzz.cpp) for SECONDS, starting from the
# corpus's small real files, the hostile files (less those that crash or hang Open CASCADE
# itself: tests/fuzz/cad-seed-skip.txt) and the inputs kept in tests/fuzz/cad-corpus.
# Open CASCADE crashes on many malformed files; in the program the import helper process
# isolates that (tests/io/CadHostileTests.cpp). So libFuzzer runs in fork mode and goes on past
# crashes, and each finding is judged by its first frame outside the sanitizer and libFuzzer:
# in an Open CASCADE library (libTK*): isolated, counted; anywhere else (our code): a failure.
# Usage: scripts/fuzz-cad.sh FUZZER SECONDS [KEEP_DIR]   (KEEP_DIR: where new inputs are saved)
set -euo pipefail
fuzzer=$1 seconds=$2 keep=${3:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/seeds" "$work/found"
for f in tests/data/cad/corpus/*.gz; do
  name=$(basename "$f" .gz)
  gzip -dc "$f" >"$work/seeds/$name"
  [ "$(wc -c <"$work/seeds/$name")" -lt 60000 ] || rm "$work/seeds/$name"
done
cp tests/data/cad/hostile/*.stp tests/data/cad/hostile/*.igs "$work/seeds/"
grep -v '^#' tests/fuzz/cad-seed-skip.txt | while read -r skip; do rm -f "$work/seeds/$skip"; done
cp tests/fuzz/cad-corpus/* "$work/seeds/" 2>/dev/null || true
export ASAN_OPTIONS=detect_leaks=0 # Open CASCADE keeps its handles to the end
"$fuzzer" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 -max_total_time="$seconds" \
  -timeout=10 -rss_limit_mb=2048 -max_len=65536 -artifact_prefix="$work/found/" \
  "$work/seeds" >"$work/log" 2>&1 || true
grep -E "^#[0-9]+:" "$work/log" | tail -1 || true
ours=0 theirs=0
for finding in "$work/found"/*; do
  [ -e "$finding" ] || continue
  frame=$(timeout 60 "$fuzzer" -timeout=10 "$finding" 2>&1 | grep -E '^ +#[0-9]+ 0x' |
          grep -vE ' in (fuzzer::|__sanitizer|__asan|__ubsan|__interceptor|__libc|abort|raise|gsignal)|libc\.so|libasan|libubsan|libstdc\+\+|linux-vdso' |
          head -1 || true)
  if grep -q '/libTK[A-Za-z0-9]*\.so' <<<"$frame"; then
    theirs=$((theirs + 1))
    echo "Open CASCADE (isolated by the helper): $(basename "$finding"): $(sed -E 's/.* in ([^(]*).*/\1/' <<<"$frame")"
  else
    ours=$((ours + 1))
    echo "OURS: $(basename "$finding"): ${frame:-no stack (reproduce: $fuzzer $finding)}"
    [ -z "$keep" ] || cp "$finding" "$keep/"
  fi
done
echo "$(basename "$fuzzer"): $theirs finding(s) in Open CASCADE, $ours in our code"
[ "$ours" -eq 0 ]
