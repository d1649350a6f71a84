#!/usr/bin/env bash
# Installs every system package Deckhand needs on Debian 12 (bookworm), toolchain included.
# Idempotent: returns quickly when everything is already installed.
# Usage: scripts/setup-debian.sh   (as root, or as a user with sudo)
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake pkg-config git ca-certificates default-jre-headless
  # DDS (Fast DDS 2.9, its IDL code generator and tools)
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  # Eclipse Cyclone DDS 0.10 (C API, headers, CMake config; cyclonedds-tools has its `idlc`
  # IDL compiler): only for the interop/cyclone interoperability listener and its test,
  # optional (the build skips interop/cyclone when CycloneDDS is not found)
  cyclonedds-dev cyclonedds-tools
  # numerics
  libeigen3-dev libsundials-dev libceres-dev
  # CLI, config, logging, JSON
  libcli11-dev libyaml-cpp-dev libspdlog-dev libfmt-dev nlohmann-json3-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # MCAP recordings (recorder/mcap): chunk compression lz4 and zstd, CRC-32 from zlib
  liblz4-dev libzstd-dev zlib1g-dev
  # network-namespace test (tests/sim_core/node/netns_test.cpp): `ip netns`, `tc` (iproute2) and
  # nft random packet loss (nftables) where the kernel has no netem qdisc
  iproute2 nftables
  # DDS Security: scripts/make-test-pki.sh makes the test CA, certificates and signed documents
  openssl
  # fuzzing the input readers (scripts/fuzz.sh): clang with libFuzzer and the sanitizer runtimes,
  # and clang's OpenMP (SUNDIALS' CMake package requires OpenMP_C; a fresh Debian 12 without it
  # failed to configure the clang fuzz build)
  clang libclang-rt-14-dev libomp-dev
  # the operator-training web station (station/): Boost.Beast (HTTP + WebSocket, header-only,
  # in libboost-dev with Boost.Asio) serves the page and streams state; Debian's chromium runs
  # the station's real-browser test headless (skipped where absent)
  libboost-dev chromium
)
# The independent MCAP check (tests/recorder/js) reads recordings with the npm package @mcap/core
# under Node.js: Debian's nodejs and npm, unless a Node.js (with its own npm) is installed already.
if ! command -v node >/dev/null 2>&1; then
  PACKAGES+=(nodejs npm)
elif ! command -v npm >/dev/null 2>&1; then
  PACKAGES+=(npm)
fi

# The pinned npm packages of that check (package-lock.json), after the system packages.
install_npm_packages() {
  bash "$(dirname "$0")/../tests/recorder/js/install.sh"
  bash "$(dirname "$0")/../tests/station/browser/install.sh"
}

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages present"
  install_npm_packages
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
# Package lists are missing on a fresh minimal system; refresh them when they are.
if [ -z "$(ls -A /var/lib/apt/lists 2>/dev/null | grep -v -e lock -e partial)" ]; then
  $SUDO apt-get update -q
fi
if ! $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"; then
  # Stale lists: refresh once and retry.
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
install_npm_packages
echo "setup: done"
