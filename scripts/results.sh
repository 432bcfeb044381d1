#!/usr/bin/env bash
# Regenerates docs/results.md: the study's protocol (keyanim study) on the
# bundled plate clip and on ../shared/data/clips, ground truth as the keys.
# Usage: scripts/results.sh [KEYANIM_BINARY] [DATA_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
KA=${1:-build/keyanim}
DATA=${2:-${KEYANIM_DATA_DIR:-../shared/data}}
OUT=docs/results.md
TMP=$(mktemp)
trap 'rm -f "$TMP"' EXIT
{
  "$KA" -q study assets/clips/horse_breed_gallop_plate --stats --max-keys 6
  "$KA" -q study "$DATA/clips/horse_breed_gallop_pan" --frames 30 --max-keys 6
  for c in horse_breed_gallop_static horse_breed_gallop_pan fox_run_pan deer_run_static wolf_run_pan feline_run_pan; do
    [ -d "$DATA/clips/$c" ] && "$KA" -q study "$DATA/clips/$c" --max-keys 4
  done
} > "$TMP.body"
cat docs/results_intro.md "$TMP.body" > "$TMP"
rm -f "$TMP.body"
mv "$TMP" "$OUT"
chmod 644 "$OUT"
echo "wrote $OUT"
