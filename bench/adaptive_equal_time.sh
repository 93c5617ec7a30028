#!/bin/sh
# Adaptive sampling at equal time (docs/PERFORMANCE.md, "Adaptive sampling"): scenes/figure1.toml
# (frame 300) rendered with fixed spp and with render.noise_threshold, each image's relative RMSE
# against a high-spp reference of another seed, plotted against CPU time.
#   usage: bench/adaptive_equal_time.sh BUILD_DIR [RES]    (RES default 320x180; REF_SPP=1024)
# CPU = user + sys of the whole `iamatree render` process minus that of a 1-spp render of the same
# frame (loading, simulation, BVH and writing cancel out): the CPU of the samples. The machine is
# shared, so CPU time, not wall time, and the runs of both kinds alternate.
set -eu
build=${1:-build/release}
res=${2:-320x180}
ref=${REF_SPP:-1024}
bin=$build/bin/iamatree
out=$build/bench/adaptive
mkdir -p "$out"
echo "date: $(date -u '+%Y-%m-%d %H:%M UTC'); load average: $(cut -d' ' -f1-3 /proc/loadavg); $res, reference $ref spp"
# The simulation once, shared by every render (a cache, so no run pays for it).
"$bin" simulate scenes/figure1.toml -o "$out/figure1.cache" >/dev/null
cpu() {  # OUT.exr ARGS... -> process CPU seconds
  o=$1; shift
  /usr/bin/time -f "%U %S" "$bin" render scenes/figure1.toml --cache "$out/figure1.cache" --res "$res" \
    --threads 2 --progress none -o "$o" --stats-json "$o.json" "$@" 2>&1 >/dev/null | tail -n 1 | awk '{printf "%.3f", $1 + $2}'
}
field() { echo "$1" | tr ' ' '\n' | awk -v k="$2" 'p {print; exit} $0 == k {p = 1}'; }
rel() { field "$("$build/bench/image_rmse" "$1" "$out/ref.exr")" rel_rmse; }
# The same against the reference's PNG (the scene's view transform, 8 bits: what a viewer sees).
relpng() { p=${1%.exr}.png; field "$("$build/bench/image_rmse" "$p" "$out/ref.png")" rel_rmse; }
# Rays traced (the stats JSON): a cost that does not depend on the machine's load.
rays() { awk -F: '/"rays"/ {gsub(/[ ,]/, "", $2); print $2; exit}' "$1.json"; }
meanspp() { awk -F: '/"mean_spp"/ {gsub(/[ ,]/, "", $2); printf "%.1f", $2; exit}' "$1.json"; }
base=$(cpu "$out/one.exr" --spp 1 --seed 2)
refcpu=$(cpu "$out/ref.exr" --spp "$ref" --seed 1)
echo "1-spp run: $base CPU s; reference: $refcpu CPU s"
printf "%-28s %8s %10s %10s %10s %10s\n" "run" "mean spp" "rays" "CPU s" "rel RMSE" "PNG"
for pair in "16 0.1" "32 0.05" "48 0.03" "96 0.02" "192 0.01"; do
  n=${pair% *}; t=${pair#* }
  c=$(cpu "$out/fixed_$n.exr" --spp "$n" --seed 2)
  printf "%-28s %8s %10s %10s %10s %10s\n" "fixed $n spp" "$n" "$(rays "$out/fixed_$n.exr")" \
    "$(echo "$c $base" | awk '{printf "%.2f", $1 - $2}')" "$(rel "$out/fixed_$n.exr")" "$(relpng "$out/fixed_$n.exr")"
  c=$(cpu "$out/adaptive_$t.exr" --spp 512 --noise-threshold "$t" --min-spp 16 --seed 2)
  printf "%-28s %8s %10s %10s %10s %10s\n" "threshold $t (16..512 spp)" "$(meanspp "$out/adaptive_$t.exr")" \
    "$(rays "$out/adaptive_$t.exr")" "$(echo "$c $base" | awk '{printf "%.2f", $1 - $2}')" \
    "$(rel "$out/adaptive_$t.exr")" "$(relpng "$out/adaptive_$t.exr")"
done
