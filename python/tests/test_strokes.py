"""Strokes as data: a batch's dabs and strokes, a render's strokes (gathered or through a
callback), SVG, and images saved with options (bit depth, alpha, tint) and as EXR fields."""
import os
import struct
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import plumbago
from plumbago import EdgeKind, StrokeKind, StrokeSet, Tool

SVG = "{http://www.w3.org/2000/svg}"
LINE = {"points": [[10, 12], [80, 12]]}
HATCH = {"type": "hatching", "path": [[8, 40], [88, 40]], "extent": 30, "d": 0.1, "seed": 3}


def drawn_batch(dev):
    """A batch of one lone dab, one stroke and a hatching mark, and its pencil."""
    pen = plumbago.Pencil(dev, grade="4B")
    b = plumbago.Batch(dev)
    b.add_dab(pen, 5.5, 6.5, 0.25, 30, 10)
    b.add_stroke(pen, LINE)
    b.add_stroke(pen, HATCH)
    return b, pen


def test_batch_dabs_and_strokes(cl):
    b, _ = drawn_batch(cl)
    with b:
        dabs = b.dabs()
        assert dabs.dtype == plumbago.DAB_DTYPE and dabs.shape == (len(b),)
        lone = dabs[0]  # the dab as it was added
        assert (lone["x"], lone["y"], lone["pressure"], lone["slant"], lone["rotation"]) == (5.5, 6.5, 0.25, 30, 10)
        assert lone["grade"] == b"4B" and lone["tool"] == Tool.PENCIL and lone["width"] > 0
        assert (lone["size"], lone["coefficients"]) == (1, 1)  # single dabs: unscaled
        strokes = b.strokes()
        assert len(strokes) == b.stroke_count() >= 3  # the line, and a hatching of several strokes
        assert strokes[0].kind == StrokeKind.LINE and strokes[0].first_dab == 1
        assert all(s.kind == StrokeKind.HATCHING for s in strokes[1:])
        assert all(s.edge is None and s.step == -1 and s.region == -1 and not s.shadow for s in strokes)
        # consecutive runs that cover every dab but the lone one
        at = 1
        for s in strokes:
            assert s.first_dab == at and s.dab_count > 0
            at += s.dab_count
        assert at == len(b)
        line = dabs[strokes[0].dab_slice]  # along y = 12 from x 10 to 80
        assert np.allclose(line["y"], 12, atol=0.5) and line["x"].min() >= 9 and line["x"].max() <= 81
        # a range of dabs is the same records; out of range and closed handles are refused
        assert dabs[2:5].tobytes() == b.dabs(2, 3).tobytes()
        assert b.dabs(len(b)).size == 0
        with pytest.raises(plumbago.InvalidArgument):
            b.dabs(1, len(b))
    with pytest.raises(plumbago.InvalidHandle):
        b.strokes()
    with pytest.raises(plumbago.InvalidHandle):
        b.dabs()


def svg_paths(path):
    root = ET.parse(path).getroot()
    return root, root.findall(f".//{SVG}path")


def test_batch_svg(cl, tmp_path):
    b, pen = drawn_batch(cl)
    with b:
        out = tmp_path / "batch.svg"
        plumbago.write_svg(b, out, 96, 64, 150)
        root, paths = svg_paths(out)
        assert len(paths) == b.stroke_count()
        assert root.get("width").endswith("mm")  # mm, to the digits written
        assert float(root.get("width")[:-2]) == pytest.approx(96 * 25.4 / 150, rel=1e-3)
        assert root.get("viewBox").split() == ["0", "0", "96", "64"]
        # a StrokeSet of the batch writes the same file; appending renumbers the dabs
        s = StrokeSet.from_batch(b)
        s.write_svg(tmp_path / "set.svg", 96, 64, 150)
        assert (tmp_path / "set.svg").read_bytes() == out.read_bytes()
        s.append(b)
        assert len(s) == 2 * b.stroke_count() and s.dabs.size == 2 * len(b)
        assert s.strokes[b.stroke_count()].first_dab == len(b) + 1
        assert s.dabs_of(b.stroke_count()).tobytes() == s.dabs_of(0).tobytes()
        with pytest.raises(plumbago.InvalidArgument):
            plumbago.write_svg(b, tmp_path / "x.svg")  # a batch has no paper size
        bad = StrokeSet([plumbago.Stroke(0, 10**6, StrokeKind.LINE, None, -1, -1, -1, False)], s.dabs)
        with pytest.raises(plumbago.InvalidArgument):  # the library checks dabs lie in the array
            bad.write_svg(tmp_path / "bad.svg", 96, 64, 150)


