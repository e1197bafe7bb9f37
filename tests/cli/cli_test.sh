#!/usr/bin/env bash
# End-to-end checks of patchwork-cli: exit statuses, messages, eval output against the second
# evaluator, and convert as a fixed point. Usage: cli_test.sh PATCHWORK_CLI SCENES_DIR [step-iges|none]
set -u
cli=$1
scenes=$2
cad=${3:-step-iges} # whether this build reads and writes STEP and IGES
data=$(dirname "$scenes")/tests/data
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
passes=0
check() { # description, expected status, command...
    local what=$1 want=$2
    shift 2
    "$@" >"$tmp/out" 2>"$tmp/err"
    local got=$?
    if [ "$got" -ne "$want" ]; then
        echo "FAIL: $what: exit $got, expected $want"; cat "$tmp/err"; failures=$((failures + 1))
    else
        passes=$((passes + 1))
    fi
}
expect_in() { # description, file, pattern
    if grep -q -- "$3" "$2"; then passes=$((passes + 1)); else
        echo "FAIL: $1: '$3' not in output:"; cat "$2"; failures=$((failures + 1)); fi
}

check "info" 0 "$cli" info "$scenes/two-patches.s3d"
expect_in "info lists both patches" "$tmp/out" 'patch 1 "Wall with bend": degree 3 x 3'
check "info --json" 0 "$cli" info --json "$scenes/rational-sphere.s3d"
expect_in "json is rational" "$tmp/out" '"rational": true'
check "info --help" 0 "$cli" info --help
expect_in "help text" "$tmp/out" "--json"
check "no command" 2 "$cli"
check "unknown command" 2 "$cli" frobnicate
check "unknown option" 2 "$cli" info --colour "$scenes/two-patches.s3d"
check "missing file" 1 "$cli" info "$tmp/none.s3d"
expect_in "missing file named" "$tmp/err" "none.s3d"

printf 'T 1 1 0\nk 0 0 0 1 1\nk 1 0 0.5 0.2 1\n' >"$tmp/bad.s3d"
check "bad file" 1 "$cli" info "$tmp/bad.s3d"
expect_in "FILE:LINE: message" "$tmp/err" "bad.s3d:3: knot vector v decreases at index 2"

