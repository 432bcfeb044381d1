#!/usr/bin/env bash
# CI smoke of the fuzz targets: builds them with clang + ASan + UBSan in a
# build dir of their own (${FUZZ_BUILD_DIR:-build-fuzz}) and runs each from
# the seed corpus alone (a fresh corpus folder every time) for a fixed number
# of inputs, about 30 s of this project's 2-core machine, capped at
# ${FUZZ_SMOKE_SECONDS:-60} s. A fixed seed and a fixed count make every
# machine replay the same sequence of inputs, a slower one (stopped by the
# cap) a prefix of it, so CI runs no input the counts were not run with
# locally. Fails on the first target that
# finds a crash, leak, hang or memory blow-up; its input is left in
# build-fuzz/findings/<target>/. FUZZ_SMOKE_SCALE=2 doubles every count.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${FUZZ_BUILD_DIR:-build-fuzz}
SECS=${FUZZ_SMOKE_SECONDS:-60}
SCALE=${FUZZ_SMOKE_SCALE:-1}
ALL_TARGETS="rig_glb rig_fbx rig_dae model keyposes_csv keyposes_json params keys cycles clip script
             cli"
# FUZZ_SMOKE_TARGETS="model clip" runs only those.
read -r -a TARGETS <<<"${FUZZ_SMOKE_TARGETS:-$(echo $ALL_TARGETS)}"
# Inputs per target, about 30 s each on CI's machine (a DAE input is parsed
# twice under ASan: ~0.8 s there, more here).
declare -A RUNS=([rig_glb]=1500 [rig_fbx]=300 [rig_dae]=40 [model]=60000 [keyposes_csv]=60000
                 [keyposes_json]=80000 [params]=70000 [keys]=100000 [cycles]=60000
                 [clip]=60000 [script]=15000 [cli]=60000)
start=$(date +%s)
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DKEYANIM_BUILD_FUZZERS=ON \
  -DKEYANIM_BUILD_TESTS=OFF -DKEYANIM_BUILD_BENCHMARKS=OFF -DKEYANIM_BUILD_VIEWER=OFF >/dev/null
fuzzers=()
for r in rig model keyposes_csv keyposes_json params keys cycles clip script cli; do
  fuzzers+=("fuzz_$r")
done
cmake --build "$BUILD" --target "${fuzzers[@]}" -j"${FUZZ_JOBS:-2}" >/dev/null
built=$(date +%s)
echo "fuzz_smoke: built ${#fuzzers[@]} fuzzers in $((built - start)) s"
for t in "${TARGETS[@]}"; do
  log=$BUILD/findings/$t.log
  mkdir -p "$BUILD/findings"
  corpus=$BUILD/smoke_corpus
  rm -rf "${corpus:?}/$t"
  if ! FUZZ_REBUILD=0 FUZZ_CORPUS_DIR=$corpus scripts/fuzz.sh "$t" "$SECS" -seed=1 \
      -runs=$((RUNS[$t] * SCALE)) >"$log" 2>&1; then
    echo "fuzz_smoke: $t FAILED (see $log, input in $BUILD/findings/$t/)" >&2
    tail -n 30 "$log" >&2
    exit 1
  fi
  # The last count is the fuzzer's own (the rig import's probe children print theirs too).
  done_runs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | tail -n 1 | awk '{print $2}')
  done_runs=${done_runs:-0}
  if ((done_runs < RUNS[$t] * SCALE)); then
    echo "fuzz_smoke: $t: the ${SECS} s cap stopped it after $done_runs of $((RUNS[$t] * SCALE)) inputs (a prefix of the sequence)"
  fi
  echo "fuzz_smoke: $t ok: $done_runs runs in $(grep -o 'Done [0-9]* runs in [0-9]* second' "$log" | tail -n 1 | awk '{print $5}') s"
done
echo "fuzz_smoke: all ${#TARGETS[@]} targets clean in $(($(date +%s) - start)) s"