def test_render_strokes(scenes, cl, tmp_path):
    obj = os.path.join(scenes, "cube.obj")
    img, rep = plumbago.render(obj, device=cl, size=64, paper_mm=12.8, strokes=True)
    s = rep.strokes
    assert isinstance(s, StrokeSet) and (s.width, s.height) == (rep.width, rep.height) and s.dpi > 0
    assert rep.outline_strokes > 0 and rep.shading_strokes > 0
    assert len(s) == rep.outline_strokes + rep.shading_strokes
    assert s.dabs.size == rep.outline_dabs + rep.shading_dabs  # every dab of a render is in a stroke
    assert sum(st.dab_count for st in s.strokes) == s.dabs.size
    outlines = [st for st in s.strokes if st.kind == StrokeKind.OUTLINE]
    assert len(outlines) == rep.outline_strokes and all(isinstance(st.edge, EdgeKind) for st in outlines)
    assert all(st.step >= 0 and st.repeat >= 0 for st in s.strokes)
    assert all(s.step_names[st.step] for st in s.strokes)  # each step's name came with its batch
    d = rep.to_dict()
    assert (d["outline_strokes"], d["shading_strokes"]) == (rep.outline_strokes, rep.shading_strokes)
    s.write_svg(tmp_path / "cube.svg")  # the render's paper size and dpi
    _, paths = svg_paths(tmp_path / "cube.svg")
    assert len(paths) == len(s)
    # a callback sees the same strokes batch by batch, and handing them out changes no cell
    chunks = []
    img2, _ = plumbago.render(obj, device=cl, size=64, paper_mm=12.8, strokes=lambda step, chunk: chunks.append((step, chunk)))
    assert np.array_equal(img, img2)
    assert sum(len(c) for _, c in chunks) == len(s) and sum(c.dabs.size for _, c in chunks) == s.dabs.size
    assert all(c.strokes[0].first_dab == 0 for _, c in chunks if len(c))  # each indexes its own dabs


def test_render_strokes_callback_cancels_and_raises(scenes, cl):
    obj = os.path.join(scenes, "cube.obj")
    with pytest.raises(plumbago.Cancelled):
        plumbago.render(obj, device=cl, size=48, paper_mm=9.6, strokes=lambda step, chunk: False)

    class Stop(Exception):
        pass

    def boom(step, chunk):
        raise Stop(step)

    with pytest.raises(Stop) as e:
        plumbago.render(obj, device=cl, size=48, paper_mm=9.6, strokes=boom)
    assert isinstance(e.value.__cause__, plumbago.Cancelled)
    with pytest.raises(plumbago.InvalidArgument):
        plumbago.render(obj, device=cl, size=48, paper_mm=9.6, strokes=3)


def png_header(path):
    """(width, height, bit depth, colour type) from a PNG's IHDR (colour type 0 grey, 2 RGB,
    4 grey + alpha, 6 RGBA)."""
    data = open(path, "rb").read(26)
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    w, h = struct.unpack(">II", data[16:24])
    return w, h, data[24], data[25]


