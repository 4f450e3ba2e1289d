#!/usr/bin/env bash
# README command 1: installs what the demo needs (Debian 12 packages), builds the
# `palpebra` command line alone (the `demo` preset, into build/release), and runs
# palpebra's main job on the default head (the shipped ICT-FaceKit scan): 10 s of
# living eyes written as demo.glb (animated glTF), demo.mp4 (1280x720 video) and
# demo.csv (state per frame).
#   scripts/demo.sh [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
t0=$SECONDS
bash scripts/build.sh demo palpebra_cli
build/release/bin/palpebra demo --out "$out"
echo
echo "palpebra: the main job's results are in $(cd "$out" && pwd) ($((SECONDS - t0)) s, install and build included):"
ls -l "$out"/demo.glb "$out"/demo.mp4 "$out"/demo.csv
echo "Open demo.glb in any glTF viewer or play demo.mp4; for the real-time viewer: bash scripts/build.sh release palpebra_viewer && build/release/bin/palpebra-viewer"
