#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (-fsanitize=fuzzer,address,undefined) and runs each
# for SECONDS (default 60) on its seed corpus. Any crash, leak or timeout fails the script.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
cmake -S . -B build/fuzz -G Ninja -DIAT_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang >/dev/null
cmake --build build/fuzz -j "$(nproc)"
shopt -s nullglob
targets=(build/fuzz/fuzz/fuzz_*)
if [ ${#targets[@]} -eq 0 ]; then
  echo "fuzz: no fuzz targets built yet"
  exit 0
fi
for t in "${targets[@]}"; do
  name=$(basename "$t")
  corpus_seed="tests/fuzz/corpus/${name#fuzz_}"
  work="build/fuzz/corpus-$name"
  mkdir -p "$work"
  # Real captures from ../shared seed the corpus in place when present (never copied into the repo).
  extra=()
  case "$name" in
    fuzz_bvh) [ -d ../shared/motions/bandai ] && extra+=(../shared/motions/bandai) ;;
    fuzz_c3d) [ -d ../shared/motions/c3d ] && extra+=(../shared/motions/c3d) ;;
  esac
  echo "fuzz: $name for ${seconds}s (seed corpus $corpus_seed)"
  "$t" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 -print_final_stats=1 \
       "$work" "$corpus_seed" "${extra[@]}" 2>&1 | tail -n 12
  # libFuzzer exits non-zero on a crash; pipefail carries it.
done
echo "fuzz: all targets ran ${seconds}s without a crash"
