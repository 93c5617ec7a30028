#!/usr/bin/env bash
# Installs the npm package ssim.js 3.5.0 into DIR/node_modules for the SSIM reference test
# (tests/image/ssim_reference_test.cpp, run as a CTest fixture). Never fails the build: without
# node/npm or the registry it says so and exits 0, and the test then skips with that reason.
set -uo pipefail
dir=${1:?usage: install-ssim-js.sh DIR}
if [ -f "$dir/node_modules/ssim.js/package.json" ] &&
   grep -q '"version": "3.5.0"' "$dir/node_modules/ssim.js/package.json"; then
  echo "install-ssim-js: ssim.js 3.5.0 already in $dir"
  exit 0
fi
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "install-ssim-js: node or npm not found; the SSIM reference test will skip"
  exit 0
fi
mkdir -p "$dir"
if timeout 300 npm install --no-save --no-audit --no-fund --prefix "$dir" ssim.js@3.5.0; then
  echo "install-ssim-js: installed ssim.js 3.5.0 in $dir"
else
  echo "install-ssim-js: npm install failed (offline?); the SSIM reference test will skip"
fi
exit 0
