#!/usr/bin/env bash
# Peak memory and time of the long-clip stages of `run`, at 1,000 and 10,000
# frames (issue 13, "long clips"): a fixed-camera clip looped and a pan clip
# played back and forth (scripts/make_long_clip.sh), each through
# `keyanim silhouettes` and `keyanim analyze` with the options `run` uses
# (every component up to 2,000 frames, the energy cut with >= 24 past it).
#
#   scripts/long_clip_memory.sh KEYANIM [DATA_DIR] [WORK_DIR]
#
# Prints one line per clip, size and stage: peak RSS (/usr/bin/time -v,
# "Maximum resident set size"), wall and user time. The clips (~0.25 GB) and
# outputs go to WORK_DIR (default: a fresh folder under /tmp). Past 2,000
# frames analyze's PCA reads the 8-bit silhouettes a block of rows at a time
# (core FrameRows), so its memory grows only by the silhouettes' bytes
# (4,608 a frame), a packed copy of the bytes of the pixels that vary (q a
# frame, q <= 4,608), the frame names and the n x nv trajectories (raw and
# filtered, 16 nv bytes a frame): 167-183 MB at 10,000 frames, below the dense
# path's ~190-210 MB at 1,000 (its n x p and n x n doubles are bounded by
# the 2,000-frame cap).
# Say the load (uptime) with any figure: the machine's cores are shared.
set -euo pipefail
[[ $# -ge 1 ]] || { echo "usage: $0 KEYANIM [DATA_DIR] [WORK_DIR]" >&2; exit 2; }
KA=$(realpath "$1")
DATA=$(realpath "${2:-${KEYANIM_DATA_DIR:-$(dirname "$0")/../../shared/data}}")
WORK=${3:-$(mktemp -d /tmp/keyanim_long.XXXXXX)}
mkdir -p "$WORK"
MAKE="$(dirname "$0")/make_long_clip.sh"
echo "load: $(uptime)"

measure() {  # LABEL COMMAND...: one line from /usr/bin/time -v
  local label=$1 log="$WORK/time.log"
  shift
  /usr/bin/time -v "$@" >/dev/null 2>"$log" || { echo "$label: failed: $(tail -n 3 "$log")" >&2; return 1; }
  printf "%-34s rss %7d KB  wall %8s  user %6s s\n" "$label" \
    "$(grep -oP 'Maximum resident set size \(kbytes\): \K\d+' "$log")" \
    "$(grep -oP 'Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): \K.*' "$log")" \
    "$(grep -oP 'User time \(seconds\): \K.*' "$log")"
}

for spec in horse_breed_gallop_static:loop horse_breed_gallop_pan:pingpong; do
  clip=${spec%%:*} mode=${spec##*:}
  for n in 1000 10000; do
    dir="$WORK/${clip}_$n"
    [[ -f "$dir/clip.mp4" ]] || "$MAKE" "$DATA/clips/$clip" "$n" "$dir" "$mode" >/dev/null
    rm -rf "$dir/out"
    measure "$clip x$n silhouettes" "$KA" -q silhouettes "$dir/clip.mp4" --out "$dir/out"
    if ((n <= 2000)); then pca=(--energy 1); else pca=(--min-components 24); fi
    measure "$clip x$n analyze" "$KA" -q analyze "$dir/out" --out "$dir/model.json" "${pca[@]}"
  done
done
