#!/usr/bin/env bash
# Installs the Debian 12 packages the testbed builds and runs with. Skips the
# network entirely when everything is already there. `install_deps.sh
# sanitize` adds what scripts/sanitize.sh and scripts/fuzz.sh need (Clang and
# its sanitizer and libFuzzer runtimes); `install_deps.sh container` what the
# container image's build and check need (scripts/container.sh).
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config
  libmujoco-dev libqhull-dev            # MuJoCo 2.2 (its CMake target needs qhull)
  libeigen3-dev
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libode-dev
  libfcl-dev libceres-dev
  libosmesa6-dev libpng-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  liburdfdom-dev libtinyxml2-dev        # URDF in (urdfdom) and its element lines (tinyxml2)
  libgtest-dev libgmock-dev libbenchmark-dev
  slurm-wlm munge                       # the Slurm integration test (tests/slurm/) runs a real one
  libjs-chart.js                        # the report page's plots (copied beside each index.html)
  chromium                              # the report page's browser test (tests/browser/)
  ffmpeg                                # run --video (DIR/video.mp4) and its test (tests/video/)
)
case "${1:-}" in
  sanitize) packages+=(clang-14 libclang-rt-14-dev) ;;
  container) packages+=(podman runc debootstrap) ;;  # scripts/container.sh, ctest --preset container
esac

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install_deps: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
