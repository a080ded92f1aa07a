#!/usr/bin/env bash
# The package test (ctest: Install.TheDebianPackageDeclaresItsDependencies): `cpack -G DEB`
# in the build folder, then the package's control fields, that apt can resolve its
# dependencies, and that its programs run from its unpacked files.
# usage: check_package.sh BUILD_DIR VERSION
set -euo pipefail
build=$1 version=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# A package folder of its own, so that a parallel build or test does not see half of it.
(cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/out" >cpack.log 2>&1) || {
  cat "$work/cpack.log"
  fail "cpack -G DEB"
}
deb=$(ls "$work"/out/waterpaint_"$version"_*.deb)
[ "$(dpkg-deb -f "$deb" Package)" = waterpaint ] || fail "the package's name"
[ "$(dpkg-deb -f "$deb" Version)" = "$version" ] || fail "the package's version"
depends=$(dpkg-deb -f "$deb" Depends)
for d in libsdl2 libopencv-core libavcodec libstdc++6 fonts-dejavu-core libgl1-mesa-dri; do
  [[ $depends == *"$d"* ]] || fail "Depends lacks $d: $depends"
done
echo "Depends: $depends"
apt-get install -s "$deb" >"$work/apt.log" 2>&1 || {
  cat "$work/apt.log"
  fail "apt cannot resolve the package's dependencies"
}
contents=$(dpkg-deb -c "$deb")
for f in ./usr/bin/waterpaint ./usr/bin/waterpaint-cli ./usr/share/applications/waterpaint.desktop \
  ./usr/share/mime/packages/waterpaint.xml ./usr/share/waterpaint/assets/demo.json; do
  grep -q " $f\$" <<<"$contents" || fail "the package lacks $f"
done
dpkg-deb -x "$deb" "$work/root"
[ "$("$work/root/usr/bin/waterpaint-cli" --version)" = "waterpaint-cli $version" ] ||
  fail "the packaged waterpaint-cli --version"
[ "$("$work/root/usr/bin/waterpaint" --version | tail -n 1)" = "assets: $work/root/usr/share/waterpaint/assets" ] ||
  fail "the packaged app does not find its assets"
echo "packaged: $(basename "$deb"), $(stat -c %s "$deb") bytes"
