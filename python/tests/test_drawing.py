"""Drawing through the binding: pencils, papers, batches, strokes, fields read back as numpy
arrays, float-array parameters, the image stages and the measures."""
import os

import numpy as np
import pytest

import plumbago
from conftest import DEVICES


@pytest.mark.parametrize("config", DEVICES)
def test_stroke_darkens_only_where_drawn(config):
    with plumbago.Device(config) as dev:
        paper = plumbago.Paper(dev, 96, 48, texture="semi-rough", dpi=100, seed=3)
        pencil = plumbago.Pencil(dev, grade="6B", tip="broad")
        paper.apply(pencil, [[x, 24.0, 0.8, 30.0, 0.0] for x in range(10, 86)])
        i = paper.intensity()
        assert i.shape == (48, 96) and i.dtype == np.float32
        assert np.isfinite(i).all() and (i >= 0).all() and (i <= 1).all()
        assert i[20:28, 20:76].mean() < 0.9  # the stroke is visibly dark
        assert (i[:4, :] == 1).all()  # far from the stroke nothing changed


def test_reference_and_device_agree(ref, cl):
    out = []
    rng = np.random.default_rng(5)
    dabs = np.column_stack([rng.uniform(0, 64, 300), rng.uniform(0, 64, 300), rng.uniform(0, 1, 300),
                            rng.uniform(0, 75, 300), rng.uniform(0, 360, 300)]).astype(np.float32)
    for dev in (ref, cl):
        with plumbago.Paper(dev, 64, 64, texture="rough", seed=9) as paper:
            paper.apply(plumbago.Pencil(dev, grade="2B"), dabs)
            out.append(paper.intensity())
    # float device against the double reference: see tests/test_device_vs_reference.cpp
    assert np.abs(out[0] - out[1]).max() < 1e-3


def test_every_field_reads_back_and_into_a_given_array(cl):
    with plumbago.Paper(cl, 40, 30, seed=2) as paper:
        paper.apply(plumbago.Pencil(cl, grade="6B", tip="broad"), [[x, 15, 0.9, 0, 0] for x in range(5, 35)])
        fields = paper.fields()
        assert set(fields) == {"intensity", "height", "graphite", "clay", "wax", "saturation"}
        for name, a in fields.items():
            assert a.shape == (30, 40) and a.dtype == np.float32 and np.isfinite(a).all(), name
        assert fields["graphite"].sum() > 0 and fields["graphite"][:5].sum() == 0
        assert ((fields["saturation"] > 0) & (fields["saturation"] <= 1)).all()
        out = np.zeros((30, 40), np.float32)
        same = paper.field("graphite", out=out)
        assert same is out and np.array_equal(out, fields["graphite"])  # written in place
        with pytest.raises(plumbago.InvalidArgument):
            paper.field("graphite", out=np.zeros((30, 40), np.float64))
        with pytest.raises(plumbago.InvalidArgument):
            paper.field("no_such_field")
        # quantised read-outs of the same intensity (0 = black)
        i = fields["intensity"]
        assert np.abs(paper.intensity8().astype(np.float64) / 255 - i).max() <= 0.5 / 255 + 1e-6
        assert np.abs(paper.intensity16().astype(np.float64) / 65535 - i).max() <= 0.5 / 65535 + 1e-6


