#!/usr/bin/env bash
# Runs one libFuzzer target for a given time: scripts/fuzz.sh TARGET SECONDS [libFuzzer options]
#   scripts/fuzz.sh fuzz_journal 600
# Builds build-fuzz/ with clang (-DWEARLAB_FUZZ=ON: ASan, UBSan and libFuzzer) when needed.
# The corpus grows in build-fuzz/corpus/TARGET (seeded from fuzz/corpus/TARGET, which stays as
# committed); crashes, leaks and timeouts are written to build-fuzz/artifacts/TARGET/. The last
# lines give the executions, coverage (cov: edges, ft: features) and corpus size.
# Targets: fuzz_robot_model fuzz_mesh fuzz_study_spec fuzz_servo_table fuzz_gait_genes
#          fuzz_simulator_params fuzz_lap_log fuzz_telemetry fuzz_journal fuzz_urbi_reply
set -euo pipefail
if [[ $# -lt 2 ]]; then
  sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
target=$1
seconds=$2
shift 2
root=$(cd "$(dirname "$0")/.." && pwd)
build=${WEARLAB_FUZZ_BUILD:-$root/build-fuzz}
if [[ ! -d $root/fuzz/corpus/$target ]]; then
  echo "fuzz.sh: no seed corpus fuzz/corpus/$target (is '$target' a target?)" >&2
  exit 2
fi
if [[ ! -f $build/CMakeCache.txt ]]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWEARLAB_FUZZ=ON \
    -DWEARLAB_BUILD_TESTS=OFF -DWEARLAB_BUILD_BENCH=OFF ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER}
fi
cmake --build "$build" -j"${JOBS:-2}" --target "$target"
corpus=$build/corpus/$target
artifacts=$build/artifacts/$target
mkdir -p "$corpus" "$artifacts"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# leaks inside Debian's uninstrumented third-party libraries only (each one explained in the file)
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/scripts/lsan_suppressions.txt}
exec "$build/fuzz/$target" "$corpus" "$root/fuzz/corpus/$target" -max_total_time="$seconds" \
  -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 -artifact_prefix="$artifacts/" "$@"
