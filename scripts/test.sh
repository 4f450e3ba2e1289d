#!/usr/bin/env bash
# README command 2: installs what the tests need, builds everything, and runs every test.
#   scripts/test.sh [release|debug|asan]
# release and debug build everything and run every suite in full, the hour-long
# soak included. asan (AddressSanitizer + UBSan, CI's second stage) builds and
# runs the core's suites: geometry, eyes, muscles, lids, behaviour, the fuzz
# replays and the soak in its short form (PALPEBRA_TEST_SHORT=1,
# tests/short_mode.hpp: 3 minutes of soak). The io, head, expressions,
# evaluation, CLI and render suites grew about threefold with the scanned
# default head, and under ASan (about 10x slower) they would take CI past its
# limit: they run under ASan on demand with PALPEBRA_ASAN_ALL=1 (the CLI suite
# then in its short form too: every third bad-input case, the demo at 10 fps).
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
# The glTF validation tests fail (rather than skip) when install-deps.sh could
# not install the Khronos validator into tools/.
export PALPEBRA_REQUIRE_GLTF_VALIDATOR=${PALPEBRA_REQUIRE_GLTF_VALIDATOR:-1}
# Likewise the Blender test of `palpebra shapes` (ctest label blender) when
# install-deps.sh could not install Debian's blender.
export PALPEBRA_REQUIRE_BLENDER=${PALPEBRA_REQUIRE_BLENDER:-1}
if [ "$preset" = asan ] && [ -z "${PALPEBRA_ASAN_ALL:-}" ]; then
  export PALPEBRA_TEST_SHORT=${PALPEBRA_TEST_SHORT:-1}
  bash scripts/build.sh asan test_geometry test_eyes test_muscles test_lids test_behaviour test_fuzz test_soak
  ctest --preset asan -j2 --timeout 900 -L '^(geometry|eyes|muscles|lids|behaviour|fuzz|soak)$'
  exit
fi
bash scripts/build.sh "$preset"
if [ "$preset" = asan ]; then export PALPEBRA_TEST_SHORT=${PALPEBRA_TEST_SHORT:-1}; fi
ctest --preset "$preset" -j2 --timeout 900
