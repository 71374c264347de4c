#!/usr/bin/env bash
# Installs illum's build and test dependencies from Debian 12 packages (with --fuzz, also clang and its
# libFuzzer runtime for tools/fuzz.sh). Idempotent: packages already present are skipped, so a second run
# costs one dpkg query.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libglfw3-dev libglm-dev libopenimageio-dev libtinygltf-dev nlohmann-json3-dev libstb-dev libfmt-dev libimgui-dev
  zlib1g-dev
  libosmesa6-dev libegl-dev libegl-mesa0 libglx-mesa0 libgl1-mesa-dri
  python3-glad libgtest-dev
  xvfb xauth python3-matplotlib clang-format-14
)
[ "${1:-}" = "--fuzz" ] && packages+=(clang libclang-rt-14-dev)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
echo "illum: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
