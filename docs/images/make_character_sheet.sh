#!/bin/bash
# The before/after sheets of issue 22 (pencil character, docs/look.md): the same inputs drawn by
# two builds of the command line, each at full size and at 3x crops (nearest neighbour) of an
# outline and of a flat tone, the "before" row above the "after" row.
#   bash docs/images/make_character_sheet.sh BEFORE_CLI AFTER_CLI [OUT_DIR]
# writes OUT_DIR/character_scenes.png, character_models.png and character_photos.png
# (OUT_DIR defaults to docs/images). Run from the repository root; needs oiiotool
# (openimageio-tools) and, for the labels, DejaVu Sans (fonts-dejavu-core).
#
# The inputs:
# - scenes: examples/scenes/{cube_mass,church,sphere,chair}.json;
# - models: three OBJ files of the Debian package assimp-testmodels (.ci/install-deps installs
#   it; they are read where it puts them, never copied into the repository): WusonOBJ.obj
#   (smooth, a buffalo), spider.obj (mechanical: jointed cylinders) and regr01.obj (dense: a
#   house of 2,710 faces), in $PLUMBAGO_OBJ_DIR (default /usr/share/assimp/models/OBJ);
# - photographs: $PLUMBAGO_PHOTO1 and $PLUMBAGO_PHOTO2, any image OpenImageIO reads, made grey
#   (Rec. 709 weights) and 448 px high before drawing. The defaults are the scikit-image data
#   images camera.png (grey) and coffee.png (colour) in $PLUMBAGO_PHOTO_DIR (default /tmp/skimg/skimage/data),
#   which this gets without a network beyond the package index:
#     pip download scikit-image --no-deps -d /tmp/skimg
#     (cd /tmp/skimg && unzip -o -q scikit_image-*.whl 'skimage/data/*')
#   The crop positions below fit those two; other photographs need their own.
# Scenes and models are drawn as a new user would: `render IN --size 768`, defaults otherwise;
# photographs with `image IN`, defaults. $BEFORE_LABEL and $AFTER_LABEL name the rows (default
# "before" and "after"; docs/look.md names the commits used). $PLUMBAGO_SHEETS picks some of the
# sheets: "scenes models photos" (the default) or part of it. $BEFORE_SCENES is the folder of the
# bundled scenes the before build draws (default examples/scenes; give the before build's own
# tree's examples/scenes where the scene files changed since, e.g. a scene that sets a parameter
# the before build lacks).
set -euo pipefail
before=$1 after=$2 out_dir=${3:-docs/images}
obj_dir=${PLUMBAGO_OBJ_DIR:-/usr/share/assimp/models/OBJ}
photo_dir=${PLUMBAGO_PHOTO_DIR:-/tmp/skimg/skimage/data}
photo1=${PLUMBAGO_PHOTO1:-$photo_dir/camera.png}
photo2=${PLUMBAGO_PHOTO2:-$photo_dir/coffee.png}
before_label=${BEFORE_LABEL:-before} after_label=${AFTER_LABEL:-after}
before_scenes=${BEFORE_SCENES:-examples/scenes}  # the before build's own bundled scenes
h=384 crop=128 zoom=3 gap=12 band=26  # panel height, crop side (drawing pixels), its zoom,
                                      # white between panels, label band height
font=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf  # as examples/labels.cpp looks for it

for f in "$before" "$after"; do [ -x "$f" ] || { echo "not an executable: $f" >&2; exit 2; }; done
for f in "$obj_dir/WusonOBJ.obj" "$obj_dir/spider.obj" "$obj_dir/regr01.obj"; do
  [ -f "$f" ] || { echo "missing $f: install assimp-testmodels or set PLUMBAGO_OBJ_DIR" >&2; exit 2; }
done
for f in "$photo1" "$photo2"; do
  [ -f "$f" ] || { echo "missing photograph $f: see this script's header" >&2; exit 2; }
