#!/usr/bin/env bash
# keyanim study's span floor column against keyanim evaluate --keys, on the
# bundled plate (exact masks): the "affine | quaternion" row names the
# condition keys, their error, floor and error / floor. The floor must be the
# one evaluate reports for the same keys and truth frames (another path: the
# truth resampled through clip.json onto a predicted animation), the ratio the
# row's error over its floor, and the per-joint table must give the same floor.
# Usage: span_floor_study_check.sh KEYANIM ASSETS WORK
set -euo pipefail
KA=$1 ASSETS=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
CLIP=$ASSETS/clips/horse_breed_gallop_plate
GT=$ASSETS/rigs/horse_breed/gallop.gt.csv
fail() { echo "FAIL: $*" >&2; exit 1; }

study=$("$KA" -q study "$CLIP" --sources exact --max-keys 2)
grep -q '| condition keys | error | floor | error / floor |' <<<"$study" || fail "no floor column"
row=$(grep -m1 '^| affine | quaternion | {' <<<"$study") || fail "no affine / quaternion row"
keys=$(sed -E 's/^\| affine \| quaternion \| \{([0-9, ]+)\}.*/\1/' <<<"$row")
IFS='|' read -r _ _ _ _ error floor ratio _ <<<"$row"
error=${error// /} floor=${floor// /} ratio=${ratio// /}
echo "study: keys {$keys} error $error floor $floor ratio $ratio"
grep -q "Per joint at the 4 condition keys {$keys} (affine, quaternion.*span floor $floor," \
  <<<"$study" || fail "no per-joint table with floor $floor"
awk -v e="$error" -v f="$floor" -v r="$ratio" \
  'BEGIN { exit !(f > 0 && (e / f - r) < 0.006 && (r - e / f) < 0.006) }' ||
  fail "ratio $ratio is not $error / $floor"

"$KA" -q run "$CLIP/clip.mp4" --rig "$ASSETS/rigs/horse_breed/horse_breed.glb" --poses "$GT" \
  --frame-map "$CLIP/clip.json" --out "$WORK/run" >/dev/null
ev=$("$KA" evaluate "$WORK/run/animation.glb" --truth "$GT" --frame-map "$CLIP/clip.json" \
  --keys "${keys// /}" --json)
ef=$(jq -r '.span_floor.floor_deg' <<<"$ev")
echo "evaluate --keys ${keys// /}: span floor $ef"
awk -v a="$ef" -v b="$floor" 'BEGIN { d = a - b; exit !(d < 0.0051 && d > -0.0051) }' ||
  fail "evaluate's floor $ef is not the study's $floor"
echo PASS
