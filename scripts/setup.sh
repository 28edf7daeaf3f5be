#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine: install what is missing, build, then either run
# the demo (`demo`) or the whole test suite (`test`). Safe to re-run: installs and builds are
# incremental.
set -euo pipefail

job=${1:-demo}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${WLTCL_BUILD_DIR:-"$root/build"}
jobs=$(nproc)

step() { echo; echo "==> $*"; }

case "$job" in
  demo|test) ;;
  *) echo "usage: $0 demo|test" >&2; exit 2 ;;
esac

step "Installing missing dependencies (Debian 12 packages)"
"$root/scripts/install-dependencies.sh"

step "Configuring into $build"
launcher=()
if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}"

step "Building with $jobs parallel jobs"
cmake --build "$build" --parallel "$jobs"

if [ "$job" = demo ]; then
  "$root/scripts/run-demo.sh" "$build"
else
  step "Running the test suite (GUI and rendering tests under xvfb-run)"
  xvfb-run -a -s "-screen 0 1600x1200x24" \
    ctest --test-dir "$build" --output-on-failure --parallel "$jobs" --timeout 900
fi
