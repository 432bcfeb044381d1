#!/usr/bin/env bash
# The test command: installs dependencies, builds from scratch, runs every test.
# Tests that need ../shared/data (or KEYANIM_DATA_DIR) are reported as skipped
# by ctest when it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
export BUILD_DIR=${BUILD_DIR:-build}
rm -rf "$BUILD_DIR"
./scripts/build.sh
cd "$BUILD_DIR"
ctest --output-on-failure -j"$(nproc)" --timeout 900
