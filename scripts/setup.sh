#!/usr/bin/env bash
# Installs the Debian packages superion needs. Idempotent: installs only what is missing.
# Works as root, or through sudo for another user.
#   scripts/setup.sh              what the build, the demo and the test suite need
#   scripts/setup.sh --hardening  also clang and its sanitizer/libFuzzer runtime (scripts/fuzz.sh)
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache git
  libeigen3-dev libflann-dev
  libopencv-dev libopencv-contrib-dev
  libpcl-dev
  cyclonedds-dev cyclonedds-tools libcycloneddsidl0
  libgtest-dev libgmock-dev libbenchmark-dev
  libncurses-dev libyaml-cpp-dev libsqlite3-dev sqlite3 libzstd-dev
  libcli11-dev libspdlog-dev libfmt-dev
  iproute2 tmux openssl jq
)

# The fuzzers need clang and libclang_rt.fuzzer (docs/hardening.md); llvm-symbolizer names frames.
if [ "${1:-}" = --hardening ]; then packages+=(clang libclang-rt-14-dev llvm-14); fi

# Node.js and npm run the independent bag reader test; machines of this kind usually have them.
if ! command -v npm >/dev/null 2>&1; then packages+=(nodejs npm); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "setup: need root or sudo to install: ${missing[*]}" >&2
  exit 1
fi

echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
