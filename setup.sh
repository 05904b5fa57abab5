#!/usr/bin/env bash
# Attaché set-up: installs the Debian packages that are missing, configures, builds, and then
#   bash setup.sh run    runs the main job on the bundled default scene (GUI when a display is
#                        present, otherwise `attache-cli default`, the headless main job; see
#                        README.md);
#   bash setup.sh test   runs the whole test suite with ctest.
# Environment: BUILD_DIR (default build), JOBS (default nproc), BUILD_TYPE (default Release),
#              ATTACHE_CMAKE_ARGS (extra cmake arguments).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$here"
mode="${1:-run}"
build_dir="${BUILD_DIR:-build}"
jobs="${JOBS:-$(nproc)}"
build_type="${BUILD_TYPE:-Release}"

packages=(
  build-essential cmake pkg-config git ccache
  qtbase5-dev libeigen3-dev libompl-dev libassimp-dev liburdfdom-dev libfcl-dev
  libosmesa6-dev libpng-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev libtinyobjloader-dev
  xvfb xauth
)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if ((${#missing[@]})); then
    echo "setup: installing missing Debian packages: ${missing[*]}"
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
}

build() {
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE="$build_type" ${ATTACHE_CMAKE_ARGS:-}
  cmake --build "$build_dir" -j "$jobs"
}

case "$mode" in
  run)
    install_missing
    build
    shift || true
    if [ -n "${DISPLAY:-}" ] && [ -x "$build_dir/app/attache" ]; then
      exec "$build_dir/app/attache" "$@"
    fi
    exec "$build_dir/app/attache-cli" default "$@"
    ;;
  test)
    install_missing
    build
    ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" --timeout 900
    ;;
  build)
    install_missing
    build
    ;;
  *)
    echo "usage: bash setup.sh [run|test|build]" >&2
    exit 64
    ;;
esac
