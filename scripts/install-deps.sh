#!/usr/bin/env bash
# Installs the Debian 12 packages meshless-fem needs, only those missing (sudo only when not root).
set -euo pipefail
packages=(cmake g++ make pkg-config libglfw3-dev libglew-dev libglm-dev libimgui-dev libtet1.5-dev
  libegl-dev libgl1-mesa-dri libegl-mesa0 libgtest-dev libstb-dev nlohmann-json3-dev libeigen3-dev
  libtinyxml2-dev zlib1g-dev xvfb xauth clang libclang-rt-14-dev)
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
