#!/usr/bin/env bash
# Installs the Debian 12 packages Phonoscope builds, tests and runs with.
# Idempotent: installs only what is missing, and says nothing when all are present.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git python3
  libeigen3-dev libceres-dev libglm-dev libopenmesh-dev libtinygltf-dev libtinyobjloader-dev
  libsndfile1-dev libfftw3-dev libsoxr-dev
  libopencv-dev libdlib-dev libdlib-data
  libgtest-dev libgmock-dev libbenchmark-dev nlohmann-json3-dev libcli11-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libosmesa6-dev
  ffmpeg
  libpocketsphinx-dev libsphinxbase-dev pocketsphinx-en-us pocketsphinx-testdata
  espeak-ng libespeak-ng-dev
  libpng-dev libstb-dev libfreetype-dev fonts-dejavu-core
  nodejs $(command -v npm >/dev/null || echo npm)  # export tests: Khronos glTF validator (npm)
  clang libclang-rt-dev  # fuzz tests: libFuzzer, AddressSanitizer, UndefinedBehaviorSanitizer
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "Installing ${#missing[@]} Debian packages: ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
if [ "$(id -u)" -ne 0 ]; then sudo=sudo; else sudo=; fi
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
