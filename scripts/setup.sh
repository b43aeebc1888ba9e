#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs (non-interactive,
# idempotent) and builds Release into build/.
#   scripts/setup.sh [--build-dir DIR] [--sanitize] [--target TARGET] [--no-build]
# --target builds that CMake target only (e.g. oto_gtest_programs) instead of all.
source "$(dirname "$0")/lib/help.sh"
print_help_if_asked "$@"
set -euo pipefail
cd "$(dirname "$0")/.."

BUILD_DIR=build
SANITIZE=OFF
DO_BUILD=1
TARGET_ARGS=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build-dir) BUILD_DIR="$2"; shift 2 ;;
    --sanitize) SANITIZE=ON; shift ;;
    --target) TARGET_ARGS=(--target "$2"); shift 2 ;;
    --no-build) DO_BUILD=0; shift ;;
    *) echo "setup.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done

PACKAGES=(
  cmake make g++ pkg-config
  libeigen3-dev libembree-dev libassimp-dev liboctomap-dev libpcl-dev
  libosmesa6-dev libyaml-cpp-dev libpng-dev libcli11-dev nlohmann-json3-dev libssl-dev
  libgtest-dev libbenchmark-dev
  assimp-testmodels
  python3-matplotlib
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [[ ${#missing[@]} -gt 0 ]]; then
  echo "setup.sh: installing ${missing[*]}"
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

if [[ $DO_BUILD -eq 1 ]]; then
  BUILD_TYPE=Release
  [[ $SANITIZE == ON ]] && BUILD_TYPE=RelWithDebInfo
  mkdir -p "$BUILD_DIR"
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE="$BUILD_TYPE" -DOTO_SANITIZE="$SANITIZE" > "$BUILD_DIR/configure.log" 2>&1 \
    || { cat "$BUILD_DIR/configure.log"; exit 1; }
  cmake --build "$BUILD_DIR" -j"$(nproc)" "${TARGET_ARGS[@]}"
fi
