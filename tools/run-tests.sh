#!/usr/bin/env bash
# Quick start 2 (and CI): install what is missing, check the formatting, build, run the whole
# test suite, then the libFuzzer targets for at least 60 s each.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
bash tools/check-format.sh   # a formatting diff in src/, tests/ or bench/ fails the run
bash tools/build.sh release
ctest --test-dir build/release --output-on-failure -j "$(nproc)" --timeout 900
bash tools/fuzz.sh "${IAT_FUZZ_SECONDS:-60}"
