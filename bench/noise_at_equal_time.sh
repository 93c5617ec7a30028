#!/bin/sh
# Noise at equal time (docs/PERFORMANCE.md, "Noise at equal time"): the anchor frame by our path
# tracer, Embree's pathtracer tutorial and Blender 3.4 Cycles, each compared with a high-spp
# reference rendered by THE SAME renderer, so this measures each renderer's noise, not the bias
# between renderers.
#   usage: bench/noise_at_equal_time.sh BUILD_DIR     (REF_SPP=512 by default; ~10 min on 2 cores)
# Needs BUILD_DIR/bench/{render_anchor,anchor_spp,image_rmse}; Cycles is skipped without blender.
#
# CPU seconds (user + sys, all threads) are the measure: the machine is shared and loaded. Each
# renderer's marginal CPU cost per sample comes from its long reference run and a 1-spp run,
# (ref - 1spp) / (N - 1) (Embree: whole process under /usr/bin/time, so loading cancels out;
# Cycles: the render call timed inside Blender, so its scene sync cancels out too; ours:
# anchor_spp's frame). Budget T = OUR 16-spp frame = our 1-spp frame + 15 x our per-spp cost
# (so it includes our per-frame BVH builds). The others' equal-time sample count is
# n = round(T / their per-spp cost) -- generous to them: their fixed per-frame costs (Cycles'
# sync, Embree's loading/BVH) are not charged to the budget, ours are. The 16-spp images are
# rendered and compared too ("at equal samples").
#
# Error: RMSE over all pixels and R,G,B of the equal-time image against the reference, divided
# by the reference's mean (bench/image_rmse.cpp). Embree's tutorial writes only 8-bit .ppm
# (linear, clamped to [0,1], 255*x truncated, no sRGB curve), so all three are also compared in
# exactly that 8-bit form ("8-bit" column, like with like); ours and Cycles also in float EXR.
# The reference is itself noisy: ours and Cycles use another seed for it (independent samples),
# so measured^2 = s^2 (1/n + 1/N); Embree's tutorial has no seed option and its n-spp image is
# the first n samples of its N-spp one, so measured^2 = s^2 (1/n - 1/N). The "corrected" column
# divides those factors out: the RMSE against the noise-free image. Embree's tutorial finds the
# sun by BSDF sampling too (no MIS): those samples are fireflies that stay white-saturated in
# 8 bits at any affordable spp, in its reference as well, so its 8-bit RMSE is dominated by them
# and the 1/n laws above do not hold for it; "no-white" repeats the 8-bit RMSE without the pixels
# that are white-saturated in either image (their count in parentheses).
set -eu
build=${1:-build/release}
ref=${REF_SPP:-512}
here=$(cd "$(dirname "$0")" && pwd)
out=$build/bench/noise
mkdir -p "$out"
out=$(cd "$out" && pwd)
b=$build/bench
echo "date: $(date -u '+%Y-%m-%d %H:%M UTC'); load average: $(cut -d' ' -f1-3 /proc/loadavg); reference $ref spp"
"$b/render_anchor" "$out" >/dev/null   # the exports (anchor.ecs, anchor.obj, ...)
field() { echo "$1" | tr ' ' '\n' | awk -v k="$2" 'p {print; exit} $0 == k {p = 1}'; }
rel() { field "$("$b/image_rmse" "$@")" rel_rmse; }
nw() { r=$("$b/image_rmse" "$@"); echo "$(field "$r" rel_rmse_nowhite)($(field "$r" white)px)"; }
# corrected RMSE: rel N n sign(+1 independent reference, -1 nested)
fix() { echo "$1 $2 $3 $4" | awk '{printf "%.5f", $1 / sqrt(1 + $4 * $3 / $2)}'; }
row() { printf "%-16s %5s spp %8s s CPU | float %-8s corrected %-8s | 8-bit %-8s corrected %-8s no-white %s\n" "$@"; }

echo "== iamatree"
oref=$("$b/anchor_spp" "$out/ours_ref.exr" "$ref" 1)
o1=$("$b/anchor_spp" "$out/ours_1.exr" 1 2)
o16=$("$b/anchor_spp" "$out/ours_16.exr" 16 2)
echo "$oref"; echo "$o1"; echo "$o16"
o_per=$(echo "$(field "$oref" cpu_s) $(field "$o1" cpu_s) $ref" | awk '{printf "%.4f", ($1 - $2) / ($3 - 1)}')
T=$(echo "$(field "$o1" cpu_s) $o_per" | awk '{printf "%.3f", $1 + 15 * $2}')
echo "our CPU per spp $o_per s; budget T = $T CPU s (1 spp + 15 x per spp; the 16-spp run itself took $(field "$o16" cpu_s) s)"