def exr_channels(path):
    """The channel names of an OpenEXR file's header (its "channels" chlist attribute)."""
    data = open(path, "rb").read()
    assert data[:4] == b"\x76\x2f\x31\x01"
    at = 8
    while data[at] != 0:
        name_end = data.index(b"\0", at)
        type_end = data.index(b"\0", name_end + 1)
        (size,) = struct.unpack("<i", data[type_end + 1:type_end + 5])
        value = data[type_end + 5:type_end + 5 + size]
        if data[at:name_end] == b"channels":
            names, i = [], 0
            while value[i] != 0:
                end = value.index(b"\0", i)
                names.append(value[i:end].decode())
                i = end + 1 + 16  # pixel type, pLinear + reserved, x and y sampling
            return names
        at = type_end + 5 + size
    pytest.fail("no channels attribute")


@pytest.fixture
def drawn_paper(cl):
    paper = plumbago.Paper(cl, 40, 24, seed=2)
    paper.draw(plumbago.Pencil(cl, grade="6B"), {"points": [[4, 12], [36, 12]]})
    yield paper
    paper.close()


def test_save_with_options(drawn_paper, tmp_path):
    paper = drawn_paper
    I = paper.intensity()
    assert I.min() < 0.8  # there is graphite to see
    paper.save(tmp_path / "plain.png")
    assert png_header(tmp_path / "plain.png") == (40, 24, 8, 0)
    paper.save(tmp_path / "deep.png", bits=16)
    assert png_header(tmp_path / "deep.png") == (40, 24, 16, 0)
    # 16 bits keep the intensity to half a step of 1/65535 (plus float rounding); 8 bits to 1/255
    assert np.abs(plumbago.read_image(tmp_path / "deep.png") - I).max() <= 1 / 65535
    assert np.abs(plumbago.read_image(tmp_path / "plain.png") - I).max() <= 0.5 / 255 + 1e-6
    paper.save(tmp_path / "alpha.png", alpha=True)
    assert png_header(tmp_path / "alpha.png")[2:] == (8, 6)  # RGBA
    # a tint of black graphite on white paper is the intensity itself, in RGB
    paper.save(tmp_path / "tint.png", paper_color="#ffffff", graphite_color=(0, 0, 0))
    assert png_header(tmp_path / "tint.png")[2:] == (8, 2)
    assert np.abs(plumbago.read_image(tmp_path / "tint.png") - I).max() <= 0.5 / 255 + 1e-6
    # a red paper: RGB written, its luminance that of red where no lead lies (Rec. 709: 0.2126)
    paper.save(tmp_path / "red.png", paper_color="#ff0000", graphite_color="#000000")
    red = plumbago.read_image(tmp_path / "red.png")
    assert red[I == 1] == pytest.approx(0.2126, abs=0.5 / 255 + 1e-3)  # the reader's weights, 8-bit
    with pytest.raises(plumbago.InvalidArgument):
        paper.save(tmp_path / "x.jpg", alpha=True)  # a .jpg has no alpha
    with pytest.raises(plumbago.InvalidArgument):
        paper.save(tmp_path / "x.png", paper_color="#ff00")
    assert not (tmp_path / "x.jpg").exists()
    # write_image: the same options for an array
    plumbago.write_image(tmp_path / "arr.png", I, bits=16)
    assert png_header(tmp_path / "arr.png") == (40, 24, 16, 0)
    assert (tmp_path / "arr.png").read_bytes() == (tmp_path / "deep.png").read_bytes()
    plumbago.write_image(tmp_path / "arr_alpha.png", I, alpha=True)
    assert png_header(tmp_path / "arr_alpha.png")[2:] == (8, 6)


def test_save_fields(drawn_paper, tmp_path):
    out = tmp_path / "fields.exr"
    drawn_paper.save_fields(out)
    assert sorted(exr_channels(out)) == sorted(["intensity", "height", "graphite", "clay", "wax", "saturation"])
    with pytest.raises(plumbago.FileError):
        drawn_paper.save_fields(tmp_path / "no" / "folder" / "f.exr")
