#!/usr/bin/env bash
# Accuracy and timing of whole scans on the simulated devices (real Modbus TCP and UDP on
# loopback, real time): `bench/device_scan_eval.sh BUILD_DIR SPEED FIRST_SEED COUNT`, SPEED in deg/s,
# or fine / fast: the speed the site's plan picks for that line spacing (issue 14). When
# ../shared/realdata holds the OpenMATERIAL drop-side truck, one more scan parks it in the bay of
# the first seed (`--truck-mesh`) and is scored against bench/data/openmaterial_truck_truth.json.
set -euo pipefail
build=${1:-build}; speed=${2:-30}; first=${3:-7101}; count=${4:-10}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
model="$here/../../shared/realdata/truck_mesh_openmaterial/truck_example.gltf"
out=$(mktemp -d)
case "$speed" in
  fine|fast) how=(--density "$speed") ;;
  *) how=(--speed "$speed") ;;
esac
for ((seed = first; seed < first + count; ++seed)); do
  "$build/bin/wltcl-cli" scan --simulated --seed "$seed" "${how[@]}" --output "$out/$seed.json" 2>/dev/null || true
done
if [[ -f "$model" ]]; then
  "$build/bin/wltcl-cli" scan --simulated --seed "$first" "${how[@]}" --truck-mesh "$model" \
    --truck-mesh-skip Truck_Bed_Cover_Canvas --truck-pose 4,2.25,0 \
    --truck-truth "$here/data/openmaterial_truck_truth.json" --output "$out/openmaterial.json" 2>/dev/null || true
else
  echo "OpenMATERIAL truck absent ($model): seeds only" >&2
fi
python3 - "$out" "$speed" <<'PY'
import json, pathlib, statistics, sys
rows = [json.load(open(p)) for p in sorted(pathlib.Path(sys.argv[1]).glob("*.json"))]
errors = [r["simulation"]["relative_error_percent"] for r in rows if "relative_error_percent" in r.get("simulation", {})]
located = sum(1 for r in rows if r.get("result", {}).get("status") == "ok")
print(f"sweep {sys.argv[2]}, {len(rows)} scans, {located} located")
plans = [r["scan"]["plan"] for r in rows if "summary" in r["scan"].get("plan", {})]
if plans:
    print("plan, first scan:", plans[0]["summary"])
times = [r["press_to_corners_s"] for r in rows if "press_to_corners_s" in r]
if times:
    print(f"press to corners s: median {statistics.median(times):.1f}, max {max(times):.1f}")
print(f"within 5 %: {sum(e < 5 for e in errors)}/{len(rows)}, within 10 %: {sum(e < 10 for e in errors)}/{len(rows)}")
if errors:
    print(f"relative error %: mean {statistics.mean(errors):.2f}, median {statistics.median(errors):.2f}, max {max(errors):.2f}")
print("points per scan: median", statistics.median(r["scan"]["points"] for r in rows))
print("last line to cloud ms: median", round(statistics.median(r["scan"]["last_line_to_cloud_ms"] for r in rows), 1))
print("locate ms: median", round(statistics.median(r["result"]["timing_ms"]["total"] for r in rows if "result" in r), 1))
to_corners = [r["last_line_to_corners_ms"] for r in rows if "last_line_to_corners_ms" in r]
if to_corners:
    print(f"last line to corners at the PLC ms: median {statistics.median(to_corners):.1f}, max {max(to_corners):.1f}")
print("lost LiDAR packets:", sum(r["scan"]["lidar"]["lost_packets"] for r in rows))
mesh = pathlib.Path(sys.argv[1]) / "openmaterial.json"
if mesh.exists():
    r = json.load(open(mesh))
    print("OpenMATERIAL truck:", r.get("result", {}).get("status"), "error %:",
          r.get("simulation", {}).get("relative_error_percent"), "press to corners s:", r.get("press_to_corners_s"))
for path, r in zip(sorted(pathlib.Path(sys.argv[1]).glob("*.json")), rows):
    if r.get("result", {}).get("status") != "ok":
        print(f"seed {path.stem}: {r.get('result', {}).get('status', r['scan']['state'])}: {r.get('summary', r['scan'].get('reason', ''))}")
PY
rm -rf "$out"
