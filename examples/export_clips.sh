#!/usr/bin/env bash
# Every clip of a folder -> its rig's predicted animation as a baked glTF, a BVH, the
# 10-parameter form and an HTML report, through keyanim's scene commands
# (examples/export_clip.kas run by `keyanim script`).
#
#   examples/export_clips.sh DIR OUT [--keys N] [--rigs RIGS_DIR]
#
# DIR: a folder of clip folders, each holding clip.mp4 and clip.json (assets/clips,
#   ../shared/data/clips). clip.json names the rig (`source_glb`, e.g. horse_breed.glb) and
#   its animation; the rig and its ground truth <animation>.gt.csv are looked up in
#   RIGS_DIR/<rig name>/ (default: the clips folder's ../rigs, the layout of assets/ and
#   ../shared/data). The ground truth stands in for the animator's key poses.
# OUT/<clip>/: animation.glb, animation.bvh, animation.params.json, report.html, model.json
#   (+ .bin), silhouettes/, evaluation.txt, script.log. A clip's folder appears only once all
#   of it is written (it is built in OUT/.<clip>.partial and renamed); a clip that fails has
#   no folder afterwards (an older run's is removed), so OUT/<clip> always matches the last run.
# Prints one line per clip: "<clip>: mean_joint_error_deg X (keys ...)" or
# "<clip>: FAILED: <message>". Exit status 1 if any clip failed (the others still run).
# The keyanim binary: $KEYANIM, else build/keyanim of this checkout, else keyanim on PATH.
set -uo pipefail

usage() {
  echo "usage: $0 DIR OUT [--keys N] [--rigs RIGS_DIR]" >&2
  exit 2
}
[[ $# -ge 2 ]] || usage
DIR=$1 OUT=$2
shift 2
KEYS=4 RIGS=""
while [[ $# -gt 0 ]]; do
  case $1 in
    --keys) [[ $# -ge 2 ]] || usage; KEYS=$2; shift 2 ;;
    --rigs) [[ $# -ge 2 ]] || usage; RIGS=$2; shift 2 ;;
    *) usage ;;
  esac
done
[[ $KEYS =~ ^[0-9]+$ ]] || { echo "$0: --keys $KEYS: not a number" >&2; exit 2; }
[[ -d $DIR ]] || { echo "$0: $DIR: no such folder" >&2; exit 2; }

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
SCRIPT=$HERE/export_clip.kas
KA=${KEYANIM:-}
if [[ -z $KA ]]; then
  if [[ -x $HERE/../build/keyanim ]]; then KA=$HERE/../build/keyanim; else KA=$(command -v keyanim || true); fi
fi
[[ -n $KA && -x $KA ]] || { echo "$0: no keyanim binary (set KEYANIM=path/to/keyanim)" >&2; exit 2; }
command -v python3 >/dev/null || { echo "$0: python3 is needed to read clip.json" >&2; exit 2; }
mkdir -p "$OUT" || exit 2
OUT=$(cd "$OUT" && pwd)

# A JSON field of a file: json_get FILE EXPR (EXPR in Python on `d`).
json_get() {
  python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' "$1" "$2"
}

PARTIAL=""
trap '[[ -n $PARTIAL ]] && rm -rf "$PARTIAL"' EXIT
trap 'exit 130' INT TERM

# export_one CLIP_DIR NAME: builds $PARTIAL; prints the summary, or the error on stderr.
export_one() {
  local clip=$1 name=$2 glb anim rig_dir rig truth log keys
  glb=$(json_get "$clip/clip.json" 'd["source_glb"]' 2>/dev/null) &&
    anim=$(json_get "$clip/clip.json" 'd["animation"]' 2>/dev/null) ||
    { echo "$clip/clip.json: no source_glb / animation"; return 1; }
  rig_dir=${RIGS:-$(dirname "$(dirname "$clip")")/rigs}/${glb%.*}
  rig=$rig_dir/$glb truth=$rig_dir/$anim.gt.csv
  [[ -f $rig ]] || { echo "$rig: no such rig (clip.json's source_glb)"; return 1; }
  [[ -f $truth ]] || { echo "$truth: no ground truth for animation '$anim'"; return 1; }
  log=$PARTIAL/script.log
  if ! "$KA" script "$SCRIPT" -D rig="$rig" -D clip="$clip" -D poses="$truth" -D truth="$truth" \
      -D keys="$KEYS" -D out="$PARTIAL" >"$log" 2>"$PARTIAL/script.err"; then
    grep -v '^\s*$' "$PARTIAL/script.err" | tail -n 1
    return 1
  fi
  grep -m 1 '^mean_joint_error_deg' "$log" >"$PARTIAL/evaluation.txt" ||
    { echo "$log: kaEvaluate printed no mean_joint_error_deg"; return 1; }
  keys=$(json_get "$PARTIAL/animation.params.json" '",".join(str(k) for k in d["key_frames"])') ||
    { echo "$PARTIAL/animation.params.json: no key_frames"; return 1; }
  # The report reads a model file: analyze the PNGs kaSilhouettes wrote (same data, same PCA).
  "$KA" -q analyze "$PARTIAL" --out "$PARTIAL/model.json" >/dev/null 2>"$PARTIAL/report.err" &&
    "$KA" -q report "$PARTIAL/model.json" --keys "$keys" --out "$PARTIAL/report.html" \
      >/dev/null 2>>"$PARTIAL/report.err" ||
    { grep -v '^\s*$' "$PARTIAL/report.err" | tail -n 1; return 1; }
  rm -f "$PARTIAL/script.err" "$PARTIAL/report.err"
  echo "$(awk '{printf "%s %.3f", $1, $2}' "$PARTIAL/evaluation.txt") (keys ${keys//,/ })"
}

shopt -s nullglob
failed=0 count=0
for clip in "$DIR"/*/; do
  clip=$(cd "$clip" && pwd -P)  # the real folder: a symlinked clip still finds ../../rigs
  [[ -f $clip/clip.json && -f $clip/clip.mp4 ]] || continue
  name=$(basename "$clip")
  count=$((count + 1))
  PARTIAL=$OUT/.$name.partial
  rm -rf "$PARTIAL" && mkdir -p "$PARTIAL"
  if line=$(export_one "$clip" "$name"); then
    rm -rf "${OUT:?}/$name" && mv "$PARTIAL" "$OUT/$name" && echo "$name: $line" ||
      { echo "$name: FAILED: cannot move the outputs to $OUT/$name"; failed=$((failed + 1)); }
  else
    rm -rf "${OUT:?}/$name"
    echo "$name: FAILED: ${line:-keyanim failed}"
    failed=$((failed + 1))
  fi
  rm -rf "$PARTIAL"
  PARTIAL=""
done
if ((count == 0)); then
  echo "$0: $DIR holds no clip folder (clip.json + clip.mp4)" >&2
  exit 1
fi
((failed == 0)) || { echo "$failed of $count clip(s) failed" >&2; exit 1; }
