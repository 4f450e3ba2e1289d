#!/usr/bin/env bash
# Fuzzes every loader with libFuzzer (the `fuzz` preset: clang, ASan + UBSan).
#   scripts/fuzz.sh [SECONDS] [FORMAT...]
# Runs each target (fuzz/<format>.cpp) for SECONDS (default 60), two at a time
# (PALPEBRA_FUZZ_JOBS), from its seeds: fuzz/corpus/<format>/, the matching
# files of tests/data, and tests/data/fuzz-regressions/<format>/. Work and
# findings stay in build/fuzz/work/<format>/ (corpus/, artifacts/, log.txt).
# Environment: PALPEBRA_FUZZ_JOBS (targets at a time, 2), PALPEBRA_FUZZ_WORK
# (the work folder), PALPEBRA_FUZZ_NO_BUILD=1 (use the targets already built).
# A long run, one target at a time, at low priority:
#   PALPEBRA_FUZZ_JOBS=1 PALPEBRA_FUZZ_WORK=build/fuzz/long nice -n 19 scripts/fuzz.sh 3600
# Exits non-zero when any target reports a crash, a leak, a timeout, running out
# of memory or a sanitizer error; the inputs that did it are kept in artifacts/.
# Found one? Copy it to tests/data/fuzz-regressions/<format>/ (the fuzz
# regression test replays it), fix the loader, run again.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
[ $# -gt 0 ] && shift
formats=(obj gltf rig_json calibration_json calibration_csv behaviour_toml behaviour_json gaze_csv livelink_csv)
[ $# -gt 0 ] && formats=("$@")
jobs=${PALPEBRA_FUZZ_JOBS:-2}
workdir=${PALPEBRA_FUZZ_WORK:-build/fuzz/work}  # a long run beside CI's: its own folder

if [ -z "${PALPEBRA_FUZZ_NO_BUILD:-}" ]; then
  bash scripts/build.sh fuzz
fi

# Seeds from the project's own test files, by format.
seeds_of() {
  case "$1" in
    obj) echo tests/data/obj/*.obj tests/data/bad-inputs/*.obj ;;
    gltf) echo tests/data/gltf/* tests/data/bad-inputs/*.gltf tests/data/bad-inputs/*.glb ;;
    rig_json) echo tests/data/bad-inputs/rig_*.json ;;
    calibration_json) echo tests/data/bad-inputs/calibration_*.json ;;
    calibration_csv) echo tests/data/bad-inputs/targets_*.csv ;;
    behaviour_toml) echo tests/data/behaviour/*.toml tests/data/bad-inputs/spec_*.toml ;;
    behaviour_json) echo tests/data/bad-inputs/spec_*.json ;;
    gaze_csv) echo tests/data/bad-inputs/gaze_*.csv ;;
    livelink_csv) echo tests/data/bad-inputs/livelink_*.csv tests/data/livelink/*.csv ;;
  esac
}

run_one() {
  local f=$1 work=$workdir/$1
  mkdir -p "$work/corpus" "$work/artifacts" "$work/seeds"
  for s in $(seeds_of "$f") fuzz/corpus/"$f"/* tests/data/fuzz-regressions/"$f"/*; do
    [ -f "$s" ] && cp "$s" "$work/seeds/"
  done
  local rc=0
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "build/fuzz/fuzz/fuzz_$f" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=32768 \
    -dict="fuzz/dict/$f.dict" -artifact_prefix="$work/artifacts/" -print_final_stats=1 \
    "$work/corpus" "$work/seeds" >"$work/log.txt" 2>&1 || rc=$?
  echo "$rc" >"$work/rc"
  local runs
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/log.txt" | grep -o '[0-9]*$' || echo "?")
  if [ "$rc" -eq 0 ]; then
    echo "fuzz: $f: ok, $seconds s, $runs runs, corpus $(ls "$work/corpus" | wc -l) inputs"
  else
    echo "fuzz: $f: FAILED (exit $rc) after $runs runs; see $work/log.txt and $work/artifacts/:" >&2
    grep -E 'ERROR: |SUMMARY: |fuzz contract broken|Test unit written' "$work/log.txt" | head -5 >&2 || true
  fi
}

rm -f "$workdir"/*/rc
running=0
for f in "${formats[@]}"; do
  [ -x "build/fuzz/fuzz/fuzz_$f" ] || { echo "fuzz: no target fuzz_$f (formats: ${formats[*]})" >&2; exit 2; }
  if [ "$running" -ge "$jobs" ]; then wait -n || true; running=$((running - 1)); fi
  run_one "$f" &
  running=$((running + 1))
done
wait
failed=0
for f in "${formats[@]}"; do
  rc=$(cat "$workdir/$f/rc" 2>/dev/null || echo 1)
  [ "$rc" -eq 0 ] || failed=$((failed + 1))
done
if [ "$failed" -gt 0 ]; then
  echo "fuzz: $failed of ${#formats[@]} targets found problems; inputs in $workdir/<format>/artifacts/" >&2
  exit 1
fi
echo "fuzz: all ${#formats[@]} targets ran $seconds s with no crash, leak, timeout or sanitizer report"
