#!/usr/bin/env bash
# Frames split for a render farm, without a farm: 16 tiles rendered one process each and
# stitched are the single-process frame bit for bit (PNG byte for byte; EXR pixel for pixel,
# its header carries the write time); a 4-frame turntable names its files by '#' runs and
# each frame is the camera turned analytically; stitch names what is missing, mismatched or overlapping.
# Usage: farm_split_test.sh PATCHWORK_CLI SCENES_DIR
set -u
cli=$1
scenes=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
passes=0
pass() { passes=$((passes + 1)); }
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
check() { # description, expected status, command...
    local what=$1 want=$2
    shift 2
    "$@" >"$tmp/out" 2>"$tmp/err"
    local got=$?
    if [ "$got" -ne "$want" ]; then fail "$what: exit $got, expected $want"; cat "$tmp/err"; else pass; fi
}
expect_in() { # description, file, pattern
    if grep -q -- "$3" "$2"; then pass; else fail "$1: '$3' not in:"; cat "$2"; fi
}
same_pixels() { # a b: every pixel value equal (oiiotool read both and said PASS; no tolerance)
    oiiotool --diff --fail 0 --failpercent 0 --hardfail 0 --warn 0 "$1" "$2" >"$tmp/diff" 2>&1 &&
        grep -q '^PASS' "$tmp/diff"
}
scene=$scenes/32-patches.s3d
common=(--size 200x150 --spp 4 --seed 11)

check "full frame" 0 "$cli" render "$scene" -o "$tmp/full.png" "${common[@]}"
"$cli" render "$scene" -o "$tmp/full.exr" "${common[@]}" >/dev/null 2>&1
for i in $(seq 0 15); do
    check "tile $i/16" 0 "$cli" render "$scene" -o "$tmp/tile-$i.png" "${common[@]}" --tile "$i/16" --threads 1
done
for i in 0 1 2 3 4 5; do # EXR: 6 tiles (3 x 2) are enough to show the data windows
    "$cli" render "$scene" -o "$tmp/tile-$i.exr" "${common[@]}" --tile "$i/6" >/dev/null 2>&1
done
check "stitch 16 PNG tiles" 0 "$cli" stitch -o "$tmp/stitched.png" "$tmp"/tile-*.png
if cmp -s "$tmp/full.png" "$tmp/stitched.png"; then pass; else fail "stitched PNG differs from the full frame"; fi
check "stitch 6 EXR tiles" 0 "$cli" stitch -o "$tmp/stitched.exr" "$tmp"/tile-*.exr
if same_pixels "$tmp/full.exr" "$tmp/stitched.exr"; then pass; else fail "stitched EXR differs"; cat "$tmp/diff"; fi
# An EXR crop is placed by its data window inside the full display window, for compositors.
if iinfo -v "$tmp/tile-5.exr" | grep -q "pixel data origin: x=133, y=75" &&
    iinfo -v "$tmp/tile-5.exr" | grep -q "full/display size: 200 x 150"; then pass; else
    fail "tile 5/6 is not placed at 133,75 in a 200 x 150 display window"; iinfo -v "$tmp/tile-5.exr"; fi
# A crop at an odd place and size: the same pixels as the frame there.
check "crop" 0 "$cli" render "$scene" -o "$tmp/crop.exr" "${common[@]}" --crop 33,17,41,29
oiiotool "$tmp/full.exr" --crop 41x29+33+17 -o "$tmp/cut.exr" 2>/dev/null
if same_pixels "$tmp/cut.exr" "$tmp/crop.exr"; then pass; else fail "--crop 33,17,41,29 differs from the frame"; cat "$tmp/diff"; fi