def test_float_array_parameters_as_keywords(cl):
    square = [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
    tall = [-0.1, -0.6, 0.1, -0.6, 0.1, 0.6, -0.1, 0.6]  # flat x0, y0, ... works as well

    def ink(**tip):
        with plumbago.Paper(cl, 64, 64, texture="semi-rough", seed=4) as p:
            p.apply(plumbago.Pencil(cl, grade="4B", **tip), [[32, 32, 0.9, 0, 0]])
            return 1 - p.intensity()

    a, b = ink(tip_polygon=square), ink(tip_polygon=np.array(tall, np.float32))
    rows_a, rows_b = np.nonzero(a.sum(1) > 0.01)[0], np.nonzero(b.sum(1) > 0.01)[0]
    cols_a, cols_b = np.nonzero(a.sum(0) > 0.01)[0], np.nonzero(b.sum(0) > 0.01)[0]
    # the tall tip's footprint is taller and narrower than the square's
    assert np.ptp(rows_b) > np.ptp(rows_a) and np.ptp(cols_b) < np.ptp(cols_a)
    assert not np.array_equal(ink(ci_vertices=[1, 0, 1, 0], tip_polygon=square), a)
    with pytest.raises(plumbago.InvalidArgument):  # more values than the parameter takes
        plumbago.Pencil(cl, tip_polygon=[0.1] * 200)
    with pytest.raises(plumbago.OutOfRange):
        plumbago.Pencil(cl, tip_polygon=[[0, 0], [9, 0], [0, 1]])
    with pytest.raises(plumbago.WrongType):  # papers have no array parameters
        plumbago.Paper(cl, 8, 8, dpi=[1, 2])


def test_parameters_by_type_and_read_back(cl):
    pen = plumbago.Pencil(cl, grade="2B", point_size=1.5, c=np.float32(0.75))
    assert pen.get("point_size") == 1.5 and pen.get("c") == 0.75
    paper = plumbago.Paper(cl, 16, 8, seed=np.int64(12), dpi=200, texture="rough")
    assert paper.get("seed") == 12 and paper.get("dpi") == 200 and paper.get("texture") == "rough"
    assert (paper.width, paper.height, paper.shape) == (16, 8, (8, 16))
    assert "texture" in paper.effects
    p = plumbago.parameters("pencil")
    assert p["tip_polygon"].type == "floats" and p["grade"].type == "string"
    assert plumbago.parameters("paper")["seed"].type == "int"
    assert plumbago.field_range("pencil", "point_size") == (0.0, 8.0)
    assert plumbago.field_range("scene", "paper.size") == (16.0, 16384.0)
    assert "| `tip_polygon` | floats |" in plumbago.parameter_markdown()


def test_batch_object_and_strokes(cl):
    with plumbago.Batch(cl) as b, plumbago.Paper(cl, 96, 64) as paper:
        pen = plumbago.Pencil(cl, grade="2B")
        b.add_dab(pen, 10, 10, 0.5, 30, 0)
        b.add_dabs(pen, np.array([[20, 20, 0.5, 0, 0, 1.0, 1.0]] * 3))
        assert len(b) == 4
        b.add_stroke(pen, {"type": "hatching", "path": [[8, 32], [88, 32]], "extent": 40, "d": 0.1})
        n = len(b)
        assert n > 4
        paper.apply(b)
        assert paper.get("last_apply_dabs") == n
        assert paper.intensity()[20:44, 10:86].mean() < 0.97
        b.clear()
        assert len(b) == 0
        with pytest.raises(plumbago.InvalidArgument):
            b.add_dabs(pen, np.zeros((3, 4)))
        with pytest.raises(plumbago.OutOfRange) as e:
            paper.draw(pen, {"type": "zigzag", "path": [[0, 0], [9, 0]], "t1": 3})
        assert "t1" in str(e.value)
        before = paper.intensity()
        paper.draw(pen, [{"points": [[10, 10], [80, 10]]}, '{"points": [[10, 50], [80, 50]]}'])
        assert paper.intensity().sum() < before.sum()
        paper.clear()
        assert (paper.intensity() == 1).all()


@pytest.mark.parametrize("config", DEVICES)
def test_blender_conserves_and_eraser_lifts(config):
    dev = plumbago.Device(config)
    paper = plumbago.Paper(dev, 64, 64, texture="semi-rough", weight=0.0)
    pencil = plumbago.Pencil(dev, grade="6B", tip="broad")
    paper.apply(pencil, [[x, y, 0.8, 30, 0] for y in range(16, 48, 2) for x in range(16, 48)])

    def lead():
        return sum(float(paper.field(k).astype(np.float64).sum()) for k in ("graphite", "clay", "wax"))

    start = lead()
    stump = plumbago.Pencil(dev, tool="stump", width_mm=4.0)
    assert paper.tool_buffer(stump) is None and paper.tool_buffer_side(stump) == 0
    path = [[32 + 12 * np.cos(a), 32 + 12 * np.sin(a), 0.5, 0, np.degrees(a)] for a in np.linspace(0, 12 * np.pi, 2000)]
    paper.apply(stump, path)
    side = paper.tool_buffer_side(stump)
    assert side > 0 and paper.tool_buffer(stump, "clay").shape == (side, side)
    buf = sum(float(paper.tool_buffer(stump, k).astype(np.float64).sum()) for k in ("graphite", "clay", "wax"))
    assert buf > 0
    assert abs(lead() + buf - start) / start < 1e-4  # float sums, see tests/test_tools.cpp
    paper.clear_tool_buffer(stump)
    assert paper.tool_buffer(stump).sum() == 0
    eraser = plumbago.Pencil(dev, tool="eraser", width_mm=5.0)
    before = paper.field("graphite")
    paper.apply(eraser, [[x, 32, 0.9, 0, 0] for x in range(20, 44)])
    after = paper.field("graphite")
    assert (after <= before).all() and after.sum() < before.sum()


def test_image_stages(cl):
    y, x = np.mgrid[0:48, 0:64]
    img = (x / 63.0).astype(np.float32)
    paper = plumbago.Paper(cl, 64, 48, texture="semi-rough")
    paper.set_heights(0.3 * img + 0.7 * paper.field("height"))
    paper.draw_image_tone(plumbago.Pencil(cl, grade="4B"), img)
    first = paper.intensity()
    assert first[:, :16].mean() < first[:, -16:].mean()  # darker where the image is dark
    paper.smudge_image(plumbago.Pencil(cl, tool="tortillon"), plumbago.Pencil(cl, tool="eraser"), img, seed=3)
    assert np.isfinite(paper.intensity()).all()
    with pytest.raises(plumbago.InvalidArgument):
        paper.draw_image_tone(plumbago.Pencil(cl), np.zeros((3, 3)))
    # the calibrated first stage reports what it reached
    calibrated = plumbago.Paper(cl, 64, 48, texture="semi-rough")
    calibrated.set_heights(0.3 * img + 0.7 * calibrated.field("height"))
    res = calibrated.draw_image(plumbago.Pencil(cl, grade="2B"), img, plumbago.Pencil(cl, grade="8B"), passes=4)
    assert 0 <= res.darkest <= res.darkest_pencil <= 1 and isinstance(res.dark_layer, bool)
    out = calibrated.intensity()
    assert out[:, :16].mean() < out[:, -16:].mean()
    rubbed = plumbago.Paper(cl, 32, 32, texture="rough")
    rubbed.rub(plumbago.Pencil(cl, grade="4B"), 0.5)
    assert 0 < rubbed.intensity().mean() < 1


def test_image_files_and_measures(tmp_path):
    ramp = np.tile(np.linspace(0, 1, 64, dtype=np.float32), (32, 1))
    plumbago.write_image(tmp_path / "ramp.exr", ramp)
    assert np.array_equal(plumbago.read_image(tmp_path / "ramp.exr"), ramp)  # float EXR: exact
    plumbago.write_image(str(tmp_path / "ramp.png"), ramp)
    png = plumbago.read_image(tmp_path / "ramp.png")
    assert png.shape == (32, 64) and np.abs(png - ramp).max() <= 0.5 / 255 + 1e-6  # 8-bit steps
    m = plumbago.measure(ramp, reference=ramp)
    assert m.tone_error == 0 and m.p5 < 0.2 and m.p95 > 0.8 and m.drawn_megapixels > 0
    assert plumbago.measure(np.ones((32, 64), np.float32)).drawn_megapixels == 0
    y, x = np.mgrid[0:64, 0:64]
    stripes = (0.5 + 0.5 * np.sin(x * 2 * np.pi / 8)).astype(np.float32)  # lines along y
    a = plumbago.anisotropy(stripes, 0, 0, 64)
    assert a.ratio > 5 and abs(a.degrees - 90) < 10
    with pytest.raises(plumbago.OutOfRange):
        plumbago.anisotropy(stripes, 0, 0, 48)  # not a power of two
    # stripes of period 8: contrast 0.5 / sqrt(2) (less the plane of a part period: 0.01); a blur
    # of sigma 4 px leaves exp(-2 pi^2 16 / 64) = 0.7% of them, and the clamped edges tilt the
    # plane fitted to the blurred window, a ramp (0.054 in the reference script): under 0.1
    t = plumbago.texture_figures(stripes, 0, 0, 64)
    assert abs(t.contrast - 0.5 / np.sqrt(2)) < 0.01 and t.blur_retention < 0.1 and np.isfinite(t.beta)
    flat = plumbago.texture_figures(np.full((64, 64), 0.6, np.float32), 0, 0, 64)
    assert flat.contrast < 1e-6 and flat.beta == 0 and flat.blur_retention == 0
    with pytest.raises(plumbago.OutOfRange):
        plumbago.texture_figures(stripes, 0, 0, 16)  # under 32


def test_devices_listing_and_properties(cl):
    listed = plumbago.devices()
    assert listed[0].config == "reference" and any(d.config.startswith("opencl:") for d in listed)
    for d in listed:
        with plumbago.Device(d.config) as dev:
            assert dev.kind in ("reference", "host", "opencl") and dev.name
    assert cl.kind == "opencl" and cl.compute_units >= 1 and cl.get_int("global_memory_mb") > 0
    assert cl.get_int("program_builds") >= 0 and isinstance(cl.get_string("version"), str)


def test_close_share_and_device_lifetime():
    dev = plumbago.Device("opencl")
    paper = plumbago.Paper(dev, 16, 16)
    second = paper.share()
    paper.close()
    assert paper.closed and not second.closed
    assert second.intensity().shape == (16, 16)  # the shared reference keeps it
    dev.close()  # the paper holds its own reference to the device: its errors still read
    with pytest.raises(plumbago.UnknownParameter):
        second.set(no_such_parameter=1)
    second.close()
    with pytest.raises(plumbago.InvalidHandle):
        second.intensity()


def test_tone_chart_and_demo_models(tmp_path, scenes, cl):
    chart = plumbago.tone_chart(os.path.join(scenes, "church.json"), 1, tmp_path / "chart.png", device=cl)
    assert len(chart) >= 3 and all(0 <= e.vmin <= e.av <= e.vmax <= 1 for e in chart)
    assert plumbago.read_image(tmp_path / "chart.png").shape[1] > plumbago.read_image(tmp_path / "chart.png").shape[0]
    plumbago.write_demo_models(tmp_path)
    assert {"cube.obj", "church.obj", "desk.obj"} <= set(os.listdir(tmp_path))
