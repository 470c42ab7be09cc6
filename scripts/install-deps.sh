#!/usr/bin/env bash
# Installs the Debian 12 packages meshless-fem needs, only those missing (sudo only when not root).
# `install-deps.sh viewer`: only what building and running the viewer needs, without the test suite's
# GoogleTest, Xvfb/xauth and clang (fuzzers); no argument: everything the tests need; `bench`: that
# and CalculiX (calculix-ccx, the report's reference solver) and python3-vtk9 (the shared tools
# that read exported .vtu files).
set -euo pipefail
packages=(cmake g++ make pkg-config libglfw3-dev libglew-dev libglm-dev libimgui-dev libtet1.5-dev
  libegl-dev libgl1-mesa-dri libegl-mesa0 libstb-dev nlohmann-json3-dev libeigen3-dev
  libtinyxml2-dev zlib1g-dev)
case "${1:-all}" in
  all) packages+=(libgtest-dev xvfb xauth clang libclang-rt-14-dev) ;;
  bench) packages+=(libgtest-dev xvfb xauth clang libclang-rt-14-dev calculix-ccx python3-vtk9) ;;
  viewer) ;;
  *) echo "usage: install-deps.sh [viewer|bench]" >&2; exit 2 ;;
esac
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "meshless-fem: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
