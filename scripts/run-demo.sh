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

echo "==> A real sweep on the simulated devices (PLC over Modbus TCP, LiDAR over UDP): wltcl-cli scan --simulated"
"$cli" scan --simulated --seed 42 --speed 30 --output "$demo/scan.json" 2>/dev/null || true
python3 - "$demo/scan.json" <<'PY' || true
import json, sys
d = json.load(open(sys.argv[1]))
print(f"    scan {d['scan']['state']}: {d['scan']['points']} points, {d['scan']['lidar']['packets']} LiDAR packets; "
      f"{d.get('summary', '')}; published to the PLC: {d.get('published')}")
PY

if [ -n "${DISPLAY:-}" ]; then
  echo "==> Starting the GUI on the simulated bay: it scans and locates at once (close the window to finish)"
  "$build/bin/wltcl" --simulated --seed 42 --locate
else
  echo "==> No display: the GUI headless (wltcl --offscreen) scans and locates on the simulated bay"
  printf 'locate\nsave-result %s\nquit\n' "$demo/gui_result.json" > "$demo/gui_script.txt"
  "$build/bin/wltcl" --offscreen --simulated --seed 42 --script "$demo/gui_script.txt" 2>/dev/null
  echo "    the GUI located the truck: $demo/gui_result.json"
fi
