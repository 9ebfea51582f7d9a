#!/usr/bin/env bash
# Runs every test (GoogleTest, pvbatch and tool comparisons through CTest), building what is
# missing first. Extra arguments go to ctest, e.g. scripts/run-tests.sh -R Projection
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
echo "+ ctest --preset release -j $(nproc) $*"
ctest --preset release -j "$(nproc)" "$@"
