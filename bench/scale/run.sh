#!/usr/bin/env bash
# Scale figures of docs/PERFORMANCE.md "Scale": simulate wall time, peak RSS (/usr/bin/time -v)
# and cache size against trees (1, 10, 50, 200 trees × 30 s, bench/scale/make_forest.sh), then
# path-traced render time per frame against live leaves (one tree, rate_max swept) and against
# resolution. Prints Markdown tables; every run's log is kept in OUT_DIR.
# usage: bench/scale/run.sh [BUILD_DIR (build/release)] [OUT_DIR (/tmp/iat-scale)] [TREES...]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-build/release}" && pwd)
out=${2:-/tmp/iat-scale}
shift $(($# > 2 ? 2 : $#))
trees=("$@")
[[ ${#trees[@]} -gt 0 ]] || trees=(1 10 50 200)
bin=$build/iamatree
mkdir -p "$out"
"$here/make_forest.sh" "$bin" "$out" 30 "${trees[@]}"

# measure NAME CMD...: runs CMD under /usr/bin/time -v; sets WALL (s) and RSS (MB).
measure() {
    local name=$1
    shift
    /usr/bin/time -v -o "$out/$name.time" "$@" >"$out/$name.log" 2>&1
    WALL=$(awk -F': ' '/Elapsed \(wall clock\)/ {n = split($2, p, ":"); s = 0;
        for (i = 1; i <= n; i++) s = s * 60 + p[i]; printf "%.1f", s}' "$out/$name.time")
    RSS=$(awk '/Maximum resident set size/ {printf "%.0f", $6 / 1024}' "$out/$name.time")
}

echo "### simulate against trees (30 s each, 25 fps, default leaves)"
echo
echo "| trees | frames | peak live leaves | leaf births | wall s | peak RSS MB | cache MB |"
echo "|---:|---:|---:|---:|---:|---:|---:|"
for n in "${trees[@]}"; do
    measure "simulate-$n" "$bin" simulate "$out/forest-$n.toml" -o "$out/forest-$n.cache"
    line=$(grep -o 'simulated .*' "$out/simulate-$n.log" | tail -1)
    frames=$(sed -E 's/.* ([0-9]+) frames.*/\1/' <<<"$line")
    peak=$(sed -E 's/.*peak live leaves ([0-9]+).*/\1/' <<<"$line")
    births=$(sed -E 's/.* ([0-9]+) leaf births.*/\1/' <<<"$line")
    size=$(stat -c %s "$out/forest-$n.cache")
    printf "| %s | %s | %s | %s | %s | %s | %s |\n" "$n" "$frames" "$peak" "$births" "$WALL" \
        "$RSS" "$(awk -v s="$size" 'BEGIN { printf "%.1f", s / 1048576 }')"
done
echo

# render one frame (5 s into a 6 s performance), stats in JSON: leaves, frame_s.
[[ -f $out/happy-6s.bvh ]] || "$bin" synth --emotion happy --seconds 6 -o "$out/happy-6s.bvh" >/dev/null
render_row() {  # NAME RES RATE
    measure "$1" "$bin" render "$here/leaves.toml" -D "tree[0].motion=\"$out/happy-6s.bvh\"" \
        -D "tree[0].leaves.rate_max=$3" --res "$2" --frames 125 --max-cache-gib 8 \
        --stats-json "$out/$1.json" -o "$out/$1.exr"
    python3 - "$out/$1.json" "$2" "$3" "$WALL" "$RSS" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
f = s["frames"][0]
print(f"| {sys.argv[2]} | {sys.argv[3]} | {f['leaves']} | {s['time_s']['simulate']:.1f} | "
      f"{f['frame_s']:.2f} | {sys.argv[4]} | {sys.argv[5]} |")
PY
}
echo "### render one frame against leaves (path tracer, 4 spp, 2 threads)"
echo
echo "| res | rate_max | leaves | simulate s | frame s | wall s | peak RSS MB |"
echo "|---|---:|---:|---:|---:|---:|---:|"
for rate in 400 4000 40000 400000; do render_row "leaves-$rate" 320x180 "$rate"; done
echo
echo "### render one frame against resolution (4 spp, 2 threads)"
echo
echo "| res | rate_max | leaves | simulate s | frame s | wall s | peak RSS MB |"
echo "|---|---:|---:|---:|---:|---:|---:|"
for res in 160x90 320x180 640x360 1280x720; do render_row "res-$res" "$res" 4000; done
