#!/usr/bin/env bash
# Installs the system packages, builds, and runs the whole test suite (ctest).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
bash scripts/build.sh
# The libFuzzer targets (clang, ASan, UBSan) are built here, so that the suite's short fuzz
# run (label fuzz_run) only fuzzes.
if command -v clang++ >/dev/null; then
  FUZZ_BUILD_DIR="$(pwd)/build/fuzz-clang" bash scripts/fuzz.sh --build-only
fi
jobs=$(nproc 2>/dev/null || echo 2)
cd build && ctest --output-on-failure -j"$jobs" --timeout 600
