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
# libGLX/libGLdispatch do show in `ldd armor_tracker`: Debian's libopencv-core links them
# (docs/deploy.md). The package itself must not name them, nor MuJoCo or EGL.
for bad in mujoco libegl libgl1 libgles libglx libglvnd libopengl; do
  if grep -qi "$bad" <<< "$depends"; then echo "FAIL: depends on $bad"; fail=1; fi
done
for want in ./usr/bin/armor_tracker ./usr/share/armor_tracker/default.yaml PROTOCOL.md; do
  if ! grep -q "$want" <<< "$contents"; then echo "FAIL: $want missing from the package"; fail=1; fi
done
for unwanted in bin/aimloop scenarios/ models/; do
  if grep -q "$unwanted" <<< "$contents"; then echo "FAIL: $unwanted must not be in the robot package"; fail=1; fi
done
grep -q "libopencv" <<< "$depends" || { echo "FAIL: expected an OpenCV dependency"; fail=1; }

# The installed binary finds the installed config beside it (BINDIR/../share), whatever the
# prefix: unpack into a staging root and run it from there.
stage="$work/root"
dpkg-deb -x "$deb" "$stage"
tracker="$stage/usr/bin/armor_tracker"
config="$stage/usr/share/armor_tracker/default.yaml"
if ! "$tracker" --help | grep -qF "(default: $config when present)"; then
  echo "FAIL: the staged armor_tracker --help does not name $config"; "$tracker" --help | grep -F -- --config; fail=1
fi
# The valid config loads: the run gets as far as the camera URI (status 2, no config error).
set +e
out=$("$tracker" --camera nosuchscheme:x 2>&1); status=$?
set -e
if [ "$status" != 2 ] || grep -q "config:" <<< "$out" || ! grep -q "nosuchscheme" <<< "$out"; then
  echo "FAIL: staged run with a bad camera URI: status $status (want 2, failing on the URI): $out"; fail=1
fi
# And it is that file that loads: a broken copy is reported by its staged path.
echo "no_such_key: 1" >> "$config"
set +e
out=$("$tracker" --camera nosuchscheme:x 2>&1); status=$?
set -e
if [ "$status" != 2 ] || ! grep -qF "config: $config: " <<< "$out"; then
  echo "FAIL: the staged tracker did not load $config (status $status): $out"; fail=1
fi
exit $fail