# What stitch refuses, naming the file and the reason.
check "a tile missing" 1 "$cli" stitch -o "$tmp/x.png" $(ls "$tmp"/tile-*.png | grep -v 'tile-5.png')
expect_in "names the missing tile" "$tmp/err" "missing: --tile 5/16"
"$cli" render "$scene" -o "$tmp/other-5.png" --size 200x150 --spp 4 --seed 12 --tile 5/16 >/dev/null 2>&1
check "a tile of another seed" 1 "$cli" stitch -o "$tmp/x.png" $(ls "$tmp"/tile-*.png | grep -v 'tile-5.png') "$tmp/other-5.png"
expect_in "names it and the settings" "$tmp/err" "other-5.png: rendered with other settings"
expect_in "shows the seeds" "$tmp/err" "seed 12"
check "a tile twice" 1 "$cli" stitch -o "$tmp/x.png" "$tmp"/tile-*.png "$tmp/tile-3.png"
expect_in "overlap named" "$tmp/err" "overlaps"
check "not a render" 1 "$cli" stitch -o "$tmp/x.png" "$tmp/cut.exr"
check "formats differ" 2 "$cli" stitch -o "$tmp/x.exr" "$tmp"/tile-*.png
if [ ! -e "$tmp/x.png" ] && [ ! -e "$tmp/x.exr" ]; then pass; else fail "a refused stitch wrote a file"; fi
check "crop outside the frame" 2 "$cli" render "$scene" -o "$tmp/x.png" --size 200x150 --crop 190,0,20,10
check "tile 16 of 16" 2 "$cli" render "$scene" -o "$tmp/x.png" --tile 16/16
check "frame without turntable" 2 "$cli" render "$scene" -o "$tmp/x.png" --frame 2

# Turntable: '#' runs become the zero-padded frame, and frame k of 4 is the scene rendered from
# its camera turned k quarter turns about its up axis (z here) through the target, worked out
# here exactly (a quarter turn maps (x, y) to (-y, x)) and written into a copy of the scene.
for k in 0 1 2 3; do
    check "turntable frame $k" 0 "$cli" render "$scene" -o "$tmp/turn.###.png" --size 200x150 --turntable 4 --frame "$k"
done
if [ -s "$tmp/turn.000.png" ] && [ -s "$tmp/turn.003.png" ]; then pass; else fail "turn.000.png .. turn.003.png not written"; ls "$tmp"; fi
"$cli" info "$scene" --json >"$tmp/info.json"
read -r ex ey ez tx ty tz < <(tr -d ' \n' <"$tmp/info.json" |
    sed -E 's/.*"camera":\{"eye":\[([^]]*)\],"fovy":[^,]*,"target":\[([^]]*)\].*/\1,\2/' | tr ',' ' ')
[ "$(grep -c '"up"' "$tmp/info.json")" -ge 1 ] && grep -A4 '"up"' "$tmp/info.json" | tr -d ' \n' | grep -q '\[0,0,1\]' &&
    pass || fail "the test's scene should look with up = z"
for k in 0 1 2 3; do
    eye=$(awk -v k="$k" -v ex="$ex" -v ey="$ey" -v ez="$ez" -v tx="$tx" -v ty="$ty" 'BEGIN {
        dx = ex - tx; dy = ey - ty
        for (i = 0; i < k; i++) { t = dx; dx = -dy; dy = t }
        printf "v %.17g %.17g %.17g", tx + dx, ty + dy, ez }')
    awk -v eye="$eye" 'prev == "C" && !done { print eye; done = 1; prev = ""; next }
                       { prev = $1; print }' "$scene" >"$tmp/turned-$k.s3d"
    "$cli" render "$tmp/turned-$k.s3d" -o "$tmp/turned-$k.png" --size 200x150 >/dev/null 2>&1
    if [ -s "$tmp/turned-$k.png" ] && same_pixels "$tmp/turned-$k.png" "$(printf "$tmp/turn.%03d.png" "$k")"; then pass; else
        fail "turntable frame $k is not the camera turned $k quarter turns (eye ${eye#v })"; fi
done
# A half turn looks from the other side: a different picture (and oiiotool must have compared
# them: its FAILURE, not an error reading them, counts).
oiiotool --diff --fail 0 --failpercent 0 --hardfail 0 --warn 0 "$tmp/turn.000.png" "$tmp/turn.002.png" >"$tmp/diff" 2>&1
if grep -q '^FAILURE' "$tmp/diff"; then pass; else fail "frame 2 (half a turn) shows the same picture, or did not compare"; cat "$tmp/diff"; fi

echo "farm split: $passes passed, $failures failed"
[ "$failures" -eq 0 ]