# eval: both evaluators agree to 1e-12 relative on many points of every patch
printf '0 0\n0.25 0.5\n# comment\n1 1\n0.999 0.001\n0.5 0.5\n' >"$tmp/uv.txt"
# (one process per scene and evaluator: --patch all prefixes each line with the patch index)
for f in "$scenes"/*.s3d; do
    n=$("$cli" info --json "$f" | grep -c '"index"')
    check "eval deboor $f" 0 "$cli" eval "$f" --patch all --uv-file "$tmp/uv.txt"
    cp "$tmp/out" "$tmp/a"
    check "eval basis $f" 0 "$cli" eval "$f" --patch all --uv-file "$tmp/uv.txt" --evaluator basis
    if [ "$(cut -d' ' -f1 "$tmp/a" | sort -un | wc -l)" -eq "$n" ] &&
        paste "$tmp/a" "$tmp/out" | awk '{ if (NF != 20 || $1 != $11) exit 1
            for (k = 2; k <= 10; k++) { d = $k - $(k + 10); if (d < 0) d = -d
                s = ($k < 0 ? -$k : $k); if (s < 1) s = 1; if (d > 1e-12 * s) exit 1 } }'; then
        passes=$((passes + 1))
    else
        echo "FAIL: evaluators disagree on $f (or not all $n patches evaluated)"; paste "$tmp/a" "$tmp/out"; failures=$((failures + 1))
    fi
done
check "eval single uv" 0 "$cli" eval "$scenes/two-patches.s3d" --patch 0 --uv 0,0
expect_in "corner interpolates P(0,0)" "$tmp/out" "^-2 -1.6000000000000001 -0.0212 "
if [ "$(awk '{print NF}' "$tmp/out")" = 9 ]; then passes=$((passes + 1)); else
    echo "FAIL: eval of one patch should print nine numbers"; failures=$((failures + 1)); fi
check "eval bad patch word" 2 "$cli" eval "$scenes/two-patches.s3d" --patch every --uv 0,0
check "eval patch out of range" 1 "$cli" eval "$scenes/two-patches.s3d" --patch 5 --uv 0,0
check "eval uv outside domain" 1 "$cli" eval "$scenes/two-patches.s3d" --patch 0 --uv 2,0
check "eval both uv and file" 2 "$cli" eval "$scenes/two-patches.s3d" --patch 0 --uv 0,0 --uv-file "$tmp/uv.txt"
check "eval bad evaluator" 2 "$cli" eval "$scenes/two-patches.s3d" --patch 0 --uv 0,0 --evaluator fast
printf '0.5\n' >"$tmp/baduv.txt"
check "eval bad uv file" 1 "$cli" eval "$scenes/two-patches.s3d" --patch 0 --uv-file "$tmp/baduv.txt"
expect_in "uv file line" "$tmp/err" "baduv.txt:1:"

# convert: output reads back and is a fixed point
for f in "$scenes"/*.s3d; do
    check "convert $f" 0 "$cli" convert "$f" "$tmp/a.s3d"
    check "convert again" 0 "$cli" convert "$tmp/a.s3d" "$tmp/b.s3d"
    if cmp -s "$tmp/a.s3d" "$tmp/b.s3d"; then passes=$((passes + 1)); else
        echo "FAIL: convert is not a fixed point for $f"; failures=$((failures + 1)); fi
done
check "convert to unwritable path" 1 "$cli" convert "$scenes/two-patches.s3d" /nonexistent/dir/out.s3d
cp "$scenes/two-patches.s3d" "$tmp/keep.s3d"
check "convert bad input keeps output" 1 "$cli" convert "$tmp/bad.s3d" "$tmp/keep.s3d"
if cmp -s "$scenes/two-patches.s3d" "$tmp/keep.s3d"; then passes=$((passes + 1)); else
    echo "FAIL: a failed convert changed the output file"; failures=$((failures + 1)); fi

if [ "$cad" = step-iges ]; then
    # STEP and IGES in and out: the bracket (a closed solid) through IGES and back keeps its 28 faces
    check "convert STEP to IGES" 0 "$cli" convert "$scenes/bracket.step" "$tmp/b.igs"
    expect_in "IGES summary: one closed solid" "$tmp/out" "28 faces (1 solids, 0 open shells, 0 free edges), unit MM"
    check "convert IGES to STEP in inches" 0 "$cli" convert "$tmp/b.igs" "$tmp/b.stp" --unit inch
    check "info of the round trip" 0 "$cli" info "$tmp/b.stp"
    expect_in "unit and faces kept" "$tmp/out" "STEP file, length unit INCH, 28 faces: 28 exact patches (0 healed), 0 meshes, 0 lost"
    check "convert to an unknown unit" 1 "$cli" convert "$scenes/two-patches.s3d" "$tmp/x.step" --unit parsec
    expect_in "unit named" "$tmp/err" "'PARSEC' is not a length unit"
    check "convert to an unknown format" 2 "$cli" convert "$scenes/two-patches.s3d" "$tmp/x.dwg"
    check "convert meshes only to STEP" 1 "$cli" convert "$data/pooh-13k-triangles.s3d" "$tmp/x.step"
    # Files from strangers: the CLI survives every one (the reader runs in patchwork-import) and
    # either reads it or says, naming it, why not; exit 1, never a signal.
    for f in "$data"/cad/hostile/*.stp "$data"/cad/hostile/*.igs; do
        PATCHWORK_IMPORT_TIMEOUT_S=10 "$cli" info "$f" >"$tmp/out" 2>"$tmp/err"
        got=$?
        if [ "$got" -eq 0 ]; then passes=$((passes + 1));
        elif [ "$got" -eq 1 ] && grep -q -- "$(basename "$f")" "$tmp/err"; then passes=$((passes + 1));
        else echo "FAIL: hostile $(basename "$f"): exit $got"; cat "$tmp/err"; failures=$((failures + 1)); fi
    done
    check "a crash of the reader" 1 "$cli" info "$data/cad/hostile/zero-pole-bspline-surface.stp"
    expect_in "told as a crash, nothing changed" "$tmp/err" "zero-pole-bspline-surface.stp: Open CASCADE crashed reading it (.*); nothing was changed"
else
    check "STEP without Open CASCADE" 1 "$cli" info "$scenes/bracket.step"
    expect_in "says why" "$tmp/err" "built without Open CASCADE"
fi

# OBJ free-form: trims through OBJ and back leave the s3d as it was (materials aside)
check "convert s3d to OBJ" 0 "$cli" convert "$scenes/trimmed-blob.s3d" "$tmp/blob.obj"
expect_in "OBJ summary" "$tmp/out" "OBJ: 2 free-form surfaces, 0 meshes"
check "convert OBJ to s3d" 0 "$cli" convert "$tmp/blob.obj" "$tmp/blob.s3d"
check "info of the OBJ" 0 "$cli" info "$tmp/blob.obj"
expect_in "trim loops read" "$tmp/out" '"Flower": degree 3 x 3, 6 x 6 control points, domain \[0, 1\] x \[0, 1\], 2 trim loop(s) (1 hole(s))'
printf 'v 0 0 0\ncstype bspline\ndeg 1 1\nsurf 0 1 0 1 1 1 1 2\nend\n' >"$tmp/bad.obj"
check "bad OBJ" 1 "$cli" info "$tmp/bad.obj"
expect_in "OBJ FILE:LINE" "$tmp/err" "bad.obj:4: v index 2 does not exist"

# make: exact primitives and surface tools, checked through eval against the implicit surface
check "make sphere" 0 "$cli" make sphere --radius 2 --centre 1,2,3 -o "$tmp/sphere.s3d"
expect_in "sphere summary" "$tmp/out" "Sphere: degree 2 x 2, 9 x 5 control points (rational)"
check "eval the sphere" 0 "$cli" eval "$tmp/sphere.s3d" --patch 0 --uv-file "$tmp/uv.txt"
if awk '{ r = sqrt(($1 - 1) ^ 2 + ($2 - 2) ^ 2 + ($3 - 3) ^ 2); if (r < 2 - 1e-12 || r > 2 + 1e-12) exit 1 }' "$tmp/out"; then
    passes=$((passes + 1)); else echo "FAIL: make sphere is not on the sphere"; cat "$tmp/out"; failures=$((failures + 1)); fi
printf '#@name Profile\nN 3 5 0\nv 1 0 0\nv 1.5 0 1\nv 0.5 0 2\nv 0.8 0 3\nv 0.3 0 4\nE 0 0 0\nN 1 2 0\nv -1 0 0\nv 1 0 0\nE 0 0 0\nN 2 3 0\nv -1 0 2\nv 0 1 2\nv 1 0 2\nE 0 0 0\n' >"$tmp/curves.s3d"
check "make revolve" 0 "$cli" make revolve --from "$tmp/curves.s3d" --curve 0 --angle 270 -o "$tmp/vase.s3d"
check "info of the revolved scene" 0 "$cli" info "$tmp/vase.s3d"
expect_in "curves kept, patch added" "$tmp/out" "1 patch(es), 0 mesh(es), 3 curve(s)"
check "make loft to OBJ" 0 "$cli" make loft --from "$tmp/curves.s3d" --curves 1,2 -o "$tmp/loft.obj"
check "make without curves" 2 "$cli" make revolve --curve 0 -o "$tmp/x.s3d"
check "make with a missing curve" 1 "$cli" make extrude --from "$tmp/curves.s3d" --curve 7 --vector 0,0,1 -o "$tmp/x.s3d"
check "make sweep" 0 "$cli" make sweep --from "$tmp/curves.s3d" --curves 2,0 --sections 9 -o "$tmp/sweep.s3d"
expect_in "sweep reports its deviation" "$tmp/out" "sweep: 9 sections, largest deviation from the ideal sweep"
check "make an unknown kind" 2 "$cli" make teapot -o "$tmp/x.s3d"
check "make a torus inside out" 1 "$cli" make torus --major 1 --minor 2 -o "$tmp/x.s3d"
expect_in "torus refusal says why" "$tmp/err" "major radius must exceed its minor radius"

# render: images, statistics, AOVs, bad options
check "render png" 0 "$cli" render "$scenes/two-patches.s3d" -o "$tmp/r.png" --size 64x48 --stats
expect_in "stats json" "$tmp/out" '"rays_per_second"'
expect_in "stats boxes" "$tmp/out" '"boxes"'
if [ -s "$tmp/r.png" ]; then passes=$((passes + 1)); else echo "FAIL: no PNG written"; failures=$((failures + 1)); fi
check "render tessellated exr basis" 0 "$cli" render "$scenes/rational-sphere.s3d" -o "$tmp/r.exr" \
    --size 32x32 --method tessellated --evaluator basis --tess 4 --spp 4 --threads 1
check "render tif" 0 "$cli" render "$scenes/mixed-degrees.s3d" -o "$tmp/r.tif" --size 32x24 --flatness 0.9 --max-depth 3
check "render aov" 0 "$cli" render "$scenes/rational-sphere.s3d" -o "$tmp/a.png" --size 40x30 --aov "$tmp/aov.exr"
if command -v iinfo >/dev/null; then
    iinfo -v "$tmp/aov.exr" >"$tmp/aovinfo" 2>&1
    expect_in "aov channels (EXR keeps them sorted)" "$tmp/aovinfo" "channel list: Z, H, K, Nx, Ny, Nz, id, u, v"
fi
check "render --shade gaussian" 0 "$cli" render "$scenes/rational-sphere.s3d" -o "$tmp/k.png" --size 40x30 --shade gaussian
expect_in "the unit sphere's K spans the map" "$tmp/out" "gaussian curvature: white 0, full red +1, full blue -1"
check "render --shade zebra" 0 "$cli" render "$scenes/32-patches.s3d" -o "$tmp/z.png" --size 40x30 --shade zebra --stripes 8
check "render --shade unknown" 2 "$cli" render "$scenes/two-patches.s3d" -o "$tmp/x.png" --shade plaid
check "analyze" 0 "$cli" analyze "$scenes/32-patches.s3d"
expect_in "every tile edge found, each a crease" "$tmp/out" "52 shared edge(s): 0 G2, 0 G1, 52 G0, 0 with a gap"
check "analyze --json" 0 "$cli" analyze "$scenes/rational-sphere.s3d" --json
expect_in "the sphere's seam is G2" "$tmp/out" '"continuity":"G2"'
check "analyze a missing file" 1 "$cli" analyze "$tmp/none.s3d"
check "render bad method" 2 "$cli" render "$scenes/two-patches.s3d" -o "$tmp/x.png" --method magic
check "render bad size" 2 "$cli" render "$scenes/two-patches.s3d" -o "$tmp/x.png" --size 0x10
check "render no output" 2 "$cli" render "$scenes/two-patches.s3d"
check "render unwritable" 1 "$cli" render "$scenes/two-patches.s3d" -o /nonexistent/x.png --size 8x8
check "render unknown format" 1 "$cli" render "$scenes/two-patches.s3d" -o "$tmp/x.bmpq" --size 8x8

# export
for ext in obj ply stl off; do
    check "export $ext" 0 "$cli" export "$scenes/two-patches.s3d" -o "$tmp/m.$ext" --tess 4
    expect_in "export report $ext" "$tmp/out" "triangles, .* vertices, deviation at most"
done
check "export adaptive patch" 0 "$cli" export "$scenes/rational-sphere.s3d" -o "$tmp/s.obj" --tolerance 0.001 --patch 0
check "export both tess and tolerance" 2 "$cli" export "$scenes/two-patches.s3d" -o "$tmp/m.obj" --tess 4 --tolerance 0.1
check "export missing patch" 1 "$cli" export "$scenes/two-patches.s3d" -o "$tmp/m.obj" --patch 9
check "export unwritable" 1 "$cli" export "$scenes/two-patches.s3d" -o /nonexistent/m.obj
check "export bad format" 1 "$cli" export "$scenes/two-patches.s3d" -o "$tmp/m.dwg"

# compare
check "compare" 0 "$cli" compare "$scenes/rational-sphere.s3d" --out "$tmp/cmp" --size 40x30
expect_in "compare table" "$tmp/out" "reference (independent subdivision"
for f in report.html report.csv reference.png direct-deboor-difference.png; do
    if [ -s "$tmp/cmp/$f" ]; then passes=$((passes + 1)); else echo "FAIL: compare wrote no $f"; failures=$((failures + 1)); fi
done
check "compare without out" 2 "$cli" compare "$scenes/rational-sphere.s3d"

# Saving is atomic: kill -9 during a save leaves the old file whole or the new one complete.
"$cli" convert "$data/pooh-13k-triangles.s3d" "$tmp/new.s3d" >/dev/null 2>&1
"$cli" convert "$scenes/two-patches.s3d" "$tmp/old.s3d" >/dev/null 2>&1
cp "$tmp/old.s3d" "$tmp/target.s3d"
intact=0
for k in $(seq 1 12); do
    if [ $((k % 2)) -eq 0 ]; then src="$tmp/old.s3d"; else src="$data/pooh-13k-triangles.s3d"; fi
    "$cli" convert "$src" "$tmp/target.s3d" >/dev/null 2>&1 &
    victim=$!
    sleep "$(printf '0.%02d' $((RANDOM % 30)))" # a convert takes ~0.3 s: kills land throughout
    kill -9 "$victim" 2>/dev/null
    wait "$victim" 2>/dev/null
    if cmp -s "$tmp/target.s3d" "$tmp/old.s3d" || cmp -s "$tmp/target.s3d" "$tmp/new.s3d"; then
        intact=$((intact + 1))
    fi
done
if [ "$intact" -eq 12 ]; then passes=$((passes + 1)); else
    echo "FAIL: a killed save left a broken file ($intact of 12 intact)"; failures=$((failures + 1)); fi

echo "cli: $passes passed, $failures failed"
[ "$failures" -eq 0 ]
