#!/usr/bin/env bash
# README command 2: installs what the tests need, builds everything, and runs every test.
#   scripts/test.sh [release|debug|asan]
# release and debug run every suite in full, the hour-long soak included. asan
# (AddressSanitizer + UBSan, CI's second stage) runs every unit suite in full and
# the CLI suite and the soak in their short form (PALPEBRA_TEST_SHORT=1,
# tests/short_mode.hpp: every third bad-input case, the demo at 10 fps, 3
# minutes of soak).
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
bash scripts/build.sh "$preset"
# The glTF validation tests fail (rather than skip) when install-deps.sh could
# not install the Khronos validator into tools/.
export PALPEBRA_REQUIRE_GLTF_VALIDATOR=${PALPEBRA_REQUIRE_GLTF_VALIDATOR:-1}
if [ "$preset" = asan ]; then export PALPEBRA_TEST_SHORT=${PALPEBRA_TEST_SHORT:-1}; fi
ctest --preset "$preset" -j2 --timeout 900
