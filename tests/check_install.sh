#!/usr/bin/env bash
# The install test (ctest: Install.IntoAPrefixRunsFromThere): installs the build into a
# temporary prefix, then checks that what is there works on its own.
#   - bin/waterpaint-cli --version, and a render of the installed demo painting;
#   - the installed app finds its assets in share/waterpaint/ with the source tree out of
#     reach (hidden under an empty tmpfs in a mount namespace of its own, where unshare can
#     make one: as root), and runs a few seconds under SDL's offscreen driver;
#   - the desktop entry, the metainfo and the file type pass their validators.
# usage: check_install.sh BUILD_DIR SOURCE_DIR VERSION
set -euo pipefail
build=$1 source=$2 version=$3
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

cmake --install "$build" --prefix "$prefix" >"$prefix.log" 2>&1 || {
  cat "$prefix.log"
  fail "cmake --install"
}
rm -f "$prefix.log"
for f in bin/waterpaint bin/waterpaint-cli share/waterpaint/assets/demo.json \
  share/applications/waterpaint.desktop share/metainfo/io.github.waterpaint.Waterpaint.metainfo.xml \
  share/mime/packages/waterpaint.xml share/icons/hicolor/scalable/apps/waterpaint.svg \
  share/icons/hicolor/48x48/apps/waterpaint.png share/icons/hicolor/256x256/apps/waterpaint.png \
  share/man/man1/waterpaint.1 share/man/man1/waterpaint-cli.1; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
[ ! -e "$prefix/share/waterpaint/assets/desktop" ] || fail "the desktop files went into the assets"

cd "$prefix"
[ "$(bin/waterpaint-cli --version)" = "waterpaint-cli $version" ] || fail "waterpaint-cli --version"
out=$(bin/waterpaint-cli render share/waterpaint/assets/demo.json -o demo.png) || fail "render: $out"
[ "$(head -c 4 demo.png | tail -c 3)" = "PNG" ] || fail "render wrote no PNG"
echo "render of the installed demo: $out"

# The app, from the prefix, with the source tree (and its assets) hidden.
check_app() {
  local version_out
  version_out=$("$prefix/bin/waterpaint" --version)
  [ "$version_out" = "waterpaint $version
assets: $prefix/share/waterpaint/assets" ] || fail "the installed app's assets: $version_out"
  # It starts on the demo painting and keeps running (timeout's 124) until stopped.
  local rc=0
  HOME="$prefix/home" SDL_VIDEODRIVER=offscreen timeout 4 "$prefix/bin/waterpaint" >/dev/null 2>&1 || rc=$?
  [ "$rc" -eq 124 ] || fail "the installed app exited $rc instead of running"
}
export -f check_app fail
export prefix version
if unshare -m true 2>/dev/null; then
  unshare -m bash -c "mount -t tmpfs none '$source' && [ -z \"\$(ls -A '$source')\" ] && check_app" ||
    fail "the installed app with the source tree hidden"
  echo "the installed app runs with the source tree hidden"
else
  echo "no mount namespace here (not root): the installed app runs beside the source tree"
  check_app
fi

desktop-file-validate share/applications/waterpaint.desktop || fail "desktop-file-validate"
appstreamcli validate --no-net share/metainfo/io.github.waterpaint.Waterpaint.metainfo.xml ||
  fail "appstreamcli validate"
xmllint --noout share/mime/packages/waterpaint.xml || fail "the MIME type's XML"
grep -q "MimeType=application/x-waterpaint;" share/applications/waterpaint.desktop ||
  fail "the desktop entry does not open .wpaint files"
echo "installed, run and validated in $prefix"