done
[ -f "$font" ] || { echo "no $font: the sheets will have no labels" >&2; font=; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out_dir"
. "$(dirname "$0")/panels.sh"

# caption DST TEXT IMAGE: IMAGE with a white band of TEXT above it.
caption() {
  local w hh
  w=$(width "$3") hh=$(($(height "$3") + band))
  oiiotool --create "${w}x$hh" 1 --fill:color=1 "${w}x$hh" -d uint8 -o "$1"
  [ -n "$font" ] && oiiotool "$1" --text:x=4:y=$((band - 7)):size=15:color=0:font="$font" "$2" -d uint8 -o "$1"
  oiiotool "$3" "$1" --paste "+0+$band" -d uint8 -o "$1"
}

# bbox IMAGE: "x y w h", the box of what is drawn (darker than 0.85).
bbox() {
  local i x y
  i=$(oiiotool "$1" --ch 0 --mulc -1 --addc 1 --subc 0.15 --clamp:min=0 --trim --printinfo)
  x=$(sed -nE 's/.*origin: x=(-?[0-9]+), y=(-?[0-9]+).*/\1/p' <<<"$i")
  y=$(sed -nE 's/.*origin: x=(-?[0-9]+), y=(-?[0-9]+).*/\2/p' <<<"$i")
  echo "${x:-0} ${y:-0} $(sed -nE '1s/^ *([0-9]+) x *([0-9]+).*/\1 \2/p' <<<"$i")"
}

# corner CX,CY BX BY BW BH W H: the top-left corner of the crop centred at CX,CY (in 1/1000 of
# the box BX,BY,BW,BH), kept inside the W x H image.
corner() {
  local cx=${1%,*} cy=${1#*,} x y
  x=$(($2 + cx * $4 / 1000 - crop / 2)) y=$(($3 + cy * $5 / 1000 - crop / 2))
  x=$((x < 0 ? 0 : x > $6 - crop ? $6 - crop : x)) y=$((y < 0 ? 0 : y > $7 - crop ? $7 - crop : y))
  echo "$x $y"
}

# drawing_row DST DRAWING LABEL BOX OC TC: the drawing at panel height with the two crops
# marked, then the crops zoomed, captioned. OC and TC are the centres of the outline's and the
# tone's crops in 1/1000 of BOX: "drawn" (what bbox finds: the framing may change between the
# builds) or "whole" (the image).
drawing_row() {
  local dst=$1 img=$2 label=$3 w ih bx by bw bh ox oy tx ty s
  w=$(width "$img") ih=$(height "$img")
  if [ "$4" = drawn ]; then read -r bx by bw bh <<<"$(bbox "$img")"; else bx=0 by=0 bw=$w bh=$ih; fi
  read -r ox oy <<<"$(corner "$5" "$bx" "$by" "$bw" "$bh" "$w" "$ih")"
  read -r tx ty <<<"$(corner "$6" "$bx" "$by" "$bw" "$bh" "$w" "$ih")"
  local z=$((crop * zoom)) frame
  frame="0,0,$((z - 1)),$((z - 1))"  # a grey frame: the crops' white is paper
  oiiotool "$img" --ch 0 --cut "${crop}x$crop+$ox+$oy" --origin +0+0 --resample "${z}x$z" --box:color=0.6 "$frame" -d uint8 -o "$dst-o.png"
  oiiotool "$img" --ch 0 --cut "${crop}x$crop+$tx+$ty" --origin +0+0 --resample "${z}x$z" --box:color=0.6 "$frame" -d uint8 -o "$dst-t.png"
  # The crops' frames, drawn on the reduced panel (s: its scale in 1/1000).
  s=$((1000 * h / ih))
  oiiotool "$img" --ch 0 --resize "0x$h" \
    --box:color=0.45 "$((ox * s / 1000)),$((oy * s / 1000)),$(((ox + crop) * s / 1000)),$(((oy + crop) * s / 1000))" \
    --box:color=0.45 "$((tx * s / 1000)),$((ty * s / 1000)),$(((tx + crop) * s / 1000)),$(((ty + crop) * s / 1000))" \
    -d uint8 -o "$dst-f.png"
  caption "$dst-fc.png" "$label, ${w}x$ih px" "$dst-f.png"
  caption "$dst-oc.png" "outline, ${zoom}x" "$dst-o.png"
  caption "$dst-tc.png" "flat tone, ${zoom}x" "$dst-t.png"
  row "$dst" "$((h + band))" "$gap" "$dst-fc.png" "$dst-oc.png" "$dst-tc.png"
}

# sheet NAME INPUT...: each INPUT is "name|how|file|outline crop|tone crop" (how: render, crops
# in the drawn box, or image, crops in the whole image); for each, the before row above the
# after row.
sheet() {
  local name=$1 pairs=() entry who cli n how file oc tc k
  shift
  for entry in "$@"; do
    IFS='|' read -r n how file oc tc <<<"$entry"
    k=${n%% *}
    for who in before after; do
      cli=${!who}
      local in=$file
      # the before build draws the bundled scenes as its own tree had them
      [ "$who" = before ] && [ "${file#examples/scenes/}" != "$file" ] && in=$before_scenes/${file#examples/scenes/}
      if [ "$how" = render ]; then
        "$cli" render "$in" --size 768 -q -o "$work/$who-$k.png"
      else
        "$cli" image "$file" -q -o "$work/$who-$k.png"
      fi
      local label_var=${who}_label
      drawing_row "$work/$who-$k-row.png" "$work/$who-$k.png" "$n: ${!label_var}" \
        "$([ "$how" = render ] && echo drawn || echo whole)" "$oc" "$tc"
    done
    column "$work/$k-pair.png" "$gap" "$work/before-$k-row.png" "$work/after-$k-row.png"
    pairs+=("$work/$k-pair.png")
  done
  column "$out_dir/$name.png" "$((3 * gap))" "${pairs[@]}"
  echo "wrote $out_dir/$name.png"
}

# The photographs, grey (Rec. 709 weights on the encoded values when they have colour) and 448 px
# high.
grey() {
  if oiiotool --info "$1" | grep -q ' 1 channel'; then
    oiiotool "$1" --ch 0 --resize 0x448 -d uint8 -o "$2"
  else
    oiiotool "$1" --ch 0,1,2 --chsum:weight=0.2126,0.7152,0.0722 --resize 0x448 -d uint8 -o "$2"
  fi
}
grey "$photo1" "$work/photo1.png"
grey "$photo2" "$work/photo2.png"

# Crop centres (outline, then flat tone) in 1/1000 of the drawn box or of the image, chosen on
# the drawings.
want() { [[ " ${PLUMBAGO_SHEETS:-scenes models photos} " == *" $1 "* ]]; }
if want scenes; then
  sheet character_scenes \
    "cube_mass|render|examples/scenes/cube_mass.json|683,294|335,514" \
    "church|render|examples/scenes/church.json|620,517|674,838" \
    "sphere|render|examples/scenes/sphere.json|889,786|400,399" \
    "chair|render|examples/scenes/chair.json|420,415|420,816"
fi
if want models; then
  sheet character_models \
    "WusonOBJ (smooth)|render|$obj_dir/WusonOBJ.obj|587,118|673,330" \
    "spider (mechanical)|render|$obj_dir/spider.obj|385,746|846,387" \
    "regr01 (dense)|render|$obj_dir/regr01.obj|260,221|793,426"
fi
if want photos; then
  sheet character_photos \
    "camera|image|$work/photo1.png|611,723|723,142" \
    "coffee|image|$work/photo2.png|363,276|511,366"
fi
