#!/usr/bin/env bash
# Installs the Debian packages that are missing, then configures and builds the release preset
# (build/release). Safe to run again: each step only does what is left to do.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-debian.sh
echo "+ cmake --preset release"
cmake --preset release >build-configure.log 2>&1 || { cat build-configure.log; exit 1; }
rm -f build-configure.log
echo "+ cmake --build --preset release"
cmake --build --preset release -j "$(nproc)"
