#!/usr/bin/env bash
# Installs what RigStudio needs (Debian 12 packages, as root or through sudo) and builds it.
# Idempotent: installs only what is missing and rebuilds only what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(cmake g++ make pkg-config
  libglfw3-dev libimgui-dev libstb-dev libglm-dev libtinygltf-dev nlohmann-json3-dev
  libopenmesh-dev libeigen3-dev libsuitesparse-dev libgtest-dev libbenchmark-dev
  libassimp-dev
  blender python3-numpy
  xvfb xauth libgl1-mesa-dri xdotool)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js and npm run the Khronos glTF validator and three.js in the export tests. A node already on the PATH
# (often v20 from NodeSource, which brings its own npm) is used as it is.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  missing+=(nodejs npm)
fi
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# The test-only npm packages, each at the version pinned in its package-lock.json, into its
# git-ignored node_modules: the Khronos glTF validator (tools/gltf) and three.js, whose
# GLTFLoader is the independent client of the export round trip (tools/three). Skipped when
# installed and not older than the lock file.
for tool in gltf:gltf-validator three:three; do
  dir=tools/${tool%%:*}; package=${tool##*:}
  if [ ! -f "$dir/node_modules/$package/package.json" ] ||
     [ "$dir/package-lock.json" -nt "$dir/node_modules/.package-lock.json" ]; then
    echo "setup: installing npm $package into $dir"
    (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
  fi
done

BUILD_DIR=${BUILD_DIR:-build}
if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
fi
cmake --build "$BUILD_DIR" -j"${JOBS:-2}" "$@"
