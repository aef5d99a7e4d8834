#!/usr/bin/env bash
# Configures and builds wearlab (Release) in ./build: every target, or only those named.
#   scripts/build.sh            # everything: the program, the tests, the benchmarks
#   scripts/build.sh wearlab    # only the program (what scripts/run.sh needs)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
if [ $# -eq 0 ]; then
  cmake --build build -j"$jobs"
else
  cmake --build build -j"$jobs" --target "$@"
fi
