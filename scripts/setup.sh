#!/usr/bin/env bash
# Installs every build and test dependency from Debian's archive (run as root).
# Safe to re-run: apt-get skips what is already installed.
set -euo pipefail
PACKAGES=(
  cmake ninja-build g++ pkg-config python3-glad
  libeigen3-dev libassimp-dev libopencv-dev libglfw3-dev libglm-dev libimgui-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
  libcli11-dev nlohmann-json3-dev libspdlog-dev libfmt-dev libtinygltf-dev libspectra-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang-14 libclang-rt-14-dev  # libFuzzer + ASan/UBSan runtimes (tests/fuzz, scripts/fuzz_smoke.sh)
  xvfb xauth
  chromium  # headless test of keyanim report (tests/cli/cycles.cmake)
  blender python3-numpy  # headless test of the Blender add-on (its glTF importer needs numpy)
  slurm-wlm munge  # examples/export_clips.sh --slurm, tested on a local single-node Slurm
  jq  # JSON checks in tests/cli/scripts/*.sh
  ffmpeg  # scripts/make_long_clip.sh (the long-clip checks of scripts/long_clip_memory.sh)
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  AS_ROOT=()
  if [[ $(id -u) -ne 0 ]]; then
    # A user with sudo gets asked once; without either, say what is missing.
    if command -v sudo >/dev/null; then
      AS_ROOT=(sudo DEBIAN_FRONTEND=noninteractive)
    else
      echo "setup.sh: need root (or sudo) to install: ${missing[*]}" >&2
      exit 1
    fi
  fi
  echo "setup.sh: installing ${#missing[@]} Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  "${AS_ROOT[@]}" apt-get update -qq
  "${AS_ROOT[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
