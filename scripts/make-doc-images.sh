#!/usr/bin/env bash
# Regenerates the pictures of the user guide (docs/images/guide-*.png, small PNGs of at most
# 400 pixels across), building what is missing first:
#   scripts/make-doc-images.sh            # with build/release (scripts/build.sh if missing)
#   BUILD=build/plugin scripts/make-doc-images.sh
# Needs the ParaView SDK build (the plugin, for the ParaView pictures), xvfb-run (OpenGL and
# pvbatch) and Debian's python3 with PIL (labels and side-by-side panels). Two to four minutes on
# two cores, most of it the tobacco-100 phantom of the preset pictures.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${BUILD:-build/release}"
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  scripts/build.sh
fi
echo "+ cmake --build $BUILD --target confocal-render confocal-compare minimal-confocal-dvr ConfocalDVR"
cmake --build "$BUILD" -j 2 --target confocal-render confocal-compare minimal-confocal-dvr ConfocalDVR
bin="$BUILD/bin"
plugin="$BUILD/lib/paraview-5.11/plugins/ConfocalDVR/ConfocalDVR.so"
out=docs/images
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
xvfb() { xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$@"; }
render() { "$bin/confocal-render" --no-progress "$@"; }

# Panels side by side with a label under each: compose OUT.png COLUMNS FILE LABEL [FILE LABEL...]
compose() {
  /usr/bin/python3 - "$@" <<'EOF'
import sys
from PIL import Image, ImageDraw
out, columns, items = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
panels = [(Image.open(items[i]).convert("RGB"), items[i + 1]) for i in range(0, len(items), 2)]
w, h = panels[0][0].size
band = 14
rows = (len(panels) + columns - 1) // columns
sheet = Image.new("RGB", (columns * w, rows * (h + band)), "white")
draw = ImageDraw.Draw(sheet)
for k, (panel, label) in enumerate(panels):
    x, y = (k % columns) * w, (k // columns) * (h + band)
    sheet.paste(panel, (x, y))
    draw.text((x + 4, y + h + 2), label, fill="black")
sheet.save(out, optimize=True)
print("wrote", out, sheet.size)
EOF
}

echo "+ loading stacks: the voxel size matters (side views of euplotes-2x27)"
side=(--phantom euplotes-2x27 --mode mip --projection parallel --camera-position 56,-300,20
      --focal-point 56,57,20 --view-up 0,0,1 --size 192x96 --zoom 2.2)
render "${side[@]}" -o "$tmp/spacing-true.png"
render "${side[@]}" --spacing 0.25,0.25,0.25 -o "$tmp/spacing-cubic.png"
compose "$out/guide-spacing.png" 2 "$tmp/spacing-true.png" "0.25 x 0.25 x 1.5 um (file)" \
  "$tmp/spacing-cubic.png" "--spacing 0.25,0.25,0.25"

echo "+ channels: euplotes-2x27's nucleus and other structures, MIP along z"
for c in 0 1; do
  render --phantom euplotes-2x27 --axis z --mode mip --channel "$c" -o "$tmp/channel$c.png"
done
render --phantom euplotes-2x27 --axis z --mode mip -o "$tmp/channels.png"
/usr/bin/python3 - "$tmp" <<'EOF'
import sys
from PIL import Image
for name in ("channel0", "channel1", "channels"):
    Image.open(f"{sys.argv[1]}/{name}.png").resize((128, 131)).save(f"{sys.argv[1]}/{name}-s.png")
EOF
compose "$out/guide-channels.png" 3 "$tmp/channel0-s.png" "--channel 0 (nucleus)" \
  "$tmp/channel1-s.png" "--channel 1" "$tmp/channels-s.png" "both, red and green"

echo "+ modes: the six of the ray caster on paramecium-18"
view=(--phantom paramecium-18 --size 128x128 --zoom 1.8 --elevation -30 --view-angle 20)
modes=()
for mode in fip mip sip aip btf ftb; do
  extra=()
  case "$mode" in
    fip) extra=(--threshold 60) ;;
    btf) extra=(--threshold 45 --transparency 0.85) ;;
    ftb) extra=(--threshold 45 --transparency 0.85 --shade --ambient 0.2) ;;
  esac
  render "${view[@]}" --mode "$mode" "${extra[@]}" -o "$tmp/mode-$mode.png"
  modes+=("$tmp/mode-$mode.png" "$mode ${extra[*]:0:2}")
