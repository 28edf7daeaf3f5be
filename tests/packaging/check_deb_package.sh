#!/usr/bin/env bash
# Builds the .deb with CPack, unpacks it into a temporary root and runs wltcl-cli from there.
set -euo pipefail
build=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$build" && cpack -G DEB -B "$work/out" > "$work/cpack.log" 2>&1) || { cat "$work/cpack.log"; exit 1; }
package=$(ls "$work"/out/*.deb)
echo "package: $(basename "$package")"
dpkg-deb --field "$package" Depends | grep -q libqt6 || { echo "FAIL: no Qt6 dependency declared"; exit 1; }
dpkg-deb -x "$package" "$work/root"
for file in usr/bin/wltcl usr/bin/wltcl-cli usr/bin/wltcl-sim usr/share/applications/wltcl.desktop \
            usr/share/metainfo/org.wltcl.wltcl.metainfo.xml usr/share/icons/hicolor/scalable/apps/wltcl.svg; do
  [ -e "$work/root/$file" ] || { echo "FAIL: $file missing from the package"; exit 1; }
done
version=$("$work/root/usr/bin/wltcl-cli" --version)
echo "$version"
grep -q "wltcl-cli 0.1.0" <<<"$version"
"$work/root/usr/bin/wltcl-sim" --version | grep -q "wltcl-sim 0.1.0" || { echo "FAIL: the packaged wltcl-sim does not run"; exit 1; }
