#!/usr/bin/env bash
# Renders the built-in cell phantom to a picture, building what is missing first.
#   scripts/render-phantom.sh [OUT.png] [confocal-render options...]
# Without options: the paramecium-18 phantom, back-to-front compositing (eq. 5) along oblique
# rays with trilinear sampling, central projection.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-phantom.png}"
shift || true
if [ $# -eq 0 ]; then
  set -- --phantom paramecium-18 --mode btf --traversal trilinear --threshold 40 \
    --transparency 0.9 --azimuth 25 --elevation 35 --zoom 1.8
fi
scripts/build.sh
echo "+ build/release/bin/confocal-render -o $out $*"
build/release/bin/confocal-render -o "$out" "$@"
echo "wrote $out"
