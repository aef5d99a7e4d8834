#!/usr/bin/env bash
# Builds wearlab with -fsanitize=address,undefined -fno-sanitize-recover in build-sanitize/ and
# runs ctest there: any ASan or UBSan report fails its test.
#   scripts/sanitize.sh                   # everything (docs/hardening.md gives the time)
#   scripts/sanitize.sh study_tests -R 'StudySpec|Journal'   # one test binary, a ctest subset
#   scripts/sanitize.sh study_tests,physics_tests -R 'Journal|MeshLoader'   # several binaries
#   scripts/sanitize.sh --no-cli wear_tests,deal_tests,physics_tests,io_tests -L '^(wear|deal|physics|io)_tests$'
# The first argument, when given, is the build target (or a comma-separated list of them; the
# wearlab command is built too, as tests start it, unless --no-cli comes first: for suites that
# never start it); the rest go to ctest. Without ctest options the MPI tests (MpiStudy.*) run
# last, without leak checking (Open MPI's own leaks; see below).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${WEARLAB_SANITIZE_BUILD:-$root/build-sanitize}
cli_target=wearlab
if [[ ${1:-} == --no-cli ]]; then
  cli_target=
  shift
fi
targets=${1:-all}
[[ $# -gt 0 ]] && shift
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWEARLAB_SANITIZE=ON -DWEARLAB_BUILD_BENCH=OFF \
  ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER}
if [[ $targets == all ]]; then
  cmake --build "$build" -j"${JOBS:-2}"
else
  IFS=, read -r -a target_list <<< "$targets"
  cmake --build "$build" -j"${JOBS:-2}" --target $cli_target "${target_list[@]}"
fi
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# leaks inside Debian's uninstrumented third-party libraries only (each one explained in the file)
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/scripts/lsan_suppressions.txt}
cd "$build"
if [[ $# -gt 0 ]]; then
  exec ctest --output-on-failure -j"${JOBS:-2}" "$@"
fi
# Open MPI leaks at MPI_Finalize, partly from components it has already dlclose'd (frames in no
# module, so no suppression can name them): the MPI tests run with ASan and UBSan but no leak check
status=0
ctest --output-on-failure -j"${JOBS:-2}" -E '^MpiStudy\.' || status=$?
ASAN_OPTIONS=${ASAN_OPTIONS//detect_leaks=1/detect_leaks=0} ctest --output-on-failure -j"${JOBS:-2}" -R '^MpiStudy\.' ||
  status=$?
exit $status
