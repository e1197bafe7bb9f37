#!/usr/bin/env bash
# An assembly's import against Open CASCADE's own reader: COPIES copies (default 44) of the
# corpus's 917_fusee.stp (249 faces, Rhino via ST-Developer: 10,956 faces, about 100 MB) written
# by Open CASCADE as one STEP file, then `patchwork-cli info` (helper process, transfer with
# names and colours, every face converted) against `occt_read` (STEPControl_Reader: read and
# transfer, one core) in turn, wall time, CPU and peak memory pair by pair.
# Usage: tests/bench/cad_assembly.sh [BUILD_DIR] [COPIES] [RUNS]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
copies=${2:-44}
runs=${3:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
gzip -dc "$here/../data/cad/corpus/917_fusee.stp.gz" > "$work/part.stp"
"$build/tests/bench/make_cad_assembly" "$work/part.stp" "$work/assembly.stp" "$copies" >/dev/null
ls -l "$work/assembly.stp"
"$build/tests/bench/occt_read" "$work/assembly.stp"
"$build/app/patchwork-cli" info "$work/assembly.stp" | head -1
if command -v farm-bench >/dev/null; then
    farm-bench -n "$runs" --warmup 0 --timeout 3600 \
        --vs "$build/tests/bench/occt_read $work/assembly.stp" -- \
        "$build/app/patchwork-cli" info "$work/assembly.stp"
else
    for k in $(seq "$runs"); do
        /usr/bin/time -f "patchwork %e s %M KiB" "$build/app/patchwork-cli" info "$work/assembly.stp" >/dev/null
        /usr/bin/time -f "open cascade %e s %M KiB" "$build/tests/bench/occt_read" "$work/assembly.stp" >/dev/null
    done
fi
