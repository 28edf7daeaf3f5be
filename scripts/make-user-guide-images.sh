#!/usr/bin/env bash
# Makes the pictures of docs/user-guide.md: the GUI on the simulated bay, driven by a script under
# Xvfb, so the guide shows what the current build really looks like.
# Usage: scripts/make-user-guide-images.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-"$root/build"}
images="$root/docs/images"
mkdir -p "$images"
script=$(mktemp)
cat > "$script" <<SCRIPT
screenshot-dialog calibration $images/calibration-wizard.png
scan
screenshot $images/scan.png
screenshot-dialog site-setup $images/site-setup.png
locate
screenshot $images/locate-truck.png
screenshot-dialog settings $images/settings.png
quit
SCRIPT
xvfb-run -a -s "-screen 0 1600x1000x24" "$build/bin/wltcl" --simulated --seed 42 --script "$script"
rm -f "$script"
ls -1 "$images"
