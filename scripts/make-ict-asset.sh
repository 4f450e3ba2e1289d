#!/usr/bin/env bash
# Makes assets/heads/ict-facekit.glb, the shipped scanned head, from the
# ICT-FaceKit's OBJ files (default ../shared/assets/ict-facekit; the kit's
# FaceXModel/ folder at ICT-VGL/ICT-FaceKit commit da5f95a), and copies the
# kit's licence beside it. Deterministic: the same kit gives the same bytes.
# tests/io/ict_asset_test.cpp checks the file against the kit.
#   scripts/make-ict-asset.sh [KIT_FOLDER]
set -euo pipefail
cd "$(dirname "$0")/.."
kit=${1:-../shared/assets/ict-facekit}
[ -f "$kit/generic_neutral_mesh.obj" ] || { echo "make-ict-asset: $kit: no generic_neutral_mesh.obj (expected the ICT-FaceKit folder)" >&2; exit 1; }
[ -d build/release ] || cmake --preset release
cmake --build build/release --target palpebra_make_ict_asset
mkdir -p assets/heads
build/release/bin/palpebra-make-ict-asset "$kit" assets/heads/ict-facekit.glb
cp "$kit/LICENSE" assets/heads/ICT-FaceKit-LICENSE
ls -l assets/heads/ict-facekit.glb
