#!/bin/bash
# Regenerates the README's images and docs/images/church.png with a build of the command line.
#   bash docs/images/make_readme_images.sh [CLI]   (from the repository root; needs oiiotool)
set -euo pipefail
cli=${1:-build/examples/plumbago}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
img=docs/images
"$cli" render examples/scenes/church.json --size 768 -q -o "$img/church.png" --frames "$work/frames"
# the frames side by side, each 296 high, 8 white between
frames=("$work"/frames/*.png)
h=296 gap=8 x=0 total=0
for f in "${frames[@]}"; do oiiotool "$f" --ch 0 --resize "0x$h" -o "$f"; done
width() { oiiotool --info "$1" | sed -E 's/.*: *([0-9]+) x *([0-9]+).*/\1/'; }
for f in "${frames[@]}"; do total=$((total + $(width "$f") + gap)); done
oiiotool --create "$((total - gap))x$h" 1 --fill:color=1 "$((total - gap))x$h" -d uint8 -o "$img/church_steps.png"
for f in "${frames[@]}"; do
  oiiotool "$f" "$img/church_steps.png" --paste "+$x+0" -d uint8 -o "$img/church_steps.png"
  x=$((x + $(width "$f") + gap))
done
"$cli" swatch -q -o "$img/swatch.png"
"$cli" testimage sphere --size 256 -o "$img/sphere.png"
"$cli" image "$img/sphere.png" --first-stage "$img/sphere_first_stage.png" -q -o "$img/sphere_pencil.png"
echo "wrote $img/church.png, church_steps.png, swatch.png, sphere.png, sphere_first_stage.png, sphere_pencil.png"
