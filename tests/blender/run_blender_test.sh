#!/usr/bin/env bash
# ctest's `shapes_blender` (label blender): `palpebra shapes` on the built-in
# head to a .glb and an OBJ folder, then Blender (Debian's 3.4, headless)
# imports both and checks them (check_shapes.py says what).
# Usage: run_blender_test.sh PALPEBRA_EXE SOURCE_DIR
# Without Blender: exit 77 (ctest's skip) saying why, unless
# PALPEBRA_REQUIRE_BLENDER=1 (scripts/test.sh, the CI entry, sets it): then a failure.
set -euo pipefail
exe=$1
src=$2
if ! command -v blender >/dev/null 2>&1; then
  if [ "${PALPEBRA_REQUIRE_BLENDER:-}" = 1 ]; then
    echo "blender not installed (scripts/install-deps.sh test installs it; required: PALPEBRA_REQUIRE_BLENDER=1)" >&2
    exit 1
  fi
  echo "SKIP: blender not installed (scripts/install-deps.sh test installs it)"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The ARKit set alone (--no-correctives): the 14 shape keys, and a cheaper run.
"$exe" shapes builtin --no-correctives --out "$work/shapes.glb" --json >"$work/report.json"
"$exe" shapes builtin --no-correctives --out "$work/obj" >/dev/null
rc=0
blender -b --factory-startup --python "$src/tests/blender/check_shapes.py" -- \
  "$work/shapes.glb" "$work/report.json" "$work/obj" >"$work/blender.log" 2>&1 || rc=$?
grep -E "^(ok|FAIL|blender check)" "$work/blender.log" || true
if [ "$rc" != 0 ]; then
  echo "blender exited $rc; its log's end:" >&2
  tail -40 "$work/blender.log" >&2
fi
exit "$rc"
