#!/usr/bin/env bash
# The Hanning filter's resolution study (docs/hanning.md, "Resolution study"): builds
# HanningResolutionStudy, renders the phantom's clean volume made isotropic and the same
# sub-sampled in z by 2, 4, 6, 8 with the paper's method (unfiltered, the filter in both units
# and both reads, trilinear sampling with and without it, a z-interpolation of the stack),
# prints the table (PSNR, SSIM, terrace energy against the isotropic rendering, times) and
# writes the factor-6 thumbnails to docs/images/resolution-*.png.
#   scripts/hanning-resolution-study.sh [BUILD_DIR] [HanningResolutionStudy options...]
# Defaults: build/release, --presets=euplotes-2x27 --image=256 --thumbnail=128 (a few minutes
# on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build/release}"
shift || true
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" -j2 --target HanningResolutionStudy
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$build/bin/HanningResolutionStudy" --presets=euplotes-2x27 --image=256 --thumbnail=128 \
  --output="$work" "$@" | tee "$work/table.md"
mkdir -p docs/images
cp "$work"/resolution-*.png docs/images/
echo "wrote docs/images/resolution-*.png"
