#!/usr/bin/env bash
# ctest driver of the Blender add-on test (tests/cli/blender.cmake).
#   run_addon_test.sh KEYANIM SOURCE_DIR WORK
# Exit 77 (ctest SKIP_RETURN_CODE) when Blender is not installed ($BLENDER, else blender on
# PATH); otherwise Blender's exit status, and a pass needs the test's final PASS line too.
set -uo pipefail
KA=$1 SRC=$2 WORK=$3
BLENDER=${BLENDER:-$(command -v blender || true)}
if [[ -z $BLENDER ]]; then
  echo "SKIPPED: blender not found (Debian: apt-get install blender python3-numpy)"
  exit 77
fi
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
"$BLENDER" --background --factory-startup --python-exit-code 1 \
  --python "$SRC/tests/blender/test_addon.py" -- --keyanim "$KA" --source "$SRC" --work "$WORK" \
  >"$WORK/blender.log" 2>&1
rc=$?
cat "$WORK/blender.log"
if [[ $rc != 0 ]] || ! grep -q '^blender add-on test: PASS$' "$WORK/blender.log"; then
  echo "FAIL: blender exited $rc"
  exit 1
fi
