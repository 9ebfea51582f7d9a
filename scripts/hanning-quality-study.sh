#!/usr/bin/env bash
# The Hanning filter's quality study (docs/hanning.md): builds HanningQualityStudy, renders the
# phantom's clean and noisy volumes (unfiltered, thresholds 10 and 20, Hanning n = 1..3, 3D
# Gaussian prefilters), writes the thumbnails to docs/images/hanning-*.png, prints the table
# (PSNR, SSIM against the clean reference, times) and checks our SSIM against scikit-image's
# structural_similarity (the same definition: Gaussian window sigma 1.5, 11 x 11, population
# covariances).
#   scripts/hanning-quality-study.sh [BUILD_DIR] [HanningQualityStudy options...]
# Defaults: build/hanning, --preset=tobacco-100 --image=512 --thumbnail=256 --repetitions=3.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build/hanning}"
shift || true
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" -j2 --target HanningQualityStudy
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$build/bin/HanningQualityStudy" --output="$work" "$@" | tee "$work/table.md"
mkdir -p docs/images
cp "$work"/hanning-*.png docs/images/
/usr/bin/python3 - "$work" <<'EOF'
import glob, os, re, sys
import numpy as np
from skimage.metrics import structural_similarity
work = sys.argv[1]
table = open(os.path.join(work, "table.md")).read()
L = float(re.search(r"dynamic range L = ([0-9.eE+-]+)", table).group(1))
ours = {m.group(1): float(m.group(2)) for m in re.finditer(r"^\| (\S+) \|.*\| ([0-9.]+) \|$", table, re.M)}
def load(name):
    a = np.fromfile(os.path.join(work, "hanning-%s.f32" % name), dtype=np.float32)
    side = int(round((a.size / 3) ** 0.5))
    return a.reshape(side, side, 3).astype(np.float64)
reference = load("reference")
worst = 0.0
for path in sorted(glob.glob(os.path.join(work, "hanning-*.f32"))):
    name = os.path.basename(path)[len("hanning-"):-4]
    s = structural_similarity(reference, load(name), gaussian_weights=True, sigma=1.5,
                              use_sample_covariance=False, data_range=L, channel_axis=2)
    worst = max(worst, abs(s - ours[name]))
    print("SSIM %-18s ours %.3f  scikit-image %.4f" % (name, ours[name], s))
print("largest difference %.1e (ours is printed to 3 decimals)" % worst)
sys.exit(0 if worst < 1e-3 else 1)
EOF
echo "wrote docs/images/hanning-*.png"
