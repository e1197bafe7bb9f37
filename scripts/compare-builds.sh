#!/usr/bin/env bash
# Checks that two builds of patchwork-cli give the same bits: every bundled scene rendered by
# each method (and the basis-function evaluator), its AOV EXR, the analysis shading, and every
# export (s3d, OBJ, STEP, IGES, meshes), compared with `idiff -fail 0` and `cmp`. For changes
# that must not change output (a re-housing, a refactor).
#   scripts/compare-builds.sh OLD_CLI NEW_CLI [SCENES_DIR]
set -euo pipefail
old=$1 new=$2 scenes=${3:-$(dirname "$0")/../scenes}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/old" "$work/new" # the same names on both sides: STEP and IGES write the file's name
fail=0 checked=0
same() { # same KIND A B
    local ok
    if [ "$1" = image ]; then idiff -fail 0 -warn 0 "$2" "$3" >/dev/null 2>&1 && ok=1 || ok=0
    else cmp -s "$2" "$3" && ok=1 || ok=0; fi
    checked=$((checked + 1))
    [ $ok = 1 ] || { echo "DIFFERS: $(basename "$2")"; fail=$((fail + 1)); }
}
both() { # both NAME KIND OUT_EXT ARGS... (ARGS use @OUT@ for the output)
    local name=$1 kind=$2 ext=$3; shift 3
    for side in old new; do
        local cli=$old; [ $side = new ] && cli=$new
        "$cli" "${@//@OUT@/$work/$side/$name.$ext}" >/dev/null 2>&1 ||
            { echo "FAILED ($side): $name"; fail=$((fail + 1)); return; }
    done
    same "$kind" "$work/old/$name.$ext" "$work/new/$name.$ext"
}
for scene in "$scenes"/*.s3d "$scenes"/*.step "$scenes"/*.igs; do
    s=$(basename "$scene"); s=${s//./-}
    for method in direct tessellated reference; do
        size=160x120; [ $method = reference ] && size=64x48
        for side in old new; do
            cli=$old; [ $side = new ] && cli=$new
            "$cli" render "$scene" -o "$work/$side/$s-$method.exr" --method $method --size $size \
                --spp 2 --threads 2 --aov "$work/$side/$s-$method-aov.exr" >/dev/null 2>&1 ||
                { echo "FAILED ($side): $s $method"; fail=$((fail + 1)); }
        done
        same image "$work/old/$s-$method.exr" "$work/new/$s-$method.exr"
        same image "$work/old/$s-$method-aov.exr" "$work/new/$s-$method-aov.exr"
    done
    both "$s-basis" image exr render "$scene" -o @OUT@ --evaluator basis --size 96x72
    both "$s-gaussian" image png render "$scene" -o @OUT@ --shade gaussian --size 96x72
    both "$s-s3d" file s3d convert "$scene" @OUT@
    both "$s-obj" file obj convert "$scene" @OUT@
    both "$s-mesh" file obj export "$scene" -o @OUT@ --tess 6
    both "$s-stl" file stl export "$scene" -o @OUT@ --tolerance 0.01
done
# STEP carries a time stamp in its header: compare what follows it. IGES is compared as read
# back (Open CASCADE's IGES writer orders its associativity entities differently from run to
# run of one binary).
for scene in "$scenes"/trimmed-plate.s3d "$scenes"/rational-sphere.s3d; do
    s=$(basename "$scene" .s3d)
    for side in old new; do
        cli=$old; [ $side = new ] && cli=$new
        "$cli" convert "$scene" "$work/$side/$s.step" >/dev/null 2>&1
        grep -v -E "FILE_NAME|[0-9]{4}-[0-9]{2}-[0-9]{2}T" "$work/$side/$s.step" > "$work/$side/$s.step.body"
        "$cli" convert "$scene" "$work/$side/$s.igs" >/dev/null 2>&1
        "$new" convert "$work/$side/$s.igs" "$work/$side/$s-igs.s3d" >/dev/null 2>&1
    done
    same file "$work/old/$s.step.body" "$work/new/$s.step.body"
    same file "$work/old/$s-igs.s3d" "$work/new/$s-igs.s3d"
done
echo "compare-builds: $((checked - fail)) passed, $fail failed"
[ $fail = 0 ]
