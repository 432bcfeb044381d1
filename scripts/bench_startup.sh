#!/usr/bin/env bash
# Start-up time of commands that read no video, against a baseline measured in
# the same run: the same command with the video module (libkeyanim_video.so,
# OpenCV and its video stack) preloaded, which is what every command paid
# when the plugin linked OpenCV directly. Prints the median of N runs (default
# 11) of each, in seconds, and the ratio. Target: <= 0.05 s for `--help` and
# `rig info` (issue: hardening, long clips and speed).
#   scripts/bench_startup.sh [N]      (after scripts/build.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
N=${1:-11}
exe=$BUILD_DIR/keyanim
module=$BUILD_DIR/libkeyanim_video.so
rig=assets/rigs/horse_breed/horse_breed.glb
for f in "$exe" "$module" "$rig"; do
  [[ -e $f ]] || { echo "bench_startup: $f: missing (run scripts/build.sh first)" >&2; exit 1; }
done

# The median wall time of N runs of "$@", seconds.
median() {
  local times=()
  for ((i = 0; i < N; ++i)); do
    local t0 t1
    t0=$(date +%s%N)
    "$@" >/dev/null 2>&1
    t1=$(date +%s%N)
    times+=($(((t1 - t0) / 1000)))
  done
  printf '%s\n' "${times[@]}" | sort -n | awk '{a[NR]=$1} END {printf "%.4f", a[int((NR+1)/2)]/1e6}'
}

printf '%-28s %10s %14s %7s\n' command "median s" "preloaded s" ratio
for cmd in "--help" "rig info $rig" "keys --help"; do
  # shellcheck disable=SC2086
  lazy=$(median "$exe" $cmd)
  # shellcheck disable=SC2086
  eager=$(median env LD_PRELOAD="$PWD/$module" "$exe" $cmd)
  printf '%-28s %10s %14s %7.2f\n' "${cmd%% assets*}" "$lazy" "$eager" "$(echo "$lazy / $eager" | bc -l)"
done
echo "load: $(cut -d' ' -f1-3 /proc/loadavg) (N = $N)"
