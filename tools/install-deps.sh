#!/usr/bin/env bash
# Installs the Debian 12 packages Mensura needs, only those missing (idempotent).
# Usage: tools/install-deps.sh build|test
set -euo pipefail

build_packages=(cmake ninja-build g++ pkg-config
  qt6-base-dev libqt6opengl6-dev libvtk9-dev libeigen3-dev libopenmesh-dev liblbfgspp-dev zlib1g-dev
  libtinygltf-dev
  libx11-dev libgl1-mesa-dri xvfb xauth librsvg2-bin)
# The test suite also fuzzes (clang + libFuzzer), builds the .deb and validates it, and reads
# exported meshes back with another program (assimp).
test_packages=(clang libclang-rt-14-dev dpkg-dev file lintian desktop-file-utils appstream
  assimp-utils)

wanted=("${build_packages[@]}")
[ "${1:-build}" = test ] && wanted+=("${test_packages[@]}")

missing=()
for p in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "Installing missing packages: ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
"${sudo_cmd[@]}" apt-get update
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
