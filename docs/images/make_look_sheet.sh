#!/bin/bash
# The before/after sheet of docs/look.md (docs/images/look_before_after.png): the same scenes,
# swatches and photograph drawn by two builds of the command line, one row each.
#   bash docs/images/make_look_sheet.sh BEFORE_CLI AFTER_CLI [OUT]
# BEFORE_CLI is a build of an earlier commit (docs/look.md names the one used). Run from the
# repository root; needs oiiotool (openimageio-tools).
set -euo pipefail
before=$1 after=$2 out=${3:-docs/images/look_before_after.png}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
h=360 gap=12  # panel height, white between panels

. "$(dirname "$0")/panels.sh"

"$after" testimage still-life --size 384 -o "$work/still_life.png"
for who in before after; do
  cli=${!who}
  panels=()
  for s in church cube_hatching cube_mass sphere chair; do
    "$cli" render "examples/scenes/$s.json" --size 768 -q -o "$work/$who-$s.png"
    oiiotool "$work/$who-$s.png" --ch 0 --resize "0x$h" -o "$work/$who-$s-p.png"
    panels+=("$work/$who-$s-p.png")
  done
  "$cli" swatch -q -o "$work/$who-swatch.png"
  oiiotool "$work/$who-swatch.png" --ch 0 --cut "480x$h+0+0" --origin +0+0 -o "$work/$who-swatch-p.png"
  "$cli" image "$work/still_life.png" -q -o "$work/$who-photo.png"
  oiiotool "$work/$who-photo.png" --ch 0 --resize "0x$h" -o "$work/$who-photo-p.png"
  panels+=("$work/$who-swatch-p.png" "$work/$who-photo-p.png")
  row "$work/$who-row.png" "$h" "$gap" "${panels[@]}"
done
w=$(width "$work/after-row.png")
wb=$(width "$work/before-row.png")
[ "$wb" -gt "$w" ] && w=$wb
oiiotool --create "${w}x$((2 * h + 2 * gap))" 1 --fill:color=1 "${w}x$((2 * h + 2 * gap))" -d uint8 -o "$work/sheet.png"
oiiotool "$work/before-row.png" "$work/sheet.png" --paste +0+0 -o "$work/sheet.png"
oiiotool "$work/after-row.png" "$work/sheet.png" --paste "+0+$((h + 2 * gap))" -d uint8 -o "$out"
echo "wrote $out"
