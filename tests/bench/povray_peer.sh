#!/usr/bin/env bash
# POV-Ray 3.7 as a peer: the same bicubic Bezier model and camera through its bicubic_patch
# (type 1: pre-tessellated, 16 x 16 steps per patch, like our tessellated-16), trace time
# beside Patchwork's direct and tessellated methods, 800 x 600, 2 threads, 1 sample, shadows.
# Usage: tests/bench/povray_peer.sh [PATCHWORK_CLI] [SCENE.s3d]   (needs Debian's povray)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cli=${1:-$here/../../build/app/patchwork-cli}
scene=${2:-$here/../../scenes/bezier-vase.s3d}
command -v povray >/dev/null || { echo "povray is not installed (apt-get install povray)"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/home/.povray/3.7"
: > "$work/home/.povray/3.7/povray.conf" # POV-Ray refuses to run without a readable one

# s3d -> POV-Ray: z-up right-handed (x, y, z) becomes POV-Ray's y-up left-handed (x, z, y).
python3 - "$scene" > "$work/scene.pov" <<'PY'
import math, sys
lines = [l.split('#')[0].split() for l in open(sys.argv[1])]
lines = [l for l in lines if l]
def pov(p): return f"<{p[0]}, {p[2]}, {p[1]}>"
camera, lights, patches, diffuse = None, [], [], (0.7, 0.7, 0.7)
specular, exponent, ambient = (0, 0, 0), 1, (0.1, 0.1, 0.1)
i = 0
while i < len(lines):
    l = lines[i]
    if l[0] == 'C':
        fovy = float(l[1]); v = [list(map(float, lines[i + k][1:4])) for k in (1, 2, 3)]
        camera = (fovy, v[0], v[1], v[2]); i += 5; continue
    if l[0] == 'l': lights.append(list(map(float, l[1:7])))
    if l[0] == 'a': ambient = tuple(map(float, l[1:4]))
    if l[0] == 'd': diffuse = tuple(map(float, l[1:4]))
    if l[0] == 's': specular = tuple(map(float, l[1:4]))
    if l[0] == 'g': exponent = float(l[1])
    if l[0] == 'T':
        if l[1:3] != ['3', '3']: sys.exit("only bicubic Bezier patches")
        i += 1; points = []
        while lines[i][0] != 'E':
            if lines[i][0] == 'v': points.append(list(map(float, lines[i][1:4])))
            i += 1
        if len(points) != 16: sys.exit("only 4 x 4 nets")
        patches.append((points, diffuse, specular, exponent))
    i += 1
if camera is None: sys.exit("the scene needs a camera")
fovy, eye, target, up = camera
angle = 2 * math.degrees(math.atan(math.tan(math.radians(fovy) / 2) * 800 / 600))
print(f"global_settings {{ assumed_gamma 1.0 ambient_light rgb <{ambient[0]}, {ambient[1]}, {ambient[2]}> }}")
print("background { rgb <0.24, 0.25, 0.28> }")
print(f"camera {{ location {pov(eye)} look_at {pov(target)} sky {pov(up)} angle {angle} right x*800/600 }}")
for x, y, z, r, g, b in lights:
    print(f"light_source {{ {pov((x, y, z))} color rgb <{r}, {g}, {b}> }}")
for points, d, s, e in patches:
    print("bicubic_patch { type 1 flatness 0 u_steps 4 v_steps 4")
    print(",\n".join(pov(p) for p in points))
    print(f"texture {{ pigment {{ rgb <{d[0]}, {d[1]}, {d[2]}> }} finish {{ ambient 1 diffuse 1 "
          f"specular {max(s)} roughness {1 / max(e, 1)} }} }} }}")
PY

# POV-Ray's statistics: "Trace Time: 0 hours 0 minutes 0 seconds (0.239 seconds)"; its patches
# are tessellated while parsing, so the parse time is its build.
stats=$(cd "$work" && HOME="$work/home" povray +I"$work/scene.pov" +O"$work/pov.png" \
  +W800 +H600 +WT2 -D +FN 2>&1)
wall=$(sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' <<<"$stats")
parse=$(sed -n 's/.*Parse Time:.*(\([0-9.]*\) seconds).*/\1/p' <<<"$stats")
[ -n "$wall" ] || { echo "could not read POV-Ray's trace time"; exit 1; }

ours() { "$cli" render "$scene" -o "$work/$1.png" --size 800x600 --threads 2 --stats --method "$1" --tess 16 |
  python3 -c 'import json,sys; d=json.load(sys.stdin); print(d["seconds"], d["build_seconds"])'; }
read -r direct_trace direct_build < <(ours direct)
read -r tess_trace tess_build < <(ours tessellated)
printf "%-26s %10s %10s\n" "800x600, 2 threads" "trace s" "build s"
printf "%-26s %10.3f %10.3f\n" "POV-Ray bicubic_patch" "$wall" "$parse"
printf "%-26s %10.3f %10.3f\n" "Patchwork direct" "$direct_trace" "$direct_build"
printf "%-26s %10.3f %10.3f\n" "Patchwork tessellated-16" "$tess_trace" "$tess_build"
python3 -c "print(f'direct / POV-Ray trace time: {$direct_trace / $wall:.2f}')"
[ -n "${KEEP_IMAGES:-}" ] && cp "$work"/*.png "$KEEP_IMAGES"/ || true
