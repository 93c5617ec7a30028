#!/bin/bash
# The farm round trip on a real scheduler (issue #13 deliverable 8; docs/FARM.md "Testing"):
# a private single-node Slurm (slurm_cluster.sh) runs `iamatree farm slurm --submit` for the 24
# frames of tests/data/scenes/farm_small.toml in 4 chunks; one chunk is cancelled mid-frame with
# scancel and the job set resubmitted, another is requeued mid-run (what pre-emption does). Asserts:
#   - no torn file and no temporary is ever left (after the kill and at the end);
#   - the requeued chunk ran again, skipped its finished frames and completed;
#   - the 24 frames equal frames rendered locally in one process: PNGs byte for byte, EXR pixels
#     with idiff (EXR bytes also differ in wall-clock/command-line metadata until the lead's
#     EXRs carry no wall-clock metadata, so their bytes must match too; IAT_FARM_STRICT_EXR_BYTES=0
#     relaxes that to pixels);
#   - the final set passes `iamatree check` (when this binary has `check`);
#   - the clip exists and ffprobe reports 24 frames, yuv420p and BT.709 tags.
# Usage: slurm_roundtrip_test.sh IAMATREE SOURCE_DIR WORK_ROOT. Exit 77 (CTest SKIP) only when
# Slurm/munge cannot be installed or started here.
set -uo pipefail
IAMATREE=$(readlink -f "$1")
SOURCE_DIR=$(readlink -f "$2")
WORK_ROOT=$3
HERE=$(dirname "$(readlink -f "$0")")
source "$HERE/slurm_cluster.sh"

fail() { echo "FAIL: $*" >&2; exit 1; }
step() { slurm_cluster_log "$*"; }

