#!/usr/bin/env bash
# Compares the PCA of two keyanim builds on one silhouettes folder: a change to
# the partial (long-clip) solver that must keep its results, to rounding, is
# checked by running `analyze` with both builds and comparing the models.
#
#   scripts/compare_pca.sh KEYANIM_A KEYANIM_B SILHOUETTES_DIR [WORK_DIR] [-- ANALYZE_OPTIONS...]
#
# ANALYZE_OPTIONS default to those `run` uses past 2,000 frames (--min-components 24).
# Prints the component and eigenvalue counts and the largest relative
# differences: eigenvalues |a - b| / a; components, up to sign, ‖a ∓ b‖;
# trajectories ‖a ∓ b‖ / ‖a‖ per component. Exits 1 when the counts differ or
# an eigenvalue differs by more than KEYANIM_PCA_EIGEN_RTOL (default 1e-10).
# Needs python3 (standard library only).
set -euo pipefail
[[ $# -ge 3 ]] || { echo "usage: $0 KEYANIM_A KEYANIM_B SILHOUETTES_DIR [WORK_DIR] [-- OPTIONS...]" >&2; exit 2; }
A=$1 B=$2 SIL=$3
shift 3
WORK=$(mktemp -d /tmp/keyanim_compare_pca.XXXXXX)
if [[ $# -gt 0 && $1 != -- ]]; then WORK=$1; shift; fi
[[ $# -gt 0 && $1 == -- ]] && shift
opts=("$@")
[[ ${#opts[@]} -gt 0 ]] || opts=(--min-components 24)
mkdir -p "$WORK"
"$A" -q analyze "$SIL" --out "$WORK/a.json" "${opts[@]}" >/dev/null
"$B" -q analyze "$SIL" --out "$WORK/b.json" "${opts[@]}" >/dev/null
python3 - "$WORK/a.json" "$WORK/b.json" "${KEYANIM_PCA_EIGEN_RTOL:-1e-10}" <<'EOF'
import json, math, os, struct, sys

def load(path):
    meta = json.load(open(path))
    data = open(os.path.join(os.path.dirname(path), meta["arrays_file"]), "rb").read()
    arrays = {}
    for a in meta["arrays"]:
        count = a["rows"] * a["cols"]
        flat = struct.unpack_from("<%dd" % count, data, a["offset"])
        # column-major: column j is flat[j * rows:(j + 1) * rows]
        arrays[a["name"]] = [flat[j * a["rows"]:(j + 1) * a["rows"]] for j in range(a["cols"])]
    return arrays

def dist(x, y, sign):
    return math.sqrt(sum((u - sign * v) ** 2 for u, v in zip(x, y)))

a, b = load(sys.argv[1]), load(sys.argv[2])
rtol = float(sys.argv[3])
ea, eb = a["eigenvalues"][0], b["eigenvalues"][0]
ca, cb = a["components"], b["components"]
print("components %d / %d, eigenvalues %d / %d" % (len(ca), len(cb), len(ea), len(eb)))
ok = len(ca) == len(cb) and len(ea) == len(eb)
worst = max((abs(x - y) / abs(x) for x, y in zip(ea, eb)), default=0.0)
print("eigenvalues: max relative difference %.3g" % worst)
ok = ok and worst <= rtol
cd = td = 0.0
for j, (x, y) in enumerate(zip(ca, cb)):
    sign = 1.0 if dist(x, y, 1.0) <= dist(x, y, -1.0) else -1.0
    cd = max(cd, dist(x, y, sign))
    ta, tb = a["trajectories"][j], b["trajectories"][j]
    td = max(td, dist(ta, tb, sign) / math.sqrt(sum(t * t for t in ta)))
print("components: max distance %.3g; trajectories: max relative distance %.3g" % (cd, td))
print("PASS" if ok else "FAIL (rtol %g)" % rtol)
sys.exit(0 if ok else 1)
EOF
