#!/usr/bin/env bash
# The main job: installs what is missing, builds the wearlab program only (not the tests and
# benchmarks: scripts/test.sh builds those), runs the default study and shows its result.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh wearlab
out="${1:-wearlab-out/quick}"
./build/src/cli/wearlab study --out "$out" --resume
