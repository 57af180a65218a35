"""pytest: the ctypes module draws through the C API and reports errors with their codes."""
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(__file__))
import plumbago  # noqa: E402

DEVICES = ["reference", "opencl"]


@pytest.mark.parametrize("config", DEVICES)
def test_stroke_darkens_only_where_drawn(config):
    dev = plumbago.Device(config)
    paper = plumbago.Paper(dev, 96, 48, texture="semi-rough", dpi=100, seed=3)
    pencil = plumbago.Pencil(dev, grade="6B", tip="broad")
    dabs = np.array([[x, 24.0, 0.8, 30.0, 0.0] for x in range(10, 86)], dtype=np.float32)
    paper.apply(pencil, dabs)
    i = paper.intensity()
    assert i.shape == (48, 96)
    assert np.isfinite(i).all() and (i >= 0).all() and (i <= 1).all()
    assert i[20:28, 20:76].mean() < 0.9  # the stroke is visibly dark
    assert (i[:4, :] == 1).all()  # far from the stroke nothing changed


def test_reference_and_device_agree():
    out = []
    for config in DEVICES:
        dev = plumbago.Device(config)
        paper = plumbago.Paper(dev, 64, 64, texture="rough", seed=9)
        pencil = plumbago.Pencil(dev, grade="2B")
        rng = np.random.default_rng(5)
        dabs = np.column_stack([rng.uniform(0, 64, 300), rng.uniform(0, 64, 300),
                                rng.uniform(0, 1, 300), rng.uniform(0, 75, 300),
                                rng.uniform(0, 360, 300)]).astype(np.float32)
        paper.apply(pencil, dabs)
        out.append(paper.intensity())
    # float device against the double reference: see tests/test_device_vs_reference.cpp
    assert np.abs(out[0] - out[1]).max() < 1e-3


def test_errors_carry_codes():
    dev = plumbago.Device("reference")
    with pytest.raises(plumbago.PlumbagoError) as e:
        plumbago.Pencil(dev, grade="11B")
    assert e.value.code == 6  # PLB_ERROR_OUT_OF_RANGE
    with pytest.raises(plumbago.PlumbagoError) as e:
        plumbago.Paper(dev, 8, 8, no_such_parameter=1.0)
    assert e.value.code == 4  # PLB_ERROR_UNKNOWN_PARAMETER
    paper = plumbago.Paper(dev, 8, 8)
    pencil = plumbago.Pencil(dev)
    with pytest.raises(plumbago.PlumbagoError) as e:
        paper.apply(pencil, np.array([[1, np.nan, 0.5, 0, 0]], dtype=np.float32))
    assert e.value.code == 6
    with pytest.raises(ValueError):
        paper.apply(pencil, np.zeros((3, 2), dtype=np.float32))


@pytest.mark.parametrize("config", DEVICES)
def test_blender_conserves_and_eraser_lifts(config):
    dev = plumbago.Device(config)
    paper = plumbago.Paper(dev, 64, 64, texture="semi-rough", weight=0.0)
    pencil = plumbago.Pencil(dev, grade="6B", tip="broad")
    tone = np.array([[x, y, 0.8, 30, 0] for y in range(16, 48, 2) for x in range(16, 48)], dtype=np.float32)
    paper.apply(pencil, tone)

    def lead():
        return sum(float(paper.field(k).astype(np.float64).sum()) for k in ("graphite", "clay", "wax"))

    start = lead()
    stump = plumbago.Pencil(dev, tool="stump", width_mm=4.0)
    path = np.array([[32 + 12 * np.cos(a), 32 + 12 * np.sin(a), 0.5, 0, np.degrees(a)]
                     for a in np.linspace(0, 12 * np.pi, 2000)], dtype=np.float32)
    paper.apply(stump, path)
    buf = sum(float(paper.tool_buffer(stump, k).astype(np.float64).sum()) for k in ("graphite", "clay", "wax"))
    assert buf > 0
    assert abs(lead() + buf - start) / start < 1e-4  # float sums, see tests/test_tools.cpp
    eraser = plumbago.Pencil(dev, tool="eraser", width_mm=5.0)
    before = paper.field("graphite")
    paper.apply(eraser, np.array([[x, 32, 0.9, 0, 0] for x in range(20, 44)], dtype=np.float32))
    after = paper.field("graphite")
    assert (after <= before).all() and after.sum() < before.sum()


def test_image_stages():
    dev = plumbago.Device("opencl")
    y, x = np.mgrid[0:48, 0:64]
    img = (x / 63.0).astype(np.float32)
    paper = plumbago.Paper(dev, 64, 48, texture="semi-rough")
    paper.set_heights(0.3 * img + 0.7 * paper.field("height"))
    paper.draw_image_tone(plumbago.Pencil(dev, grade="4B"), img)
    first = paper.intensity()
    assert first[:, :16].mean() < first[:, -16:].mean()  # darker where the image is dark
    paper.smudge_image(plumbago.Pencil(dev, tool="tortillon"), plumbago.Pencil(dev, tool="eraser"), img)
    assert np.isfinite(paper.intensity()).all()
    with pytest.raises(ValueError):
        paper.draw_image_tone(plumbago.Pencil(dev), np.zeros((3, 3)))


def test_strokes_and_marks_from_python():
    dev = plumbago.Device("opencl")
    paper = plumbago.Paper(dev, 96, 64)
    pen = plumbago.Pencil(dev, grade="2B")
    paper.draw(pen, {"type": "hatching", "path": [[8, 32], [88, 32]], "extent": 40, "d": 0.1})
    i = paper.intensity()
    assert i[20:44, 10:86].mean() < 0.97
    with pytest.raises(plumbago.PlumbagoError) as e:
        paper.draw(pen, {"type": "zigzag", "path": [[0, 0], [9, 0]], "t1": 3})
    assert e.value.code == 6 and "t1" in str(e.value)


def test_render_a_model_with_progress_and_cancel(tmp_path):
    dev = plumbago.Device("opencl")
    obj = tmp_path / "box.obj"
    obj.write_text("v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
                   "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 4 8 7 3\nf 1 5 8 4\nf 2 3 7 6\n")
    seen = []
    paper, report = plumbago.render(dev, str(obj), size=80, progress=lambda stage, f: seen.append(f))
    assert max(report["width"], report["height"]) == 80
    assert report["faces"] == 6 and report["visibleFaces"] == 3
    # the default scene sketches an outline and shades: strokes of both, fewer than their dabs
    assert 0 < report["outlineStrokes"] < report["outlineDabs"]
    assert 0 < report["shadingStrokes"] < report["shadingDabs"]
    i = paper.intensity()
    assert i.shape == (report["height"], report["width"])
    assert i.min() < 0.8 and (i >= 0).all() and (i <= 1).all()
    assert seen == sorted(seen) and seen[-1] == 1.0
    with pytest.raises(plumbago.PlumbagoError) as e:
        plumbago.render(dev, str(obj), size=80, progress=lambda stage, f: f < 0.2)
    assert e.value.code == 13
    with pytest.raises(plumbago.PlumbagoError) as e:
        plumbago.render(dev, str(tmp_path / "missing.obj"))
    assert e.value.code == 11
