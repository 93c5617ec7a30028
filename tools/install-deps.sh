#!/usr/bin/env bash
# Installs the Debian 12 packages iamatree needs to build, test and run (as root, or via sudo).
# Only what is missing is installed; a machine that has everything is left alone.
set -euo pipefail
packages=(
  cmake g++ ninja-build pkg-config git
  libembree-dev embree-tools libopenimageio-dev openimageio-tools libopenexr-dev
  libglm-dev libtbb-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev   # libFuzzer targets
  clang-format               # tools/check-format.sh (run by run-tests.sh)
  gnuplot-nox                # analyze --plot
  ffmpeg                     # clip (H.264, ProRes) and its ffprobe checks
  slurm-wlm munge            # tests/farm: the Slurm round trip on a private single-node cluster
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q -o DPkg::Lock::Timeout=600
$SUDO apt-get install -y -q -o DPkg::Lock::Timeout=600 "${missing[@]}"
