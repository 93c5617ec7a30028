#!/bin/bash
# Farm overhead per task on the private single-node Slurm of tests/farm/slurm_cluster.sh
# (docs/PERFORMANCE.md "Farm"). The same N one-frame render tasks (a 32x24, 1 spp sky, so the work
# is mostly process start and scene load) run twice:
#   anchor: one after the other in this shell                           -> local_s
#   farm:   as an sbatch --array of N tasks, 1 CPU each, submit -> queue empty -> slurm_s
# overhead per task = (slurm_s * CPUs - local_s) / N: CPU-slot seconds a task costs beyond its work
# (scheduling, launch, polling latency). Usage: slurm_overhead.sh IAMATREE [N=16]
set -uo pipefail
IAMATREE=$(readlink -f "$1")
N=${2:-16}
source "$(dirname "$(readlink -f "$0")")/../../tests/farm/slurm_cluster.sh"
trap slurm_cluster_stop EXIT
slurm_cluster_start || exit $?
W=$SLURM_CLUSTER_DIR/work
mkdir -p "$W"
cat >"$W/sky.toml" <<'TOML'
[camera]
position = [0, -3, 1]
look_at = [0, 0, 0.5]
[sun]
elevation_deg = 45
[render]
width = 32
height = 24
spp = 1
TOML
now() { date +%s.%N; }
t0=$(now)
for ((i = 0; i < N; i++)); do
  "$IAMATREE" -q render "$W/sky.toml" --frames "0-$((N - 1))" --chunk-size 1 --chunk-index "$i" \
    -o "$W/local/f.####.exr" --progress none --threads 1 >/dev/null || exit 1
done
local_s=$(echo "$(now) - $t0" | bc)
cat >"$W/task.sbatch" <<EOF2
#!/bin/bash
exec "$IAMATREE" -q render "$W/sky.toml" --frames 0-$((N - 1)) --chunk-size 1 -o "$W/farm/f.####.exr" --progress none
EOF2
t0=$(now)
job=$(sbatch --parsable --array=0-$((N - 1)) --cpus-per-task=1 --output="$W/%A_%a.log" "$W/task.sbatch")
while [ -n "$(squeue -h -j "${job%%;*}" 2>/dev/null)" ]; do sleep 0.05; done
slurm_s=$(echo "$(now) - $t0" | bc)
cpus=$(nproc)
done_frames=$(ls "$W"/farm/*.exr 2>/dev/null | wc -l)
[ "$done_frames" -eq "$N" ] || { echo "only $done_frames of $N tasks wrote their frame" >&2; exit 1; }
printf 'tasks %d, CPUs %d\nlocal (sequential) %.2f s = %.3f s/task\nslurm array       %.2f s wall\noverhead per task %.3f s of a CPU slot  (slurm_s*CPUs - local_s)/N\n' \
  "$N" "$cpus" "$local_s" "$(echo "$local_s / $N" | bc -l)" "$slurm_s" \
  "$(echo "($slurm_s * $cpus - $local_s) / $N" | bc -l)"
