#!/bin/sh
# The render anchor of docs/PERFORMANCE.md ("Cycles (Blender 3.4) on the same frame"): the same
# frame, in the same run, by our path tracer, Embree's pathtracer tutorial and Blender Cycles,
# all 640x480, 16 spp, 2 threads.
#   usage: bench/cycles_anchor.sh BUILD_DIR        (needs BUILD_DIR/bench/render_anchor)
#
# 1. BUILD_DIR/bench/render_anchor DIR renders ours (warm-up + best of 3, CPU per frame) and
#    writes the frame as Embree XML + .ecs and as OBJ + .mtl + .camera.json (app/exporters.cpp).
# 2. Embree's tutorial on anchor.ecs: CPU per frame = difference of `--benchmark 1 3` and
#    `--benchmark 1 1` (as bench/render_anchor.sh; loading and BVH build cancel out).
# 3. Cycles (bench/cycles_anchor.py, Blender 3.4 from Debian: `apt-get install blender`), three
#    processes: --no-render (start-up + import + scene set-up), 1 spp and 16 spp. Reported:
#    the render call's wall and CPU seconds (timed inside Blender, so start-up and OBJ import are
#    excluded; it includes Cycles' scene sync, BVH build and the world importance map), Cycles'
#    own "path tracing" time (render-result stamp), whole-process CPU of the 16 spp run minus the
#    --no-render run (/usr/bin/time, the outside check), and the per-sample CPU from the 16 and
#    1 spp runs. Then once more at 16 spp with opaque square leaves (like the tutorial's).
# CPU seconds (user + sys, all threads) are the comparable figure on a shared, loaded machine.
# If blender is missing this prints how to install it and exits 0 (skipped).
set -eu
build=${1:-build/release}
if ! command -v blender >/dev/null 2>&1; then
  echo "cycles_anchor: SKIPPED - blender not found (Debian 12: apt-get install -y blender, which is 3.4)"
  exit 0
fi
here=$(cd "$(dirname "$0")" && pwd)
out=$build/bench/cycles_anchor
mkdir -p "$out"
out=$(cd "$out" && pwd)
echo "date: $(date -u '+%Y-%m-%d %H:%M UTC'); load average: $(cut -d' ' -f1-3 /proc/loadavg); $(nproc) CPUs"
echo "$(blender -b --factory-startup --version 2>/dev/null | head -n 1)"

echo "== iamatree (render_anchor)"
ours=$("$build/bench/render_anchor" "$out")
echo "$ours"
ours_cpu=$(echo "$ours" | sed -n 's/.*CPU \([0-9.]*\) s\/frame.*/\1/p')
ours_wall=$(echo "$ours" | sed -n 's/.*render \([0-9.]*\) s (best.*/\1/p')

echo "== Embree pathtracer tutorial (opaque leaves)"
pt=$(command -v pathtracer || echo /usr/bin/embree3/pathtracer)
# BENCHMARK_RENDER_AVG is frames per second (the tutorial's log says "fps").
(cd "$out" && "$pt" -c anchor.ecs --size 640 480 --spp 16 --threads 2 --benchmark 1 1 -o anchor_embree.ppm 2>&1 |
  awk '/^BENCHMARK_RENDER_AVG / { printf "embree pathtracer render: %.3f s/frame (%s fps)\n", 1 / $2, $2 }
       /^BENCHMARK_RENDER_MRAYPS_AVG / { printf "embree pathtracer: %s Mrays/s\n", $2 }')
ptcpu() { (cd "$out" && /usr/bin/time -f "%U %S" "$pt" -c anchor.ecs --size 640 480 --spp 16 --threads 2 --benchmark 1 "$1" 2>&1 >/dev/null | tail -n 1 | awk '{print $1 + $2}'); }
e1=$(ptcpu 1); e3=$(ptcpu 3)
embree_cpu=$(echo "$e1 $e3" | awk '{printf "%.3f", ($2 - $1) / 2}')
echo "embree pathtracer CPU per frame: $embree_cpu s"

echo "== Cycles (alpha leaves)"
# cyc SPP [ARGS...]: prints the script's "cycles:" line, then the process "user sys" seconds.
cyc() {
  spp=$1; shift
  /usr/bin/time -f "time %U %S" blender -b --factory-startup --python "$here/cycles_anchor.py" -- \
    --dir "$out" --spp "$spp" --threads 2 "$@" 2>&1 | grep -E "^(cycles:|time )"
}
field() { echo "$1" | tr ' ' '\n' | awk -v k="$2" 'p {print; exit} $0 == k {p = 1}'; }
base=$(cyc 1 --no-render --out "$out/anchor_cycles_base.exr")
c1=$(cyc 1 --out "$out/anchor_cycles_1spp.exr")
c16=$(cyc 16 --out "$out/anchor_cycles.exr")
echo "$c16" | grep '^cycles:'
proc() { echo "$1" | awk '/^time / {print $2 + $3}'; }
cyc_wall=$(field "$(echo "$c16" | grep '^cycles:')" render_s)
cyc_cpu=$(field "$(echo "$c16" | grep '^cycles:')" cpu_s)
cyc_pt=$(field "$(echo "$c16" | grep '^cycles:')" path_tracing_s)
cyc_sync=$(field "$(echo "$c16" | grep '^cycles:')" sync_s)
cyc1_cpu=$(field "$(echo "$c1" | grep '^cycles:')" cpu_s)
outside=$(echo "$(proc "$c16") $(proc "$base")" | awk '{printf "%.3f", $1 - $2}')
per_spp=$(echo "$cyc_cpu $cyc1_cpu" | awk '{printf "%.4f", ($1 - $2) / 15}')
echo "cycles 16 spp: render call $cyc_wall s wall, $cyc_cpu s CPU (Cycles: sync $cyc_sync s + path tracing $cyc_pt s);" \
  "process CPU minus --no-render baseline $outside s; sampling CPU per spp $per_spp s (16 spp: $(echo "$per_spp" | awk '{printf "%.3f", 16 * $1}') s)"
co=$(cyc 16 --opaque-leaves --out "$out/anchor_cycles_opaque.exr" | grep '^cycles:')
echo "$co (opaque square leaves)"

echo "== summary (CPU seconds per 16-spp frame; ratio = other / iamatree)"
echo "$ours_cpu $ours_wall $embree_cpu $cyc_cpu $per_spp $cyc_pt $(field "$co" cpu_s)" | awk '{
  printf "iamatree            %6.3f s CPU (%.3f s wall)\n", $1, $2
  printf "embree tutorial     %6.3f s CPU   ratio %.2f (opaque leaves)\n", $3, $3 / $1
  printf "cycles render call  %6.3f s CPU   ratio %.2f (alpha leaves; incl. sync)\n", $4, $4 / $1
  printf "cycles sampling     %6.3f s CPU   ratio %.2f (16 x per-spp CPU, no sync)\n", 16 * $5, 16 * $5 / $1
  printf "cycles path tracing %6.3f s wall (Cycles stamp)\n", $6
  printf "cycles opaque       %6.3f s CPU   ratio %.2f (render call, opaque leaves)\n", $7, $7 / $1 }'
