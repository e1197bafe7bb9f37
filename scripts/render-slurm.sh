#!/usr/bin/env bash
# Renders a Patchwork scene on a Slurm cluster: one job array (a task per tile, per frame, or
# per tile of each frame) and a stitch job that runs after it (--dependency=afterok). Tiles and
# frames are independent `patchwork-cli render` runs whose pixels are bit for bit those of one
# process (docs/farm.md), so any node may take any task.
#
#   scripts/render-slurm.sh SCENE OUT [--tiles N] [--frames A-B] [--turntable N] [--spp S]
#       [--size WxH] [--seed S] [--partition P] [--cpus C] [--cli PATH] [--wait]
#       [-- more patchwork-cli render options]
#
# OUT is the finished image; with --frames, '#' runs in it become the frame number
# (out.####.exr). Work files (tiles, job scripts, per-task logs) go to OUT's folder, in
# .patchwork-farm-NAME/. That folder and the scene must be on a file system every node sees.
# A task whose output is complete (outputs are written atomically) is not rendered again, and
# only missing tasks are submitted: after a failure, run the same command again.
# --wait: stay until the jobs end, print a summary (sacct, or scontrol where accounting is
# off) and exit 0 only when OUT (every frame) is complete.
set -euo pipefail

usage() {
    sed -n '7,10p' "$0" | sed 's/^# \{0,1\}//' >&2
    exit 2
}
die() { echo "render-slurm: $*" >&2; exit 2; }

[ $# -ge 2 ] || usage
scene=$(realpath "$1") || die "no scene '$1'"
out=$(realpath -m "$2")
shift 2
tiles=1 frames="" turntable="" spp="" size="" seed="" partition="" cpus=1 wait=0
cli=${PATCHWORK_CLI:-$(command -v patchwork-cli || true)}
extra=()
while [ $# -gt 0 ]; do
    case $1 in
        --tiles) tiles=$2; shift 2 ;;
        --frames) frames=$2; shift 2 ;;
        --turntable) turntable=$2; shift 2 ;;
        --spp) spp=$2; shift 2 ;;
        --size) size=$2; shift 2 ;;
        --seed) seed=$2; shift 2 ;;
        --partition) partition=$2; shift 2 ;;
        --cpus) cpus=$2; shift 2 ;;
        --cli) cli=$2; shift 2 ;;
        --wait) wait=1; shift ;;
        --) shift; extra=("$@"); break ;;
        -h|--help) usage ;;
        *) die "unknown option '$1' (see --help)" ;;
    esac
done
[ -f "$scene" ] || die "no scene '$scene'"
[ -n "$cli" ] && [ -x "$cli" ] || die "patchwork-cli not found: give --cli PATH (on the shared file system)"
cli=$(realpath "$cli")
[[ $tiles =~ ^[1-9][0-9]*$ ]] || die "--tiles takes a whole number >= 1"
[[ $cpus =~ ^[1-9][0-9]*$ ]] || die "--cpus takes a whole number >= 1"
command -v sbatch >/dev/null || die "sbatch not found: is this a Slurm login node?"

# Frames: A-B of a turntable of --turntable frames (default B + 1, so 0-359 is a full turn).
first=0 last=0 framed=0
if [ -n "$frames" ]; then
    [[ $frames =~ ^([0-9]+)-([0-9]+)$ ]] || die "--frames takes A-B (for example 0-359)"
    first=${BASH_REMATCH[1]} last=${BASH_REMATCH[2]}
    [ "$first" -le "$last" ] || die "--frames $frames: A must not exceed B"
    turntable=${turntable:-$((last + 1))}
    [ "$last" -lt "$turntable" ] || die "--frames $frames: the turntable has frames 0-$((turntable - 1))"
    [[ $out == *'#'* ]] || die "with --frames, OUT needs a '#' run for the frame number (out.####.exr)"
    framed=1
elif [ -n "$turntable" ]; then
    die "--turntable needs --frames A-B"
fi

