#!/usr/bin/env bash
# Sets up, builds, and runs every test: unit tests, GL tests and GUI tests, under an Xvfb
# display this script starts itself (GL through Mesa's software renderer). Then builds
# build-asan (-DRIGSTUDIO_SANITIZE=ON: AddressSanitizer + UndefinedBehaviorSanitizer) and runs
# the core tests, the fuzz test (20,000 cases) and the command-line tests under the sanitizers.
# SANITIZE=0 skips that second step.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
BUILD_DIR=${BUILD_DIR:-build}
# A private X server for the GL and GUI tests; -a picks a free display number.
XVFB=(xvfb-run -a -s "-screen 0 1920x1080x24 -nolisten tcp" env LIBGL_ALWAYS_SOFTWARE=1)
status=0
(cd "$BUILD_DIR" && "${XVFB[@]}" ctest --output-on-failure --timeout 900 "$@") || status=$?

if [ "${SANITIZE:-1}" != 0 ]; then
  ASAN_DIR=${ASAN_DIR:-build-asan}
  started=$(date +%s)
  if [ ! -f "$ASAN_DIR/CMakeCache.txt" ]; then
    cmake -S . -B "$ASAN_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRIGSTUDIO_SANITIZE=ON >/dev/null
  fi
  cmake --build "$ASAN_DIR" -j"${JOBS:-2}" --target rigstudio core_tests fuzz_tests e2e_tests
  built=$(date +%s)
  # Any report fails the run: ASan and UBSan halt with exit status 1 (leaks included).
  export ASAN_OPTIONS=detect_leaks=1
  export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
  # The command-line tests run the binary, whose pose thumbnails open a GL context: Mesa's and
  # GLFW's own allocations are not ours, so leak checking stays with the in-process tests there.
  (cd "$ASAN_DIR/tests" && ./core_tests && ./fuzz_tests &&
     ASAN_OPTIONS=detect_leaks=0 "${XVFB[@]}" ./e2e_tests --gtest_filter='Cli*') || status=1
  echo "test.sh: sanitizer step: build $((built - started)) s, tests $(($(date +%s) - built)) s"
fi
exit $status
