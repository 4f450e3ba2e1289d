#!/usr/bin/env bash
# README command 1: installs everything (Debian 12 packages), builds, and runs
# palpebra's main job on the default head (the shipped ICT-FaceKit scan): 10 s of living eyes written as
# demo.glb (animated glTF), demo.mp4 (1280x720 video) and demo.csv (state per frame).
#   scripts/demo.sh [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
bash scripts/build.sh release
build/release/bin/palpebra demo --out "$out"
echo
echo "palpebra: the main job's results are in $(cd "$out" && pwd):"
ls -l "$out"/demo.glb "$out"/demo.mp4 "$out"/demo.csv
echo "Open demo.glb in any glTF viewer, play demo.mp4, or run build/release/bin/palpebra-viewer."