ext=${out##*.}
name=$(basename "${out%.*}" | tr -c 'A-Za-z0-9._\n-' '_')
work=$(dirname "$out")/.patchwork-farm-$name
mkdir -p "$work/logs" "$work/tiles"

options=()
[ -n "$spp" ] && options+=(--spp "$spp")
[ -n "$size" ] && options+=(--size "$size")
[ -n "$seed" ] && options+=(--seed "$seed")
options+=("${extra[@]}")

frame_name() { # OUT with '#' runs as frame $1
    local pattern=$out k=$1
    while [[ $pattern =~ ^([^#]*)(#+)(.*)$ ]]; do
        pattern=${BASH_REMATCH[1]}$(printf "%0${#BASH_REMATCH[2]}d" "$k")${BASH_REMATCH[3]}
    done
    echo "$pattern"
}
# Task k's output: frame first + k / tiles, tile k % tiles.
task_output() {
    local k=$1 frame=$((first + $1 / tiles)) tile=$(($1 % tiles))
    if [ "$tiles" -eq 1 ]; then
        [ "$framed" = 1 ] && frame_name "$frame" || echo "$out"
    else
        echo "$work/tiles/frame-$frame-tile-$tile-of-$tiles.$ext"
    fi
}
frame_output() { [ "$framed" = 1 ] && frame_name "$1" || echo "$out"; }

count=$(((last - first + 1) * tiles))
limit=$(scontrol show config 2>/dev/null | awk '$1 == "MaxArraySize" { print $3 }')
if [ -n "$limit" ] && [ "$count" -gt "$limit" ]; then
    die "$count tasks exceed this cluster's MaxArraySize ($limit): fewer --tiles, or split --frames into runs"
fi
missing=()
for k in $(seq 0 $((count - 1))); do
    frame=$((first + k / tiles))
    # A task is done when its own output exists, or when its whole frame does.
    [ -e "$(task_output "$k")" ] || [ -e "$(frame_output "$frame")" ] || missing+=("$k")
done

# The task: every parameter written in, so what runs is what was asked, on any node.
quote() { [ $# -eq 0 ] || printf '%q ' "$@"; }
cat >"$work/task.sh" <<TASK
#!/usr/bin/env bash
# One task of the array: SLURM_ARRAY_TASK_ID -> frame and tile (written by render-slurm.sh).
set -euo pipefail
k=\$SLURM_ARRAY_TASK_ID
frame=\$(($first + k / $tiles)) tile=\$((k % $tiles))
$(declare -f frame_name task_output frame_output)
out=$(quote "$out"); work=$(quote "$work"); tiles=$tiles; first=$first; framed=$framed; ext=$ext
target=\$(task_output "\$k")
if [ -e "\$target" ] || [ -e "\$(frame_output "\$frame")" ]; then
    echo "task \$k: \$target exists, skipped"; exit 0
fi
# Rehearsing recovery (tests, drills): this task is killed once, the first time it runs.
if [ "\${PATCHWORK_FARM_DRILL_KILL:-}" = "\$k" ] && mkdir "\$work/drill-killed-\$k" 2>/dev/null; then
    echo "task \$k: killed by the failure drill"; kill -9 \$\$
fi
args=(--threads "\${SLURM_CPUS_PER_TASK:-1}")
[ "$tiles" -gt 1 ] && args+=(--tile "\$tile/$tiles")
[ "$framed" = 1 ] && args+=(--turntable $(quote "$turntable") --frame "\$frame")
start=\$(date +%s%N)
$(quote "$cli") render $(quote "$scene") -o "\$target" $(quote "${options[@]}") "\${args[@]}"
echo "task \$k: frame \$frame tile \$tile -> \$target in \$(( (\$(date +%s%N) - start) / 1000000 )) ms on \$(hostname)"
TASK
cat >"$work/stitch.sh" <<STITCH
#!/usr/bin/env bash
# After the array: each frame's tiles into the frame (written by render-slurm.sh).
set -euo pipefail
$(declare -f frame_name task_output frame_output)
out=$(quote "$out"); work=$(quote "$work"); tiles=$tiles; first=$first; framed=$framed; ext=$ext
for frame in \$(seq $first $last); do
    target=\$(frame_output "\$frame")
    if [ "$tiles" -gt 1 ] && [ ! -e "\$target" ]; then
        parts=()
        for tile in \$(seq 0 $((tiles - 1))); do parts+=("\$(task_output \$(((frame - $first) * $tiles + tile)))"); done
        $(quote "$cli") stitch -o "\$target" "\${parts[@]}"
    fi
    [ -e "\$target" ] || { echo "frame \$frame: \$target is missing"; exit 1; }
done
echo "complete: $count task(s), frames $first-$last"
STITCH
chmod +x "$work/task.sh" "$work/stitch.sh"

submit=(sbatch --parsable --job-name="patchwork-$name" --cpus-per-task="$cpus")
[ -n "$partition" ] && submit+=(--partition="$partition")
jobs=()
if [ "${#missing[@]}" -gt 0 ]; then
    list=$(IFS=,; echo "${missing[*]}")
    array=$("${submit[@]}" --array="$list" --output="$work/logs/task-%A_%a.log" "$work/task.sh")
    array=${array%%;*}
    jobs+=("$array")
    echo "submitted job array $array: ${#missing[@]} of $count task(s) to render (${list})"
    dependency=(--dependency="afterok:$array" --kill-on-invalid-dep=yes)
else
    echo "all $count task(s) already rendered"
    dependency=()
fi
stitch=$("${submit[@]}" --cpus-per-task=1 "${dependency[@]}" --job-name="patchwork-$name-stitch" \
    --output="$work/logs/stitch-%j.log" "$work/stitch.sh")
stitch=${stitch%%;*}
jobs+=("$stitch")
echo "submitted stitch job $stitch (after the array); logs in $work/logs"
[ "$wait" = 1 ] || { echo "follow with: squeue -j $(IFS=,; echo "${jobs[*]}")"; exit 0; }

# Waiting: until neither job is queued or running.
ids=$(IFS=,; echo "${jobs[*]}")
while [ -n "$(squeue -h -j "$ids" -o %i 2>/dev/null)" ]; do sleep 1; done
echo "summary:"
if ! sacct -j "$ids" --format=JobID%-16,JobName%-28,State%-12,Elapsed,ExitCode 2>/dev/null; then
    # No accounting database: the controller still knows finished jobs for MinJobAge seconds.
    for id in "${jobs[@]}"; do scontrol show job -o "$id" 2>/dev/null; done | awk '{
        delete v
        for (i = 1; i <= NF; i++) { n = index($i, "="); if (n) v[substr($i, 1, n - 1)] = substr($i, n + 1) }
        id = v["JobId"]; if (v["ArrayTaskId"] != "") id = v["ArrayJobId"] "_" v["ArrayTaskId"]
        printf "  %-14s %-34s %-12s %s  exit %s\n", id, v["JobName"], v["JobState"], v["RunTime"], v["ExitCode"] }'
fi
failed=0
for frame in $(seq "$first" "$last"); do
    [ -e "$(frame_output "$frame")" ] || failed=$((failed + 1))
done
if [ "$failed" -gt 0 ]; then
    echo "render-slurm: $failed frame(s) incomplete; the logs of failed tasks are in $work/logs." >&2
    echo "Run the same command again: finished tasks are kept, only the rest is rendered." >&2
    exit 1
fi
echo "done: $(frame_output "$first")$([ "$first" != "$last" ] && echo " .. $(frame_output "$last")")"
