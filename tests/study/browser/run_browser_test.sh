#!/usr/bin/env bash
# CTest driver of the rating page's browser test (tests/study/browser/e2e.mjs).
# Usage: run_browser_test.sh IAMATREE_BINARY SOURCE_DIR WORK_DIR
# Exit 77 (CTest "skipped") with a message when chromium, node/npm, ffmpeg or the npm package
# are unavailable. The clips are tiny real H.264 files made here with ffmpeg (testsrc), put in
# place of the clips of a study made with `study make --no-render`.
set -euo pipefail
bin=$1 src=$2 work=$3
skip() { echo "SKIPPED: $*"; exit 77; }
[ -x /usr/bin/chromium ] || skip "no /usr/bin/chromium (apt-get install -y --no-install-recommends chromium)"
command -v node >/dev/null || skip "no node"
command -v npm >/dev/null || skip "no npm"
command -v ffmpeg >/dev/null || skip "no ffmpeg"

# playwright-core in the build tree, never in the repository; no browser download.
mkdir -p "$work/npm"
cp "$src/tests/study/browser/package.json" "$src/tests/study/browser/package-lock.json" "$work/npm/"
if [ ! -d "$work/npm/node_modules/playwright-core" ]; then
  (cd "$work/npm" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --silent) \
    || skip "npm ci of playwright-core failed (no registry access?)"
fi
cp "$src/tests/study/browser/e2e.mjs" "$work/npm/"

study=$work/study
rm -rf "$study" "$work/in"
mkdir -p "$work/in"
for f in base.toml happy.bvh sad.bvh; do echo "$f" > "$work/in/$f"; done
cat > "$work/in/study.toml" <<'TOML'
title = "browser test study"
seed = 3
participants = 2
[render]
scene = "base.toml"
fps = 10
[[motion]]
emotion = "happy"
motion = "happy.bvh"
[[motion]]
emotion = "sad"
motion = "sad.bvh"
[[chunk]]
name = "incantations"
start_s = 0
end_s = 1
[[chunk]]
name = "showing-the-result"
start_s = 1
end_s = 2
[[chunk]]
name = "final-bow"
start_s = 2
end_s = 3
[[condition]]
name = "path"
[practice]
emotion = "sad"
chunk = "final-bow"
condition = "path"
TOML
"$bin" study make "$work/in/study.toml" -o "$study" --no-render > /dev/null
for i in 01 02 03 04 05 06; do
  ffmpeg -loglevel error -y -f lavfi -i "testsrc=size=160x90:rate=10" -t 1 \
    -vf "drawtext=text=$i:fontsize=30:x=10:y=10" -c:v libx264 -pix_fmt yuv420p \
    -movflags +faststart "$study/clips/s$i.mp4" 2>/dev/null \
  || ffmpeg -loglevel error -y -f lavfi -i "testsrc=size=160x90:rate=10" -t 1 \
       -c:v libx264 -pix_fmt yuv420p -movflags +faststart "$study/clips/s$i.mp4"
done

out=$work/serve.out
"$bin" study serve "$study" --port 0 > "$out" &
server=$!
trap 'kill $server 2>/dev/null || true' EXIT
port=""
for _ in $(seq 1 100); do
  port=$(sed -n 's|.*http://127.0.0.1:\([0-9]*\)/.*|\1|p' "$out" | head -1)
  [ -n "$port" ] && break
  sleep 0.1
done
[ -n "$port" ] || { echo "study serve did not start"; exit 1; }
(cd "$work/npm" && node e2e.mjs "http://127.0.0.1:$port" "$study")
kill -TERM $server
wait $server
trap - EXIT
echo "study serve stopped cleanly"
