#!/usr/bin/env bash
# Sets up, builds, and runs every test: unit tests, GL tests and GUI tests, under an Xvfb
# display this script starts itself (GL through Mesa's software renderer).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
BUILD_DIR=${BUILD_DIR:-build}
cd "$BUILD_DIR"
# A private X server for the GL and GUI tests; -a picks a free display number.
exec xvfb-run -a -s "-screen 0 1920x1080x24 -nolisten tcp" \
  env LIBGL_ALWAYS_SOFTWARE=1 ctest --output-on-failure --timeout 900 "$@"
