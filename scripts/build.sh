#!/usr/bin/env bash
# Configures and builds keyanim into ${BUILD_DIR:-build} (Release, Ninja).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release ${KEYANIM_DATA_DIR:+-DKEYANIM_DATA_DIR="$KEYANIM_DATA_DIR"} "$@"
cmake --build "$BUILD_DIR" -j"$(nproc)"
