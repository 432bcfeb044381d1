#!/usr/bin/env bash
# The main job on the bundled sample: installs dependencies (Debian 12, as
# root), builds, then runs keyanim on assets/ — a 12-frame Muybridge-style
# gallop clip and the horse_breed rig — and writes everything to out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
export BUILD_DIR=${BUILD_DIR:-build}
./scripts/build.sh -DKEYANIM_BUILD_TESTS=OFF -DKEYANIM_BUILD_BENCHMARKS=OFF
KA="$BUILD_DIR/keyanim"
OUT=out/demo
RIG=assets/rigs/horse_breed/horse_breed.glb
CLIP=assets/clips/horse_breed_gallop_plate
rm -rf "$OUT" && mkdir -p "$OUT"

echo "== 1. the rig: what keyanim reads from it"
"$KA" rig info "$RIG" | sed -n 1,8p  # sed, not head: pipefail would see SIGPIPE
"$KA" rig export "$RIG" --out "$OUT/rig_pieces.glb" --proxies both

echo "== 2. video -> silhouettes -> PCA -> key frames; writes the pose template to pose"
"$KA" run "$CLIP/clip.mp4" --rig "$RIG" --out "$OUT"

echo "== 3. the animator's key poses (here: the rig's own gallop at those frames) -> every frame"
"$KA" run "$CLIP/clip.mp4" --rig "$RIG" --poses assets/rigs/horse_breed/gallop.gt.csv \
  --frame-map "$CLIP/clip.json" --out "$OUT"

echo "== 4. how close is it to the ground truth?"
"$KA" evaluate "$OUT/animation.glb" --truth assets/rigs/horse_breed/gallop.gt.csv \
  --frame-map "$CLIP/clip.json" | sed -n 1,5p

if "$KA" --help | grep -q "^  view"; then
  echo "== 5. a picture of the predicted gallop (headless)"
  "$KA" view "$OUT/animation.glb" --screenshot "$OUT/frame5.png" --frame 5 --size 960x540 || \
    echo "(no OpenGL available here: skipped the screenshot)"
fi
echo
echo "Done. Outputs in $OUT/: animation.glb (baked rig), animation.bvh, animation.params.{json,csv}"
echo "Watch it: $KA view $OUT/animation.glb --video $CLIP/clip.mp4"
