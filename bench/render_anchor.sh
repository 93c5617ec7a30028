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
echo "embree pathtracer ($pt):"
"$pt" -c anchor.ecs --size 640 480 --spp 16 --threads 2 --benchmark 1 1 --legacy -o anchor_embree.ppm 2>&1 | tail -n 5
