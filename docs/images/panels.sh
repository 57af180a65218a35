# Shared by the docs/images scripts (sourced): panels side by side with oiiotool.

# The width of an image in pixels.
width() { oiiotool --info "$1" | sed -E 's/.*: *([0-9]+) x *([0-9]+).*/\1/'; }

# row DST HEIGHT GAP IMAGE...: the images (all HEIGHT high) side by side with GAP white pixels
# between them, into DST. oiiotool's --paste puts the image below the top of the stack onto the
# top one.
row() {
  local dst=$1 h=$2 gap=$3 total=0 x=0
  shift 3
  for p in "$@"; do total=$((total + $(width "$p") + gap)); done
  oiiotool --create "$((total - gap))x$h" 1 --fill:color=1 "$((total - gap))x$h" -d uint8 -o "$dst"
  for p in "$@"; do
    oiiotool "$p" "$dst" --paste "+$x+0" -d uint8 -o "$dst"
    x=$((x + $(width "$p") + gap))
  done
}
