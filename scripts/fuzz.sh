#!/usr/bin/env bash
# Fuzzes the input readers with libFuzzer (Debian's clang, ASan + UBSan): builds the fuzz
# targets of fuzz/ into build-fuzz/ (the g++ build in build/ is untouched) and runs each
# for the given time, starting from seed inputs of data/ and tests/data and from the
# corpus of earlier runs (build-fuzz/corpus/<target>, not committed). Prints executions,
# corpus size, coverage (edges/features) and findings per target; a finding (crash,
# sanitizer report, leak, timeout, out-of-memory, or a broken reader contract,
# fuzz/fuzz_support.hpp) is saved under
# build-fuzz/artifacts/<target>/ (emptied at the start of each run) and makes the script
# exit non-zero. Copy a finding into
# fuzz/corpus/<target>/ once fixed: the test suite replays that folder.
#
# Usage: scripts/fuzz.sh [seconds per target, default 60] [target ...]
#        scripts/fuzz.sh --build-only   # builds the targets and stops (scripts/test.sh does
#                                       # this before ctest, so the suite's run only fuzzes)
#   scripts/fuzz.sh 5                   # the short run of the test suite (label fuzz_run)
#   scripts/fuzz.sh 600 fuzz_tir        # a longer run of one target
#   FUZZ_FORK=2 scripts/fuzz.sh 3600    # an hour per target, two fuzzing processes each
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build_only=0
if [ "${1:-}" = "--build-only" ]; then
  build_only=1
  shift
fi
seconds=${1:-60}
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(fuzz_tir fuzz_tire_yaml fuzz_vehicle_yaml fuzz_scenario_yaml fuzz_model_yaml fuzz_sidecar_yaml
           fuzz_measurement_csv fuzz_rig_csv)
fi
jobs=$(nproc 2>/dev/null || echo 2)
build=${FUZZ_BUILD_DIR:-$root/build-fuzz}

if ! command -v clang++ >/dev/null; then
  echo "fuzz: clang++ not found (scripts/setup-debian.sh installs clang and libclang-rt-14-dev)" >&2
  exit 2
fi
cmake -S . -B "$build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DDECKHAND_FUZZ=ON -DDECKHAND_BUILD_TESTS=OFF -DDECKHAND_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j"$jobs" --target "${targets[@]}" >/dev/null
if [ $build_only -eq 1 ]; then
  echo "fuzz: targets built in $build"
  exit 0
fi

# Seeds: the project's own files, cut to at most 80 lines (libFuzzer mutates small inputs
# far faster; the readers' per-line logic is the same).
seed() {  # target file...
  local dir="$build/seeds/$1"
  shift
  mkdir -p "$dir"
  for f in "$@"; do head -n 80 "$f" > "$dir/$(basename "$f")"; done
}
seed fuzz_tir data/tires/*.tir tests/data/tir/*.tir
seed fuzz_tire_yaml data/tires/*.yaml
seed fuzz_vehicle_yaml data/vehicles/*.yaml
seed fuzz_scenario_yaml data/scenarios/*.yaml
seed fuzz_model_yaml fuzz/corpus/fuzz_model_yaml/*
seed fuzz_sidecar_yaml data/measurements/*.yaml
seed fuzz_measurement_csv data/measurements/*.csv
seed fuzz_rig_csv data/rig/*.csv

status=0
printf "%-22s %12s %10s %8s %12s %s\n" target executions exec/s corpus cov/ft findings
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  artifacts="$build/artifacts/$t"
  rm -rf "$artifacts"  # findings of an earlier run: copy them to fuzz/corpus/<target>/ before re-running
  mkdir -p "$corpus" "$artifacts"
  extra=()
  [ -d "fuzz/corpus/$t" ] && extra+=("fuzz/corpus/$t")
  log="$build/$t.log"
  # Run in an empty folder: inputs that name relative files find nothing of ours.
  work=$(mktemp -d)
  set +e
  (cd "$work" && "$build/fuzz/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
     ${FUZZ_FORK:+-fork=$FUZZ_FORK} -print_final_stats=1 -artifact_prefix="$artifacts/" \
     "$corpus" "$build/seeds/$t" "${extra[@]/#/$root/}" > "$log" 2>&1)
  rc=$?
  set -e
  rm -rf "$work"
  execs=$(grep -a -o 'stat::number_of_executed_units: *[0-9]*' "$log" | awk '{s += $2} END {print s + 0}')
  rate=$(grep -a -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | awk '{s += $2} END {print s + 0}')
  size=$(find "$corpus" -type f | wc -l)
  found=$(find "$artifacts" -type f | wc -l)
  # Coverage at the end: edges (cov) and features (ft) of libFuzzer's last status line.
  cov=$(grep -a -o -E 'cov: [0-9]+ ft: [0-9]+' "$log" | tail -1 | awk '{print $2 "/" $4}')
  printf "%-22s %12s %10s %8s %12s %s\n" "$t" "$execs" "$rate" "$size" "${cov:--}" "$found"
  if [ "$rc" -ne 0 ] || [ "$found" -ne 0 ]; then
    status=1
    echo "fuzz: $t: finding(s) in $artifacts (log: $log):" >&2
    grep -a -E "deckhand fuzz finding|ERROR: (AddressSanitizer|libFuzzer|LeakSanitizer)|runtime error|SUMMARY" "$log" | head -5 >&2 || true
  fi
done
exit $status
