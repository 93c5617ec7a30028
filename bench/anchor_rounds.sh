#!/bin/sh
# The anchor ratio of docs/PERFORMANCE.md ("Path tracer") from several alternating rounds of
# bench/render_anchor.sh (ours, then Embree's pathtracer tutorial, on the same frame), because one
# round's ratio swings by +-15 % on a shared 2-core VM. Prints each round's CPU seconds per frame
# and ratio, then the ratio of the means and the median of the per-round ratios.
#   usage: bench/anchor_rounds.sh BUILD_DIR [ROUNDS]      (default 5 rounds; ~25 s each)
set -eu
build=${1:-build/release}
rounds=${2:-5}
here=$(cd "$(dirname "$0")" && pwd)
echo "date: $(date -u '+%Y-%m-%d %H:%M UTC'); $(nproc) CPUs; $rounds rounds"
i=1
while [ "$i" -le "$rounds" ]; do
  load=$(cut -d' ' -f1 /proc/loadavg)
  out=$("$here/render_anchor.sh" "$build")
  ours=$(echo "$out" | sed -n 's/.*CPU \([0-9.]*\) s\/frame.*/\1/p')
  tut=$(echo "$out" | sed -n 's/^embree pathtracer CPU per frame: \([0-9.]*\) s/\1/p')
  echo "round $i load $load iamatree $ours tutorial $tut"
  i=$((i + 1))
done | awk '
  { ours[NR] = $6; tut[NR] = $8; r[NR] = $6 / $8; so += $6; st += $8
    printf "%s: ours/tutorial %.3f\n", $0, r[NR]; fflush() }
  END {
    n = NR; for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (r[j] < r[i]) { t = r[i]; r[i] = r[j]; r[j] = t }
    med = n % 2 ? r[(n + 1) / 2] : (r[n / 2] + r[n / 2 + 1]) / 2
    printf "iamatree mean %.3f CPU s/frame, tutorial mean %.3f: ratio of means %.3f, median ratio %.3f (min %.3f, max %.3f)\n",
      so / n, st / n, so / st, med, r[1], r[n] }'
