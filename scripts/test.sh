#!/usr/bin/env bash
# README command 2: installs what the tests need, builds everything, and runs every test.
#   scripts/test.sh [release|debug|asan]
# release and debug build everything and run every suite in full, the hour-long
# soak included. asan (AddressSanitizer + UBSan, CI's second stage) builds the
# unit suites' executables and runs every unit suite: geometry, eyes, head,
# muscles, lids, expressions, behaviour, evaluation, io, shapes, the fuzz replays and the
# soak in its short form (PALPEBRA_TEST_SHORT=1, tests/short_mode.hpp: 3 minutes
# of soak), less the slowest cases listed in tests/asan-release-only.txt (they
# run in the release stage). The CLI, render and dataset suites (the whole
# command line and the renderer under ASan) and that list run under ASan on
# demand with PALPEBRA_ASAN_ALL=1
# (the CLI suite then in its short form too: every third bad-input case, the
# demo at 10 fps).
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
# The glTF validation tests fail (rather than skip) when install-deps.sh could
# not install the Khronos validator into tools/.
export PALPEBRA_REQUIRE_GLTF_VALIDATOR=${PALPEBRA_REQUIRE_GLTF_VALIDATOR:-1}
# The Slurm job-array test (tests/slurm, ctest label slurm) fails rather than
# skips when install-deps.sh could not install slurm-wlm and munge.
export PALPEBRA_REQUIRE_SLURM=${PALPEBRA_REQUIRE_SLURM:-1}
# ... and the deploy recipes' shape check and the dataset's Python loader
# (tests/deploy) when python3-yaml or python3-numpy is missing.
export PALPEBRA_REQUIRE_PYYAML=${PALPEBRA_REQUIRE_PYYAML:-1}
# Likewise the Blender test of `palpebra shapes` (ctest label blender) when
# install-deps.sh could not install Debian's blender.
export PALPEBRA_REQUIRE_BLENDER=${PALPEBRA_REQUIRE_BLENDER:-1}
if [ "$preset" = asan ] && [ -z "${PALPEBRA_ASAN_ALL:-}" ]; then
  export PALPEBRA_TEST_SHORT=${PALPEBRA_TEST_SHORT:-1}
  bash scripts/build.sh asan test_geometry test_eyes test_head test_muscles test_lids test_expressions \
    test_behaviour test_evaluation test_io test_shapes test_fuzz test_soak
  release_only=$(grep -v '^#' tests/asan-release-only.txt | grep . | paste -sd'|')
  ctest --preset asan -j2 --timeout 900 \
    -L '^(geometry|eyes|head|muscles|lids|expressions|behaviour|evaluation|io|shapes|fuzz|soak)$' -E "^($release_only)\$"
  exit
fi
bash scripts/build.sh "$preset"
if [ "$preset" = asan ]; then export PALPEBRA_TEST_SHORT=${PALPEBRA_TEST_SHORT:-1}; fi
ctest --preset "$preset" -j2 --timeout 900
