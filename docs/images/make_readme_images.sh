#!/bin/bash
# Regenerates the README's images, docs/images/church.png and church.svg with a build of the
# command line.
#   bash docs/images/make_readme_images.sh [CLI]   (from the repository root; needs oiiotool)
set -euo pipefail
cli=${1:-build/examples/plumbago}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
img=docs/images
"$cli" render examples/scenes/church.json --size 768 -q -o "$img/church.png" --frames "$work/frames"
# the church's strokes as SVG, small: a paper of 86.7 mm, 512 cells at its 150 dpi (one path per stroke)
"$cli" render examples/scenes/church.json --paper-mm 86.7 -q -o "$work/church512.png" --svg "$img/church.svg" --svg-units mm
# the frames side by side, each 296 high, 8 white between
. "$(dirname "$0")/panels.sh"
frames=("$work"/frames/*.png)
for f in "${frames[@]}"; do oiiotool "$f" --ch 0 --resize "0x296" -o "$f"; done
row "$img/church_steps.png" 296 8 "${frames[@]}"
"$cli" swatch -q -o "$img/swatch.png"
"$cli" testimage sphere --size 256 -o "$img/sphere.png"
"$cli" image "$img/sphere.png" -q -o "$img/sphere_drawn.png"
"$cli" image "$img/sphere.png" --method cells --first-stage "$img/sphere_first_stage.png" -q -o "$img/sphere_pencil.png"
echo "wrote $img/church.png, church.svg, church_steps.png, swatch.png, sphere.png, sphere_drawn.png, sphere_first_stage.png, sphere_pencil.png"
