#!/usr/bin/env bash
# Builds the robot's .deb with CPack and checks it: the tracker side only, and no
# dependency on MuJoCo, EGL or OpenGL. Usage: check_deb.sh BUILD_DIR
set -euo pipefail
build_dir="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
(cd "$build_dir" && cpack -G DEB -B "$work" > "$work/cpack.log" 2>&1) || { cat "$work/cpack.log"; exit 1; }
deb=$(ls "$work"/armor-tracker_*.deb)
depends=$(dpkg-deb -f "$deb" Depends)
contents=$(dpkg-deb -c "$deb")
echo "package: $(basename "$deb")"
echo "depends: $depends"
fail=0
for bad in mujoco libegl libgl1 libopengl libglvnd; do
  if grep -qi "$bad" <<< "$depends"; then echo "FAIL: depends on $bad"; fail=1; fi
done
for want in ./usr/bin/armor_tracker ./usr/share/armor_tracker/default.yaml PROTOCOL.md; do
  if ! grep -q "$want" <<< "$contents"; then echo "FAIL: $want missing from the package"; fail=1; fi
done
for unwanted in bin/aimloop scenarios/ models/; do
  if grep -q "$unwanted" <<< "$contents"; then echo "FAIL: $unwanted must not be in the robot package"; fail=1; fi
done
grep -q "libopencv" <<< "$depends" || { echo "FAIL: expected an OpenCV dependency"; fail=1; }
exit $fail
