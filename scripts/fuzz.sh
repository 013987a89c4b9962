#!/usr/bin/env bash
# A longer fuzzing campaign than the suite's: scripts/fuzz.sh N [SEED] runs N mutated inputs
# (default 200000) from seed SEED (default: the time) through every loader, in the sanitizer
# build (build-asan, made on first use). A failing case's input is kept as
# build-asan/tests/fuzz_failure_CASE_FILE; the same N and SEED reproduce it.
set -euo pipefail
cd "$(dirname "$0")/.."
CASES=${1:-200000}
SEED=${2:-$(date +%s)}
ASAN_DIR=${ASAN_DIR:-build-asan}
if [ ! -f "$ASAN_DIR/CMakeCache.txt" ]; then
  cmake -S . -B "$ASAN_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRIGSTUDIO_SANITIZE=ON >/dev/null
fi
cmake --build "$ASAN_DIR" -j"${JOBS:-2}" --target fuzz_tests
echo "fuzz.sh: $CASES cases, seed $SEED"
cd "$ASAN_DIR/tests"
UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 RIGSTUDIO_FUZZ_CASES=$CASES RIGSTUDIO_FUZZ_SEED=$SEED \
  exec ./fuzz_tests --gtest_filter='FuzzLoaders.EveryMutation*'
