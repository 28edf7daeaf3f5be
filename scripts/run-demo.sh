#!/usr/bin/env bash
# The demo job on the embedded default: the bundled synthetic compartment, described by
# wltcl-cli and, when a display is available, shown in the GUI.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-"$root/build"}
scene="$root/resources/scenes/demo_truck.pcd"

echo "==> wltcl-cli info on the bundled synthetic scene $scene"
"$build/bin/wltcl-cli" --version
"$build/bin/wltcl-cli" info --cloud "$scene"

if [ -n "${DISPLAY:-}" ]; then
  echo "==> Starting the GUI on the same scene (close the window to finish)"
  "$build/bin/wltcl" "$scene"
else
  echo "==> No display: the GUI is skipped (run 'wltcl --offscreen' for a headless start)"
  "$build/bin/wltcl" --offscreen --quit-after 500 "$scene"
  echo "    the GUI started and stopped cleanly without a display"
fi
