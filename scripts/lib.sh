# Shared by the naoxcs scripts: install what is missing, configure and build incrementally.
# Sourced, not run. Sets NAOXCS_ROOT and NAOXCS_BUILD.

NAOXCS_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
NAOXCS_BUILD="$NAOXCS_ROOT/build"  # the release build; naoxcs_build --sanitize switches it

# Debian packages the build, the tests and the experiment plots need.
NAOXCS_PACKAGES=(
  build-essential cmake pkg-config clang-format
  clang libclang-rt-dev
  cyclonedds-dev cyclonedds-tools
  libddsc0debian openssl  # DDS Security plugins; scripts/make-keystore.sh
  libopencv-dev libeigen3-dev
  libcli11-dev nlohmann-json3-dev libcpp-httplib-dev
  libedit-dev  # the console's terminal line editor (BSD licence)
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
  opencv-doc  # real photographs for the vision tests (tests/data/images/real_photos.txt)
  chromium
)
# Wanted as commands: a machine may already have them from another packaging of Node.js (whose
# nodejs package carries npm and conflicts with Debian's npm), so only a missing command counts.
NAOXCS_COMMANDS=(node:nodejs npm:npm)

naoxcs_log() { printf '\033[1m==> %s\033[0m\n' "$*" >&2; }

# naoxcs_ensure_packages [extra packages...]: installs whatever of the list is missing.
naoxcs_ensure_packages() {
  local missing=() pkg
  for pkg in "${NAOXCS_PACKAGES[@]}" "$@"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' || missing+=("$pkg")
  done
  local entry
  for entry in "${NAOXCS_COMMANDS[@]}"; do
    command -v "${entry%%:*}" >/dev/null 2>&1 || missing+=("${entry#*:}")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local cmd="apt-get update && apt-get install -y --no-install-recommends ${missing[*]}"
  if [ "$(id -u)" -eq 0 ]; then
    naoxcs_log "installing ${missing[*]}"
    DEBIAN_FRONTEND=noninteractive bash -c "$cmd" >"${TMPDIR:-/tmp}/naoxcs-apt.log" 2>&1 || {
      tail -n 30 "${TMPDIR:-/tmp}/naoxcs-apt.log" >&2
      echo "error: installing packages failed (full log: ${TMPDIR:-/tmp}/naoxcs-apt.log)" >&2
      exit 1
    }
  else
    echo "naoxcs needs these Debian packages: ${missing[*]}" >&2
    echo "Install them as root, then run this again:" >&2
    echo "  sudo sh -c '$cmd'" >&2
    exit 1
  fi
}

# naoxcs_build [--sanitize]: configures (once) and builds; sets NAOXCS_BUILD.
naoxcs_build() {
  local flags=(-DNAOXCS_SANITIZE=OFF)
  NAOXCS_BUILD="$NAOXCS_ROOT/build"
  if [ "${1:-}" = "--sanitize" ]; then
    # The sanitizer build is for the tests; its benchmark figures would mean nothing.
    flags=(-DNAOXCS_SANITIZE=ON -DNAOXCS_BUILD_BENCH=OFF)
    NAOXCS_BUILD="$NAOXCS_ROOT/build-asan"
  fi
  # Configuring every time is cheap and picks up folders that joined the build since.
  naoxcs_log "configuring $NAOXCS_BUILD"
  mkdir -p "$NAOXCS_BUILD"
  cmake -S "$NAOXCS_ROOT" -B "$NAOXCS_BUILD" "${flags[@]}" >"$NAOXCS_BUILD/configure.log" 2>&1 || {
    cat "$NAOXCS_BUILD/configure.log" >&2
    echo "error: configuring failed" >&2
    exit 1
  }
  naoxcs_log "building ($NAOXCS_BUILD)"
  cmake --build "$NAOXCS_BUILD" -j "$(nproc)"
}
