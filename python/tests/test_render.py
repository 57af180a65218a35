"""plumbago.render: scenes as files, dicts or JSON text; the image as an array and the report
as a dataclass."""
import json
import os

import numpy as np
import pytest

import plumbago
from plumbago import RenderReport


def test_render_returns_array_and_report(scenes, cl, tmp_path):
    path = os.path.join(scenes, "church.json")
    img, rep = plumbago.render(path, device=cl, size=128, paper_mm=21.68, frames=tmp_path / "frames")
    assert isinstance(rep, RenderReport) and img.dtype == np.float32
    assert img.shape == (rep.height, rep.width) and max(img.shape) == 128
    # the paper in mm (21.68: 128 cells at church.json's 150 dpi), its cells and the output's pixels per mm
    assert max(rep.paper_width_mm, rep.paper_height_mm) == pytest.approx(21.68, rel=0.01)
    assert rep.cells_per_mm == pytest.approx(150 / 25.4) and rep.output_pixels_per_mm == pytest.approx(150 / 25.4, rel=0.01)
    assert (rep.output_width, rep.output_height) == (rep.width, rep.height)
    assert 0 <= img.min() < 0.6 and img.max() <= 1  # drawn, dark somewhere
    assert rep.faces > 0 and 0 < rep.visible_faces <= rep.faces and rep.outline_dabs > 0
    assert rep.area_tone_count == len(rep.area_tones) > 0
    assert all(0 <= a.target <= 1 and 0 <= a.achieved <= 1 and a.cells > 0 for a in rep.area_tones)
    assert rep.total_seconds > 0 and isinstance(rep.notices, list)
    d = rep.to_dict()  # the library's JSON form of the same report
    assert d["width"] == rep.width and d["visible_edges"] == rep.visible_edges
    assert d["seconds"]["total"] == rep.total_seconds and len(d["area_tones"]) == rep.area_tone_count
    assert len(os.listdir(tmp_path / "frames")) >= 2  # one PNG per step
    # the same scene as a dict (relative model from base_dir) and as JSON text: the same drawing
    with open(path) as f:
        scene = json.load(f)
    img2, _ = plumbago.render(scene, device=cl, size=128, paper_mm=21.68, base_dir=scenes)
    img3, _ = plumbago.render(json.dumps(scene), device=cl, size=128, paper_mm=21.68, base_dir=scenes)
    assert np.array_equal(img, img2) and np.array_equal(img, img3)
    # seeds drive the strokes: another seed, another drawing of the same size
    img4, _ = plumbago.render(scene, device=cl, size=128, paper_mm=21.68, base_dir=scenes, seed=99)
    assert img4.shape == img.shape and not np.array_equal(img4, img)


def test_render_paper_can_be_drawn_on(scenes, cl):
    paper, rep = plumbago.render_paper(os.path.join(scenes, "cube.obj"), device=cl, size=64, paper_mm=12.8)
    with paper:
        before = paper.intensity()
        assert paper.shape == before.shape == (rep.height, rep.width)
        paper.apply(plumbago.Pencil(cl, grade="8B", tip="broad"), [[x, 5, 1.0, 0, 0] for x in range(5, 60)])
        assert paper.intensity().sum() < before.sum()


def test_render_uses_the_default_device(scenes, monkeypatch):
    img, rep = plumbago.render(os.path.join(scenes, "cube.obj"), size=48, paper_mm=9.6)
    assert max(img.shape) == 48
    # the output smaller than the paper: its scan by area means, the paper's mean tone kept
    big, rep2 = plumbago.render(os.path.join(scenes, "cube.obj"), size=24, paper_mm=9.6)
    assert max(big.shape) == 24 and (rep2.output_width, rep2.output_height) == big.shape[::-1]
    assert abs(float(big.mean()) - float(img.mean())) < 0.01
    assert plumbago.scan(img, 24, 24).shape == (24, 24)
    assert plumbago.default_device() is plumbago.default_device()  # opened once per process


def test_render_up_axis_reaches_the_library(scenes, cl):
    # "y" is the bundled models' own axis: the same drawing as no choice; a bad name is refused,
    # naming the field
    obj = os.path.join(scenes, "cube.obj")
    a, _ = plumbago.render(obj, device=cl, size=64, paper_mm=12.8)
    b, _ = plumbago.render(obj, device=cl, size=64, paper_mm=12.8, up="y")
    c, _ = plumbago.render(obj, device=cl, size=64, paper_mm=12.8, up="x")
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    try:
        plumbago.render(obj, device=cl, size=64, paper_mm=12.8, up="w")
        raise AssertionError("up='w' was accepted")
    except plumbago.Error as e:
        assert "PlbRenderOptions.up" in str(e)


def test_charts_kept_on_disk_between_devices(scenes, tmp_path, monkeypatch):
    """A chart simulated once is read back by a new device (as by a new process) from the cache
    on disk, with the same drawing; clear_cache empties it; "off" turns it off."""
    monkeypatch.setenv("PLUMBAGO_CACHE_DIR", str(tmp_path / "charts"))
    info = plumbago.cache_info()
    assert info.folder == str(tmp_path / "charts") and info.files == 0 and info.limit_bytes == 256 << 20
    cube = os.path.join(scenes, "cube.obj")
    img1, rep1 = plumbago.render(cube, device=plumbago.Device("reference"), size=48, paper_mm=9.6)
    img2, rep2 = plumbago.render(cube, device=plumbago.Device("reference"), size=48, paper_mm=9.6)
    assert rep1.charts_built >= 1 and rep1.charts_from_disk == 0
    assert rep2.charts_built == 0 and rep2.charts_from_disk == rep1.charts_built
    assert rep2.to_dict()["charts"] == {"built": 0, "from_disk": rep1.charts_built}
    assert np.array_equal(img1, img2)
    info = plumbago.cache_info()
    assert info.files == rep1.charts_built and info.bytes > 0
    assert plumbago.clear_cache() == rep1.charts_built and plumbago.cache_info().files == 0
    monkeypatch.setenv("PLUMBAGO_CACHE_DIR", "off")
    assert plumbago.cache_info().folder == ""
    monkeypatch.setenv("PLUMBAGO_CACHE_MB", "0")
    monkeypatch.setenv("PLUMBAGO_CACHE_DIR", str(tmp_path / "charts"))
    with pytest.raises(plumbago.InvalidArgument, match="PLUMBAGO_CACHE_MB"):
        plumbago.cache_info()