done
compose "$out/guide-modes.png" 3 "${modes[@]}"

echo "+ the paper's presets (confocal-render --preset, the Hanning filter's figures)"
for preset in fig10-threshold10 fig15 fig17; do
  render --preset "$preset" --size 128x128 -o "$tmp/$preset.png"
done
compose "$out/guide-presets.png" 3 "$tmp/fig10-threshold10.png" "fig10-threshold10" \
  "$tmp/fig15.png" "fig15" "$tmp/fig17.png" "fig17"

echo "+ the paper's before and after: fig12 (intersection algorithm, no filter) and fig17"
for preset in fig12 fig17; do
  render --preset "$preset" --size 192x192 -o "$tmp/$preset.png"
done
compose "$out/hanning-fig12-fig17.png" 2 "$tmp/fig12.png" "fig12: IA, no filter" \
  "$tmp/fig17.png" "fig17: filter, Phong"

echo "+ surface fitting vs volume rendering (confocal-compare)"
xvfb "$bin/confocal-compare" --phantom paramecium-18 --size 192x192 --zoom 1.8 \
  --neighbourhood 3 --no-progress -o "$out/guide-compare.png" --markdown "$tmp/compare.md"
cat "$tmp/compare.md"

echo "+ the minimal VTK program"
"$bin/minimal-confocal-dvr" "$tmp/minimal.png"
/usr/bin/python3 -c "import sys; from PIL import Image; Image.open(sys.argv[1]).resize((320, 240)).save(sys.argv[2], optimize=True)" \
  "$tmp/minimal.png" "$out/guide-minimal-vtk.png"

echo "+ ParaView: its own volume representation and the plugin's renderer, same camera"
cat >"$tmp/guide_paraview_views.py" <<'EOF'
import sys
from paraview.simple import *
LoadPlugin(sys.argv[1], remote=False, ns=globals())
import confocaldvr
stack = ConfocalPhantom(Preset="euplotes-2x27")
layout = CreateLayout("guide")
layout.SeparatorWidth = 0
left = CreateView("RenderView")
AssignViewToLayout(view=left, layout=layout, hint=0)
layout.SplitHorizontal(0, 0.5)
right = CreateView("RenderView")
AssignViewToLayout(view=right, layout=layout, hint=2)
for view in (left, right):
    view.ViewSize = [200, 200]  # the layout's size is its views': 400 x 200
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
volume = Show(stack, left)
volume.SetRepresentationType("Volume")
ColorBy(volume, ("POINTS", "Intensity", "Magnitude"))
volume.RescaleTransferFunctionToDataRange(True, False)
outline = Show(stack, left)
Render(left)
camera = left.GetActiveCamera()
left.ResetCamera()
camera.Elevation(-40)
camera.Azimuth(20)
camera.OrthogonalizeViewUp()
camera.Dolly(1.6)
dvr = ConfocalVolumeRendering(Input=stack, Threshold=0.15, BackgroundIntensity=0.0, Shade=1)
confocaldvr.set_camera_from_view(dvr, left)
dvr.OutputSize = [200, 200]
confocaldvr.show_image(ConfocalPseudocolor(Input=dvr), right, fit=(200, 200))
for view, text in ((left, "ParaView: Volume representation"),
                   (right, "Confocal Volume Rendering: BtF, Phong")):
    label = Show(Text(Text=text), view)
    label.FontSize = 7
    label.WindowLocation = "Upper Left Corner"
SaveScreenshot(sys.argv[2], layout)
for view in GetViews():
    Delete(view)
EOF
xvfb pvbatch "$tmp/guide_paraview_views.py" "$plugin" "$out/guide-paraview.png"

ls -l "$out"/guide-*.png
