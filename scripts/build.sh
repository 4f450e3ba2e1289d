#!/usr/bin/env bash
# Installs the dependencies (Debian 12 packages) and builds palpebra with a CMake preset.
#   scripts/build.sh [PRESET] [TARGET...]
# PRESET: release (default), debug, asan, demo (the command line only, in
# build/release) or fuzz. TARGETs: build only these (default: the preset's all).
# Uses ccache when it is installed (scripts/install-deps.sh installs it): the
# cache lives outside the checkout (ccache's own ~/.cache/ccache, or CCACHE_DIR),
# with paths taken relative to the checkout, so a later build of any clone on the
# same machine starts warm. PALPEBRA_NO_CCACHE=1 builds without it.
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
[ $# -gt 0 ] && shift
case "$preset" in
  demo) group=demo ;;
  fuzz) group=fuzz ;;
  *) group=test ;;
esac
bash scripts/install-deps.sh "$group"
if [ -z "${PALPEBRA_NO_CCACHE:-}" ] && command -v ccache >/dev/null 2>&1; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(pwd)} CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-true}
  export CCACHE_MAXSIZE=${CCACHE_MAXSIZE:-8G}
fi
cmake --preset "$preset" >/dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build --preset "$preset" -j"$(nproc)" "${targets[@]}"
