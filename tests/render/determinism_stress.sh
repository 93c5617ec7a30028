#!/usr/bin/env bash
# Determinism under load (issue #13): the same frame rendered 50 times — 1, 2 and 4 threads in
# turn, runs seconds apart — while a busy loop holds the other core, must give byte-identical
# EXR and PNG files every time. The busy loop is stopped by PID whatever happens.
# Usage: determinism_stress.sh IAMATREE SOURCE_DIR [REPETITIONS]
set -euo pipefail
B=$1
SRC=$2
N=${3:-50}
W=$(mktemp -d)
busy=""
cleanup() {
  [ -n "$busy" ] && kill "$busy" 2>/dev/null || true
  rm -rf "$W"
}
trap cleanup EXIT
cat > "$W/s.toml" <<TOML
[[tree]]
motion = "$SRC/motions/stressed.bvh"
[render]
width = 96
height = 54
spp = 4
TOML
"$B" -q simulate "$W/s.toml" -o "$W/s.cache"
( while :; do :; done ) &
busy=$!
threads=(1 2 4)
for ((i = 0; i < N; i++)); do
  t=${threads[$((i % 3))]}
  "$B" -q render "$W/s.toml" --cache "$W/s.cache" --frames 300 --threads "$t" \
    -o "$W/run$i.exr" --progress none > /dev/null
  if [ "$i" -gt 0 ]; then
    cmp -s "$W/run0.exr" "$W/run$i.exr" || { echo "FAIL: run $i (threads $t): EXR bytes differ"; exit 1; }
    cmp -s "$W/run0.png" "$W/run$i.png" || { echo "FAIL: run $i (threads $t): PNG bytes differ"; exit 1; }
    rm -f "$W/run$i.exr" "$W/run$i.png"
  fi
done
echo "PASS: $N renders (threads 1/2/4, other core busy) byte-identical"
