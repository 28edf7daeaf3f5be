#!/usr/bin/env bash
# Fails when any executable in the folder loads a Qt5 library, or none loads Qt6 at all.
set -u
folder=$1
checked=0
qt6=0
failed=0
for binary in "$folder"/*; do
  [ -f "$binary" ] && [ -x "$binary" ] || continue
  libraries=$(ldd "$binary" 2>/dev/null) || continue
  checked=$((checked + 1))
  if grep -q 'libQt5' <<<"$libraries"; then
    echo "FAIL: $(basename "$binary") loads Qt5:"
    grep 'libQt5' <<<"$libraries" | sed 's/^/    /'
    failed=1
  fi
  if grep -q 'libQt6' <<<"$libraries"; then qt6=$((qt6 + 1)); fi
done
echo "checked $checked binaries, $qt6 load Qt6"
[ "$checked" -gt 0 ] || { echo "FAIL: no binaries found in $folder"; exit 1; }
[ "$qt6" -gt 0 ] || { echo "FAIL: no binary loads Qt6"; exit 1; }
exit $failed
