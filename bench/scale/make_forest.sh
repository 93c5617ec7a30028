#!/usr/bin/env bash
# A forest scene for the scale figures (docs/PERFORMANCE.md "Scale"): N trees on a grid, each
# driven by one of the five demo performances synthesised at SECONDS s (`iamatree synth`,
# seeds 1-5), calibrated over the scene (the paper's rule). Not a scene of scenes/: bench only.
# usage: bench/scale/make_forest.sh IAMATREE OUT_DIR SECONDS N...   -> OUT_DIR/forest-N.toml
set -euo pipefail
bin=$1 out=$2 seconds=$3
shift 3
mkdir -p "$out"
emotions=(happy cool neutral stressed sad)
for i in 0 1 2 3 4; do
    e=${emotions[$i]}
    m="$out/$e-${seconds}s.bvh"
    [[ -f $m ]] || "$bin" synth --emotion "$e" --seconds "$seconds" --seed $((i + 1)) -o "$m" >/dev/null
done
for n in "$@"; do
    scene="$out/forest-$n.toml"
    {
        echo "# $n trees x ${seconds} s (bench/scale/make_forest.sh)"
        echo 'output = "forest.exr"'
        for ((t = 0; t < n; t++)); do
            e=${emotions[$((t % 5))]}
            echo "[[tree]]"
            echo "name = \"t$t\""
            echo "motion = \"$e-${seconds}s.bvh\""
            echo "calibration = \"scene\""
            echo "position = [$(((t % 20) * 2)).0, $(((t / 20) * 2)).0, 0.0]"
            echo "seed = $((t + 1))"
        done
        echo "[camera]"
        echo "position = [19.0, -30.0, 8.0]"
        echo "look_at = [19.0, 10.0, 1.0]"
    } >"$scene"
done
