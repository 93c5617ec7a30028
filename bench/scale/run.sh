#!/usr/bin/env bash
# Scale figures of docs/PERFORMANCE.md "Scale": simulate wall time, peak RSS (/usr/bin/time -v)
# and cache size against trees (1, 10, 50, 200 trees × 30 s, bench/scale/make_forest.sh), then
# path-traced render time per frame against live leaves (rate_max and tree copies swept) and
# against resolution. Prints Markdown tables; every run's log is kept in OUT_DIR.
# usage: bench/scale/run.sh [BUILD_DIR (build/release), holding bin/iamatree] [OUT_DIR (/tmp/iat-scale)] [TREES...]
#        SCALE_SKIP_SIMULATE=1 bench/scale/run.sh ...   renders only
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-build/release}" && pwd)
out=${2:-/tmp/iat-scale}
shift $(($# > 2 ? 2 : $#))
trees=("$@")
[[ ${#trees[@]} -gt 0 ]] || trees=(1 10 50 200)
bin=$build/bin/iamatree
mkdir -p "$out"
"$here/make_forest.sh" "$bin" "$out" 30 "${trees[@]}"

# measure NAME CMD...: runs CMD under /usr/bin/time -v; sets WALL and CPU (user + system) in s
# and RSS (peak, MB). On a shared machine CPU is the figure to compare; WALL includes waiting.
measure() {
    local name=$1
    shift
    /usr/bin/time -v -o "$out/$name.time" "$@" >"$out/$name.log" 2>&1
    WALL=$(awk -F': ' '/Elapsed \(wall clock\)/ {n = split($2, p, ":"); s = 0;
        for (i = 1; i <= n; i++) s = s * 60 + p[i]; printf "%.1f", s}' "$out/$name.time")
    RSS=$(awk '/Maximum resident set size/ {printf "%.0f", $6 / 1024}' "$out/$name.time")
    CPU=$(awk -F': ' '/User time|System time/ {s += $2} END {printf "%.1f", s}' "$out/$name.time")
}

if [[ ${SCALE_SKIP_SIMULATE:-0} != 1 ]]; then
echo "### simulate against trees (30 s each, 25 fps, default leaves)"
echo
echo "| trees | frames | peak live leaves | leaf births | CPU s | wall s | peak RSS MB | cache MB |"
echo "|---:|---:|---:|---:|---:|---:|---:|---:|"
for n in "${trees[@]}"; do
    measure "simulate-$n" "$bin" simulate "$out/forest-$n.toml" -o "$out/forest-$n.cache"
    line=$(grep -o 'simulated .*' "$out/simulate-$n.log" | tail -1)
    frames=$(sed -E 's/.* ([0-9]+) frames.*/\1/' <<<"$line")
    peak=$(sed -E 's/.*peak live leaves ([0-9]+).*/\1/' <<<"$line")
    births=$(sed -E 's/.* ([0-9]+) leaf births.*/\1/' <<<"$line")
    size=$(stat -c %s "$out/forest-$n.cache")
    printf "| %s | %s | %s | %s | %s | %s | %s | %s |\n" "$n" "$frames" "$peak" "$births" "$CPU" "$WALL" \
        "$RSS" "$(awk -v s="$size" 'BEGIN { printf "%.1f", s / 1048576 }')"
done
echo
fi

# render one frame (5 s into a 6 s performance), stats in JSON: leaves, BVH build, frame_s.
# rate_max is at most 10 000 leaves/s per emitter (docs/SCENES.md) and leaves die at the ground,
# so more leaves come from more trees at the same place (different seeds): the same view, denser.
[[ -f $out/happy-6s.bvh ]] || "$bin" synth --emotion happy --seconds 6 -o "$out/happy-6s.bvh" >/dev/null
leaves_scene() {  # TREES RATE -> path of a scene with TREES copies of bench/scale/leaves.toml's tree
    local scene="$out/leaves-$1x$2.toml"
    {
        for ((t = 0; t < $1; t++)); do
            printf '[[tree]]\nname = "t%d"\nmotion = "happy-6s.bvh"\ncalibration = "scene"\n' "$t"
            printf 'seed = %d\n[tree.leaves]\nrate_max = %s\nsize = 0.03\n' $((t + 1)) "$2"
        done
        sed -n '/^\[camera\]/,$p' "$here/leaves.toml"
    } >"$scene"
    echo "$scene"
}
render_row() {  # NAME RES TREES RATE
    measure "$1" "$bin" render "$(leaves_scene "$3" "$4")" --res "$2" --frames 125 \
        --max-cache-gib 8 --max-leaves 200000000 --stats-json "$out/$1.json" -o "$out/$1.exr"
    python3 - "$out/$1.json" "$2" "$3 × $4" "$CPU" "$WALL" "$RSS" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
f = s["frames"][0]
print(f"| {sys.argv[2]} | {sys.argv[3]} | {f['leaves']} | {s['time_s']['simulate']:.1f} | "
      f"{f.get('bvh_build_ms', 0):.0f} | {f['frame_s']:.2f} | {sys.argv[4]} | {sys.argv[5]} | "
      f"{sys.argv[6]} |")
PY
}
header="| res | trees × rate_max | leaves | simulate s | BVH ms | frame s | CPU s | wall s | peak RSS MB |"
echo "### render one frame against leaves (path tracer, 4 spp, 2 threads)"
echo
echo "$header"
echo "|---|---|---:|---:|---:|---:|---:|---:|---:|"
for tr in 1:800 1:8000 8:10000 80:10000; do
    render_row "leaves-${tr%:*}x${tr#*:}" 320x180 "${tr%:*}" "${tr#*:}"
done
echo
echo "### render one frame against resolution (1 tree, rate_max 8000, 4 spp, 2 threads)"
echo
echo "$header"
echo "|---|---|---:|---:|---:|---:|---:|---:|---:|"
for res in 160x90 320x180 640x360 1280x720; do render_row "res-$res" "$res" 1 8000; done
