#!/usr/bin/env bash
# Quick start 1: install what is missing, build Release, run the main job on the embedded
# default (the paper's Figure 1: five trees driven by the five demo performances) into output/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
bash tools/build.sh release
./build/release/bin/iamatree render "$@"
