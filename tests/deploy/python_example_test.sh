#!/usr/bin/env bash
# docs/dataset.md's numpy-only loader (docs/examples/load_dataset.py) reads a
# fresh `palpebra dataset` (an image sample and a clip) and its 3-D landmarks
# re-project onto the 2-D ones within 0.5 px with the record's K, R, t.
# Skips (77) without numpy, unless PALPEBRA_REQUIRE_PYYAML=1 (scripts/test.sh).
#   python_example_test.sh PALPEBRA PYTHON SOURCE_DIR
set -euo pipefail
palpebra=$1 python=$2 src=$3
if ! "$python" -c 'import numpy' 2>/dev/null; then
  why="numpy is not installed (Debian package python3-numpy, scripts/install-deps.sh test)"
  if [ "${PALPEBRA_REQUIRE_PYYAML:-0}" = 1 ]; then echo "FAIL: $why" >&2; exit 1; fi
  echo "SKIP: $why"; exit 77
fi
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
"$palpebra" dataset --head builtin --count 1 --size 64x48 --seed 2 --out "$T/still"
"$palpebra" dataset --head builtin --count 1 --size 48x32 --sequence 0.1 --fps 10 --seed 2 --out "$T/clip"
"$python" "$src/docs/examples/load_dataset.py" "$T/still" 0
"$python" "$src/docs/examples/load_dataset.py" "$T/clip" 0
