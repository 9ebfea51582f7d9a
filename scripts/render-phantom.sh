#!/usr/bin/env bash
# Renders the built-in cell phantom to a picture, building what is missing first.
#   scripts/render-phantom.sh [OUT.png] [confocal-render options...]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-phantom.png}"
shift || true
scripts/build.sh
echo "+ build/release/bin/confocal-render -o $out $*"
build/release/bin/confocal-render -o "$out" "$@"
echo "wrote $out"
