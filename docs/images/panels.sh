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

# The height of an image in pixels.
height() { oiiotool --info "$1" | sed -E 's/.*: *([0-9]+) x *([0-9]+).*/\2/'; }

# column DST GAP IMAGE...: the images one below the other, left-aligned, with GAP white pixels
# between them, into DST (as wide as the widest).
column() {
  local dst=$1 gap=$2 total=0 w=0 y=0 pw
  shift 2
  for p in "$@"; do
    total=$((total + $(height "$p") + gap))
    pw=$(width "$p")
    [ "$pw" -gt "$w" ] && w=$pw
  done
  oiiotool --create "${w}x$((total - gap))" 1 --fill:color=1 "${w}x$((total - gap))" -d uint8 -o "$dst"
  for p in "$@"; do
    oiiotool "$p" "$dst" --paste "+0+$y" -d uint8 -o "$dst"
    y=$((y + $(height "$p") + gap))
  done
}
