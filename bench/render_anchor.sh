#!/bin/sh
# Anchor timing, same frame, same run: our path tracer vs Embree's pathtracer tutorial
# (Debian embree-tools), both 2 threads, 640x480, 16 spp. Usage: bench/render_anchor.sh BUILD_DIR
set -eu
build=${1:-build/release}
out=$build/bench/anchor
mkdir -p "$out"
"$build/bench/render_anchor" "$out"
pt=$(command -v pathtracer || echo /usr/bin/embree3/pathtracer)
cd "$out"
echo "embree pathtracer ($pt), the brief's command:"
# The tutorial's BENCHMARK_RENDER_AVG is frames per second (its log says "fps"), not seconds.
"$pt" -c anchor.ecs --size 640 480 --spp 16 --threads 2 --benchmark 1 1 --legacy -o anchor_embree.ppm 2>&1 |
  awk '/^BENCHMARK_RENDER_AVG / { printf "embree pathtracer render: %.3f s/frame (%s fps)\n", 1 / $2, $2 }
       /^BENCHMARK_RENDER_MRAYPS_AVG / { printf "embree pathtracer: %s Mrays/s\n", $2 }'
# CPU seconds per frame: the difference of 1+3 and 1+1 benchmark frames (loading cancels out),
# because wall times on a shared 2-core machine swing by 2x.
cpu() { /usr/bin/time -f "%U %S" "$pt" -c anchor.ecs --size 640 480 --spp 16 --threads 2 --benchmark 1 "$1" --legacy 2>&1 >/dev/null | tail -n 1 | awk '{print $1 + $2}'; }
c1=$(cpu 1); c3=$(cpu 3)
echo "embree pathtracer CPU per frame: $(echo "$c1 $c3" | awk '{printf "%.3f", ($2 - $1) / 2}') s"
