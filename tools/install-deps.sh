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
  fonts-dejavu-core          # compare: labels drawn in the mosaics (OIIO render_text)
  gnuplot-nox                # analyze --plot, study analyze
  libcpp-httplib-dev         # study serve (header-only HTTP server)
  ffmpeg                     # clip, study make; ffprobe checks clips
  # render --renderer raster: EGL/OSMesa/GL headers to build (the libraries are opened at run
  # time), Mesa's EGL vendor and llvmpipe to run (libgbm1 comes with libegl-mesa0)
  libegl-dev libgl-dev libosmesa6-dev libegl-mesa0 libgl1-mesa-dri
  libopencolorio-dev opencolorio-tools  # render.view = "ocio:VIEW" (OIIO ColorConfig); ociocheck
  slurm-wlm munge            # tests/farm: the Slurm round trip on a private single-node cluster
)
# Installed without recommends (on Debian 12, chromium's recommends are ~130 packages
# pulling in systemd, udev, avahi and cups helpers; without them, 25).
no_recommends=(
  chromium                   # the study browser test (headless, driven by playwright-core)
)
# node + npm for the study browser test (npm playwright-core, no browser download): Debian's,
# unless a node with npm is already there (NodeSource's nodejs provides and conflicts with npm).
command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
missing_nr=()
for p in "${no_recommends[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing_nr+=("$p")
done
if [ ${#missing[@]} -eq 0 ] && [ ${#missing_nr[@]} -eq 0 ]; then
  echo "install-deps: all $(( ${#packages[@]} + ${#no_recommends[@]} )) packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]} ${missing_nr[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q -o DPkg::Lock::Timeout=600
if [ ${#missing[@]} -gt 0 ]; then
  $SUDO apt-get install -y -q -o DPkg::Lock::Timeout=600 "${missing[@]}"
fi
if [ ${#missing_nr[@]} -gt 0 ]; then
  $SUDO apt-get install -y -q --no-install-recommends -o DPkg::Lock::Timeout=600 "${missing_nr[@]}"
fi
