#!/usr/bin/env bash
# Sets up, builds, and starts RigStudio (on the bundled quadruped sample, or on FILE).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --target rigstudio
exec build/rigstudio "$@"