W=""
cleanup() {
  slurm_cluster_stop
  if [ -n "$W" ] && [ -z "${SLURM_CLUSTER_KEEP:-}" ]; then rm -rf "$W"; fi
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

slurm_cluster_start
rc=$?
if [ "$rc" -eq 77 ]; then exit 77; fi
[ "$rc" -eq 0 ] || fail "the cluster did not start"
T_CLUSTER=$(($(date +%s%N) - SLURM_CLUSTER_T0))

mkdir -p "$WORK_ROOT"
W=$(mktemp -d "$WORK_ROOT/farm-roundtrip.XXXXXX")
cp "$SOURCE_DIR/tests/data/scenes/farm_small.toml" "$W/"
"$IAMATREE" -q synth --emotion happy --seconds 2 -o "$W/farm_small.bvh" || fail "synth"
SCENE=$W/farm_small.toml

# The reference: all 24 frames in one local process (simulating in-process, no cache).
step "local reference render"
"$IAMATREE" -q render "$SCENE" --frames 0-23 -o "$W/local/f.####.exr" --progress none >/dev/null ||
  fail "local render"

# Only the farm's own helpers on the cluster: the binary is given by absolute path.
step "farm slurm --submit"
out=$("$IAMATREE" farm slurm "$SCENE" --frames 0-23 --chunk-size 6 -o "$W/farm/f.####.exr" \
  --job-dir "$W/job" --cpus-per-task 1 --submit) || fail "farm slurm --submit: $out"
echo "$out"
T_SUBMIT=$(date +%s%N)
ids=$(echo "$out" | grep -o 'simulate=.*')
eval "$(echo "$ids" | tr ' ' '\n' | sed 's/^/job_/')"
[ -n "${job_render:-}" ] && [ -n "${job_assemble:-}" ] || fail "no job ids in: $out"
for f in simulate.sbatch render.sbatch assemble.sbatch submit.sh; do
  bash -n "$W/job/$f" || fail "$f is not valid bash"
done

# Waits (at most 60 s) until chunk $1 has saved its first frame, so a signal now lands while
# later frames are in flight.
wait_first_frame() {
  local log=$W/job/logs/render_${job_render}_$1.log i
  step "waiting for chunk $1 to start rendering"
  for ((i = 0; i < 1200; i++)); do
    grep -q "Saved: .*\.png" "$log" 2>/dev/null && return 0
    sleep 0.05
  done
  fail "chunk $1 never saved a frame ($(cat "$log" 2>/dev/null))"
}

wait_first_frame 1
scancel "${job_render}_1" || fail "scancel"
step "cancelled chunk 1 (${job_render}_1)"

# Pre-emption: requeue chunk 2 in the middle of its run (Slurm sends SIGTERM, iamatree exits 143,
# the task runs again with the same index and skips the frames it had finished).
wait_first_frame 2
log2=$W/job/logs/render_${job_render}_2.log
scontrol requeue "${job_render}_2" || fail "scontrol requeue (did chunk 2 finish first?)"
step "requeued chunk 2 (${job_render}_2)"

wait_jobs() {  # until none of the given job ids is in the queue (at most $1 seconds)
  local limit=$1 i
  shift
  for ((i = 0; i < limit * 10; i++)); do
    if [ -z "$(squeue -h -j "$(IFS=,; echo "$*")" 2>/dev/null)" ]; then return 0; fi
    sleep 0.1
  done
  return 1
}
wait_jobs 300 "$job_render" "$job_assemble" || fail "the first submission did not leave the queue"
step "first submission left the queue"

no_torn_files() {  # every final file whole, no temporaries
  local tmp
  tmp=$(find "$W/farm" -name '*.tmp-*' 2>/dev/null)
  [ -z "$tmp" ] || fail "temporaries left behind: $tmp"
  # One iinfo process decodes every pixel of every file (OIIO takes ~0.7 s to start here).
  local files=("$W"/farm/*.exr "$W"/farm/*.png) report
  [ -e "${files[0]}" ] || return 0
  report=$(iinfo --stats "${files[@]}" 2>&1)
  if echo "$report" | grep -Eq "Error|unable to compute"; then
    fail "torn or unreadable file at a final path: $(echo "$report" | grep -E "Error|unable" | head -3)"
  fi
}
no_torn_files
chunk1=$(ls "$W"/farm/f.00{06,07,08,09,10,11}.exr 2>/dev/null | wc -l)
if [ "$chunk1" -eq 6 ]; then
  echo "NOTE: the cancel landed after chunk 1 had finished; the kill was not mid-frame" >&2
else
  echo "chunk 1 had $chunk1 of 6 frames when it was cancelled"
fi
[ ! -e "$W/job/clip.mp4" ] || fail "the clip was assembled although a chunk was cancelled"
state=$(scontrol show job -o "${job_render}_2" | grep -o 'JobState=[A-Z]*\|Restarts=[0-9]*\|ExitCode=[0-9:]*' | tr '\n' ' ')
echo "chunk 2 after the requeue: $state"
case "$state" in *JobState=COMPLETED*Restarts=1*ExitCode=0:0*) ;; *) fail "requeued chunk 2: $state" ;; esac
grep -q "Skipped:" "$log2" || fail "the requeued chunk 2 did not skip its finished frames: $(cat "$log2")"

# Resume: the same job set again; the cache is reused, finished frames are skipped.
step "resubmitting"
out2=$(bash "$W/job/submit.sh") || fail "resubmission: $out2"
echo "$out2"
eval "$(echo "$out2" | tr ' ' '\n' | sed 's/^/again_/')"
[ "$again_simulate" = skipped ] || fail "the resubmission simulated again"
wait_jobs 300 "$again_render" "$again_assemble" || fail "the resubmission did not finish"
T_DONE=$(date +%s%N)
step "resubmission left the queue"
for t in 0 1 2 3; do
  state=$(scontrol show job -o "${again_render}_$t" 2>/dev/null | grep -o 'JobState=[A-Z]* .*ExitCode=[0-9:]*')
  echo "$state" | grep -q 'JobState=COMPLETED.*ExitCode=0:0' || fail "task $t: $state"
done
state=$(scontrol show job -o "$again_assemble" | grep -o 'JobState=[A-Z]* .*ExitCode=[0-9:]*')
echo "$state" | grep -q 'JobState=COMPLETED.*ExitCode=0:0' ||
  fail "assemble: $state; $(cat "$W"/job/logs/assemble_*.log)"
grep -q "Skipped:" "$W/job/logs/render_${again_render}_0.log" || fail "chunk 0 did not skip its frames"
ls "$W"/job/stats/"${again_render}"_{0,1,2,3}.json >/dev/null || fail "per-task stats missing"

# Every frame, against the local reference.
no_torn_files
exr_bytes_same=0
pairs=()
for ((f = 0; f < 24; f++)); do
  n=$(printf %04d "$f")
  for ext in exr png; do
    [ -f "$W/farm/f.$n.$ext" ] || fail "frame $n.$ext missing"
  done
  cmp -s "$W/local/f.$n.png" "$W/farm/f.$n.png" || fail "PNG $n differs from the local render"
  if cmp -s "$W/local/f.$n.exr" "$W/farm/f.$n.exr"; then
    exr_bytes_same=$((exr_bytes_same + 1))
  else
    [ "${IAT_FARM_STRICT_EXR_BYTES:-1}" = 0 ] || fail "EXR $n bytes differ from the local render"
    pairs+=("$W/local/f.$n.exr" "$W/farm/f.$n.exr" --diff --pop --pop)
  fi
done
# Every channel of every pixel, exactly (one oiiotool process for all pairs).
if [ "${#pairs[@]}" -gt 0 ]; then
  diffs=$(oiiotool --fail 0 --warn 0 "${pairs[@]}" 2>&1) ||
    fail "EXR pixels differ from the local render: $(echo "$diffs" | grep -B1 FAIL | head -4)"
fi
echo "24 PNGs byte-identical; EXRs: $exr_bytes_same/24 byte-identical, all 24 pixel-identical (oiiotool --diff)"

# `check` is the lead's half of issue #13; before it is merged this binary has no such command.
if grep -Eq '^ +check +' <<<"$("$IAMATREE" --help)"; then
  "$IAMATREE" check "$W/farm/f.####.exr" --frames 0-23 --scene "$SCENE" || fail "iamatree check"
  echo "iamatree check: all 24 frames present and current"
else
  echo "NOTE: this binary has no 'iamatree check'; that assertion was not run" >&2
fi

clip=$W/job/clip.mp4
[ -s "$clip" ] || fail "no clip"
probe=$(ffprobe -v error -select_streams v:0 -count_frames -show_entries \
  stream=nb_read_frames,pix_fmt,color_space,color_primaries,color_transfer -of default=nw=1 "$clip")
echo "$probe"
for want in nb_read_frames=24 pix_fmt=yuv420p color_space=bt709 color_primaries=bt709 color_transfer=bt709; do
  echo "$probe" | grep -qx "$want" || fail "clip: expected $want"
done

printf 'PASS: farm round trip (cluster up in %.1f s; submit to clip, including the cancel and the resubmission, %.1f s)\n' \
  "${T_CLUSTER}e-9" "$((T_DONE - T_SUBMIT))e-9"
