#!/usr/bin/env bash
# Runs every benchmark of an existing build (scripts/build.sh first) and prints
# medians; speed targets are judged here, never in unit tests.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
for b in "$BUILD_DIR"/tests/bench/*_bench; do
  echo "== $(basename "$b")"
  "$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true "$@"
done
