#!/usr/bin/env bash
# The demo on the embedded default: a synthetic loading bay with a truck, scanned by the
# rotating-LiDAR model, located by wltcl-cli, and shown in the GUI when a display is available.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-"$root/build"}
cli="$build/bin/wltcl-cli"
demo="$build/demo"

echo "==> $("$cli" --version)"
echo "==> Scanning a synthetic truck into $demo (wltcl-cli dataset)"
"$cli" dataset --out "$demo" --count 1 --seed 42 2>/dev/null
echo "==> Locating its compartment (wltcl-cli locate)"
set +e
"$cli" locate --cloud "$demo/truck_0000.pcd" --output "$demo/result.json"
status=$?
set -e
python3 - "$demo/result.json" "$demo/truck_0000.json" <<'PY' || cat "$demo/result.json"
import json, sys
result, truth = (json.load(open(p)) for p in sys.argv[1:3])
print(f"    status: {result['status']} {result['reason']}  ({result['points_in']} points, "
      f"{result['timing_ms']['total']:.0f} ms)")
for label, found, true in zip(result['keypoint_labels'], result['keypoints'], truth['keypoints']):
    error = sum((a - b) ** 2 for a, b in zip(found, true)) ** 0.5
    print(f"    {label:20s} {found[0]:8.3f} {found[1]:8.3f} {found[2]:8.3f}   error {error * 1000:5.1f} mm")
box = result.get('loadable_region') or {}
if box:
    print(f"    loadable region {box['length']:.2f} x {box['width']:.2f} x {box['height']:.2f} m, "
          f"{box['volume']:.1f} m3")
PY
echo "    full result: $demo/result.json (exit code $status)"

if [ -n "${DISPLAY:-}" ]; then
  echo "==> Starting the GUI on the scanned truck (close the window to finish)"
  "$build/bin/wltcl" --simulated-plc --locate "$demo/truck_0000.pcd"
else
  echo "==> No display: starting the GUI headless (wltcl --offscreen) to check it runs"
  "$build/bin/wltcl" --offscreen --simulated-plc --locate --quit-after 3000 "$demo/truck_0000.pcd" 2>/dev/null
  echo "    the GUI started and stopped cleanly"
fi