echo "== Embree pathtracer tutorial"
pt=$(command -v pathtracer || echo /usr/bin/embree3/pathtracer)
ptrun() {  # SPP OUT.ppm -> process CPU seconds
  (cd "$out" && /usr/bin/time -f "%U %S" "$pt" -c anchor.ecs --size 640 480 --spp "$1" --threads 2 -o "$2" 2>&1 >/dev/null |
    tail -n 1 | awk '{printf "%.3f", $1 + $2}')
}
eref=$(ptrun "$ref" embree_ref.ppm); e1=$(ptrun 1 embree_1.ppm)
e_per=$(echo "$eref $e1 $ref" | awk '{printf "%.4f", ($1 - $2) / ($3 - 1)}')
en=$(echo "$T $e_per" | awk '{n = int($1 / $2 + 0.5); print n < 1 ? 1 : n}')
eeq=$(ptrun "$en" embree_eq.ppm)
e16=$(ptrun 16 embree_16.ppm)
echo "embree process CPU: 1 spp $e1 s, $ref spp $eref s, $en spp $eeq s, 16 spp $e16 s; per spp $e_per s"

have_cycles=1
command -v blender >/dev/null 2>&1 || have_cycles=0
if [ "$have_cycles" = 1 ]; then
  echo "== Cycles (Blender 3.4)"
  cyc() {  # SPP SEED OUT.exr -> the script's "cycles:" line
    blender -b --factory-startup --python "$here/cycles_anchor.py" -- --dir "$out" --spp "$1" --seed "$2" \
      --threads 2 --out "$3" 2>&1 | grep '^cycles:'
  }
  cref=$(cyc "$ref" 7 "$out/cycles_ref.exr"); c1=$(cyc 1 1 "$out/cycles_1.exr")
  c_per=$(echo "$(field "$cref" cpu_s) $(field "$c1" cpu_s) $ref" | awk '{printf "%.4f", ($1 - $2) / ($3 - 1)}')
  cn=$(echo "$T $c_per" | awk '{n = int($1 / $2 + 0.5); print n < 1 ? 1 : n}')
  ceq=$(cyc "$cn" 1 "$out/cycles_eq.exr")
  c16=$(cyc 16 1 "$out/cycles_16.exr")
  echo "$cref"; echo "$c1"; echo "$ceq"; echo "$c16"
  echo "cycles CPU per spp $c_per s (render call, $ref vs 1 spp)"
else
  echo "== Cycles: SKIPPED (blender not found; Debian 12: apt-get install -y blender)"
fi

echo "== noise (relative RMSE = RMSE / mean of the renderer's own $ref-spp reference)"
echo "-- at equal time (budget $T CPU s)"
f=$(rel "$out/ours_16.exr" "$out/ours_ref.exr"); g=$(rel "$out/ours_16.exr" "$out/ours_ref.exr" --8bit)
row iamatree 16 "$T" "$f" "$(fix "$f" "$ref" 16 1)" "$g" "$(fix "$g" "$ref" 16 1)" "$(nw "$out/ours_16.exr" "$out/ours_ref.exr" --8bit)"
g=$(rel "$out/embree_eq.ppm" "$out/embree_ref.ppm" --8bit)
row embree-tutorial "$en" "$(echo "$en $e_per" | awk '{printf "%.3f", $1 * $2}')" - - "$g" "$(fix "$g" "$ref" "$en" -1)" "$(nw "$out/embree_eq.ppm" "$out/embree_ref.ppm" --8bit)"
if [ "$have_cycles" = 1 ]; then
  f=$(rel "$out/cycles_eq.exr" "$out/cycles_ref.exr"); g=$(rel "$out/cycles_eq.exr" "$out/cycles_ref.exr" --8bit)
  row cycles "$cn" "$(echo "$cn $c_per" | awk '{printf "%.3f", $1 * $2}')" "$f" "$(fix "$f" "$ref" "$cn" 1)" "$g" "$(fix "$g" "$ref" "$cn" 1)" "$(nw "$out/cycles_eq.exr" "$out/cycles_ref.exr" --8bit)"
fi
echo "-- at equal samples (16 spp)"
g=$(rel "$out/embree_16.ppm" "$out/embree_ref.ppm" --8bit)
row embree-tutorial 16 "$e16" - - "$g" "$(fix "$g" "$ref" 16 -1)" "$(nw "$out/embree_16.ppm" "$out/embree_ref.ppm" --8bit)"
if [ "$have_cycles" = 1 ]; then
  f=$(rel "$out/cycles_16.exr" "$out/cycles_ref.exr"); g=$(rel "$out/cycles_16.exr" "$out/cycles_ref.exr" --8bit)
  row cycles 16 "$(field "$c16" cpu_s)" "$f" "$(fix "$f" "$ref" 16 1)" "$g" "$(fix "$g" "$ref" 16 1)" "$(nw "$out/cycles_16.exr" "$out/cycles_ref.exr" --8bit)"
fi
echo "(CPU column: ours = budget T; others = n x their per-spp CPU; at equal samples: Embree whole process, Cycles render call)"
