#!/usr/bin/env bash
# Makes a long clip by looping a clip's frames, for the long-clip memory and
# speed checks (issue 13, "long clips"):
#
#   scripts/make_long_clip.sh CLIP_DIR FRAMES OUT_DIR [loop|pingpong]
#
# writes OUT_DIR/clip.mp4: CLIP_DIR/clip.mp4's frames 0, 1, ..., n-1, 0, 1, ...
# (loop, the default) or 0, ..., n-1, n-1, ..., 0, 0, 1, ... (pingpong) up to
# FRAMES frames, at the clip's frame rate. A panning camera needs pingpong:
# looped, it jumps back by the whole pan at every loop, which no frame-to-frame
# tracker follows (the offsets drift and the mosaic is wrong); played back and
# forth it moves continuously and stays within the clip's pan. It is encoded losslessly
# (x264 at qp 0, the source's yuv420p), so frame i decodes to exactly the
# source's frame i mod n: a looped clip's per-frame results can be compared
# with the short clip's. A background.png beside the source (a fixed-camera
# clip's clean plate) is copied beside the output, so `auto` picks the same
# method. Needs ffmpeg (Debian: apt-get install ffmpeg). 10,000 frames of
# 320 x 180 take 50-200 MB and ~10 s.
set -euo pipefail
[[ $# -eq 3 || $# -eq 4 ]] || { echo "usage: $0 CLIP_DIR FRAMES OUT_DIR [loop|pingpong]" >&2; exit 2; }
CLIP=$1 FRAMES=$2 OUT=$3 MODE=${4:-loop}
[[ -f "$CLIP/clip.mp4" ]] || { echo "make_long_clip: $CLIP/clip.mp4: not found" >&2; exit 1; }
[[ "$FRAMES" =~ ^[1-9][0-9]*$ ]] || { echo "make_long_clip: FRAMES must be a positive integer" >&2; exit 1; }
command -v ffmpeg >/dev/null || { echo "make_long_clip: ffmpeg not found (apt-get install ffmpeg)" >&2; exit 1; }
mkdir -p "$OUT"
# Staged, so an interrupted run leaves no half-written clip.
tmp="$OUT/.clip.$$.mp4"
trap 'rm -f "$tmp"' EXIT
# -stream_loop -1 repeats the input without end; -frames:v cuts it at FRAMES.
# pingpong: the clip then its reverse, that pair looped (the loop filter holds
# 2n frames: a short clip's). Single-threaded x264 keeps the encoding deterministic.
case "$MODE" in
  loop) input=(-stream_loop -1 -i "$CLIP/clip.mp4") filter=() ;;
  pingpong)
    n=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames \
      -of csv=p=0 "$CLIP/clip.mp4")
    input=(-i "$CLIP/clip.mp4")
    filter=(-filter_complex "[0:v]split[a][b];[b]reverse[r];[a][r]concat=n=2:v=1,loop=loop=-1:size=$((2 * n)):start=0")
    ;;
  *) echo "make_long_clip: mode must be loop or pingpong, not '$MODE'" >&2; exit 1 ;;
esac
ffmpeg -nostdin -v error -y "${input[@]}" "${filter[@]}" -frames:v "$FRAMES" -an \
  -c:v libx264 -preset ultrafast -qp 0 -pix_fmt yuv420p -threads 1 "$tmp"
mv "$tmp" "$OUT/clip.mp4"
if [[ -f "$CLIP/background.png" ]]; then cp "$CLIP/background.png" "$OUT/background.png"; fi
echo "$OUT/clip.mp4: $FRAMES frames ($MODE) from $CLIP/clip.mp4"
