# Shared by scripts/run and scripts/test: install what is missing, configure, build.
# Sourced, not run.

# Every Debian package the project needs to build, test and run. One list, one place.
WATERPAINT_PACKAGES=(
  cmake g++ make pkg-config
  libeigen3-dev nlohmann-json3-dev
  libopencv-dev libstb-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev
  libsdl2-dev libimgui-dev libgl-dev libegl-dev libgl1-mesa-dri libegl-mesa0
  xvfb xauth xdotool imagemagick fonts-dejavu-core
  desktop-file-utils appstream libxml2-utils dpkg-dev
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev ffmpeg
  python3
)

# Installs the packages that are not installed yet; does nothing when all are there.
ensure_packages() {
  local missing=() p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "==> Installing missing Debian packages: ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -ne 0 ] && sudo=(sudo)
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q >/dev/null
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}" >/dev/null
}

# configure_and_build BUILD_DIR [cmake options...]; builds $WATERPAINT_TARGETS when set, else all
configure_and_build() {
  local dir=$1
  shift
  cmake -S "$WATERPAINT_ROOT" -B "$dir" "$@" >"$dir.configure.log" 2>&1 || {
    cat "$dir.configure.log"
    return 1
  }
  cmake --build "$dir" -j "$(nproc)" ${WATERPAINT_TARGETS:+--target $WATERPAINT_TARGETS}
}

WATERPAINT_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
