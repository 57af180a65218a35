"""Checks a render's strokes as SVG against its report and its PNG (tests/svg_test.cmake).

svg_check.py SVG STROKES PNG RSVG
  SVG        the strokes (plumbago render/draw --svg)
  STROKES    the render report (render --report, a .json), or the number of strokes drawn
  PNG        the drawing of the same render (8-bit grey)
  RSVG       the rsvg-convert program: it rasterises a copy of the SVG with every stroke opaque,
             one pixel per cell

The SVG must parse with a real XML parser, declare the Inkscape namespace, group its paths in
Inkscape layers, hold one path per stroke the report counts, keep every coordinate on the paper
and size it in mm. Coverage: a cell of the PNG is drawn when its intensity is below 0.95 (blank
paper without lead is exactly 1: any lead at all darkens a cell, the threshold keeps the
faintest specks out); a cell of the raster is covered when its alpha is at least 0.5 (half the cell under
a stroke). The strokes must cover at least 90% of the drawn cells, and at least 80% of the
covered cells must be drawn (the strokes lie where the drawing is, not everywhere; 80%, as the
lightest strokes of a scene may lay less than the drawn threshold: the chair at 200 cells has 85%).
Standard library only: xml.etree for the XML, zlib for the PNGs.
"""
import json
import re
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET
import zlib

SVG_NS = "http://www.w3.org/2000/svg"
INKSCAPE_NS = "http://www.inkscape.org/namespaces/inkscape"


def fail(msg):
    print("svg_check: " + msg)
    sys.exit(1)


def read_png(path):
    """(width, height, channels, rows of 8-bit samples) of a non-interlaced 8-bit PNG."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(path + " is not a PNG")
    pos, idat, hdr = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            hdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    w, h, depth, colour, _, _, interlace = hdr
    channels = {0: 1, 2: 3, 4: 2, 6: 4}.get(colour)
    if depth != 8 or channels is None or interlace:
        fail("%s: only 8-bit grey, RGB, grey+alpha or RGBA PNGs without interlace are read" % path)
    raw, stride, rows, prev = zlib.decompress(idat), w * channels, [], bytearray(w * channels)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b, c = prev[i], prev[i - channels] if i >= channels else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return w, h, channels, rows


def main():
    svg_path, strokes_arg, png_path, rsvg = sys.argv[1:5]
    root = ET.parse(svg_path).getroot()
    if root.tag != "{%s}svg" % SVG_NS:
        fail("the root is %s, not an SVG element" % root.tag)
    if INKSCAPE_NS not in open(svg_path).read(200):
        fail("the Inkscape namespace is not declared on the root")
    _, _, vw, vh = (float(v) for v in root.get("viewBox").split())
    for attr in ("width", "height"):
        if not re.fullmatch(r"[0-9.]+mm", root.get(attr, "")):
            fail("%s is %r, not in mm" % (attr, root.get(attr)))
    paths = root.findall(".//{%s}path" % SVG_NS)
    if strokes_arg.endswith(".json"):
        report = json.load(open(strokes_arg))
        expected = report["outline_strokes"] + report["shading_strokes"]
    else:
        expected = int(strokes_arg)
    if len(paths) != expected or expected == 0:
        fail("%d paths for %d strokes reported" % (len(paths), expected))
    # every path sits in an Inkscape layer
    layered, labels = 0, set()
    for g in root.iter("{%s}g" % SVG_NS):
        if g.get("{%s}groupmode" % INKSCAPE_NS) != "layer" or not g.get("{%s}label" % INKSCAPE_NS):
            fail("a group is not an Inkscape layer with a label")
        labels.add(g.get("{%s}label" % INKSCAPE_NS))
        layered += len(g.findall("{%s}path" % SVG_NS))
    if layered != len(paths):
        fail("%d of %d paths are not directly in a layer" % (len(paths) - layered, len(paths)))
    numbers = 0
    for p in paths:
        d = p.get("d")
        for x, y in re.findall(r"(-?[0-9.]+) (-?[0-9.]+)", d):
            numbers += 1
            if not (0 <= float(x) <= vw and 0 <= float(y) <= vh):
                fail("point (%s, %s) lies off the paper 0..%g x 0..%g" % (x, y, vw, vh))
        for attr in ("stroke-width", "stroke-opacity"):
            if not float(p.get(attr)) > 0:
                fail("a path has no %s" % attr)
    # coverage of the drawing by the strokes, rasterised opaque: where they are, not how dark
    w, h, c, png = read_png(png_path)
    text = re.sub(r'stroke-opacity="[0-9.]+"', 'stroke-opacity="1"', open(svg_path).read())
    opaque, raster_path = svg_path + ".opaque.svg", svg_path + ".opaque.png"
    open(opaque, "w").write(text)
    subprocess.run([rsvg, "-w", str(w), "-h", str(h), opaque, "-o", raster_path], check=True)
    rw, rh, rc, raster = read_png(raster_path)
    if (rw, rh) != (w, h) or rc != 4:
        fail("the raster is %dx%d with %d channels, the drawing %dx%d" % (rw, rh, rc, w, h))
    drawn = covered = both = 0
    for y in range(h):
        for x in range(w):
            d_ = png[y][x * c] < 0.95 * 255
            c_ = raster[y][x * 4 + 3] >= 128
            drawn += d_
            covered += c_
            both += d_ and c_
    recall, precision = both / max(drawn, 1), both / max(covered, 1)
    print("svg_check: %d paths in %d layers, %d points on the paper; the strokes cover %.1f%% of the "
          "%d drawn cells, and %.1f%% of the cells they cover are drawn"
          % (len(paths), len(labels), numbers, 100 * recall, drawn, 100 * precision))
    if drawn == 0 or recall < 0.9:
        fail("the strokes cover less than 90% of the drawn cells")
    if precision < 0.8:
        fail("less than 80% of the cells the strokes cover are drawn")


main()
