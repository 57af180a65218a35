"""3D models in pencil (chapter 6), tone charts, and image files and measures."""

from __future__ import annotations

import ctypes
import json
import os
import re
from dataclasses import dataclass, field, fields
from typing import Any, Callable, Mapping, Optional, Union

import numpy as np

from . import _lib
from ._core import (ArrayLike, Color, Device, Paper, PathLike, _b, _floats, _fptr, _save_options, _str,
                    default_device)
from ._strokes import StrokeSet
from .errors import InvalidArgument, check, keep

_L = _lib.lib
Scene = Union[PathLike, Mapping[str, Any]]
Progress = Callable[[str, float], Any]
StrokesCallback = Callable[[str, StrokeSet], Any]  # (step name, that batch's strokes and dabs)


def _snake(name: str) -> str:
    return re.sub(r"(?<!^)(?=[A-Z])", "_", name).lower()


@dataclass(frozen=True)
class AreaTone:
    """One shaded area of a render (a region as seen, or its part in cast shadow): the target
    mean tone the lighting asks for and the mean tone reached (0 black, 1 white)."""

    region: int
    shadow: bool
    cells: int
    target: float
    achieved: float


@dataclass
class RenderReport:
    """What a render found and did, and the time of each stage (PlbRenderReport; the fields
    are its fields in snake_case, docs/scenes.md says what each means)."""

    width: int
    height: int
    faces: int
    triangles: int
    edges: int
    visible_faces: int
    regions: int
    visible_regions: int
    visible_edges: int
    segments: int
    areas: int
    outline_dabs: int
    shading_dabs: int
    visibility_seconds: float
    chart_seconds: float
    outline_seconds: float
    shading_seconds: float
    total_seconds: float
    notices: list[str]
    grains: int
    device_bytes: int
    area_tones: list[AreaTone] = field(repr=False)
    area_tone_count: int
    outline_strokes: int
    shading_strokes: int
    output_width: int
    output_height: int
    paper_width_mm: float
    paper_height_mm: float
    cells_per_mm: float
    output_pixels_per_mm: float
    charts_built: int
    charts_from_disk: int
    programs_built: int
    build_seconds: float
    json_text: str = field(default="", repr=False)
    strokes: Optional[StrokeSet] = field(default=None, repr=False)  # render(..., strokes=True)

    def to_dict(self) -> dict[str, Any]:
        """The report's JSON form (plbGetRenderReportJSON: snake_case keys, the stage times
        under "seconds", notices as a list)."""
        return json.loads(self.json_text)

    @classmethod
    def _from_c(cls, rep: _lib.RenderReport) -> "RenderReport":
        values: dict[str, Any] = {}
        for name, _ in _lib.RenderReport._fields_:
            if name == "size":
                continue
            v = getattr(rep, name)
            if name == "notices":
                v = [line for line in _str(v).splitlines() if line]
            elif name == "areaTones":
                v = [AreaTone(int(t.region), bool(t.shadow), int(t.cells), float(t.target), float(t.achieved))
                     for t in (rep.areaTones[i] for i in range(rep.areaToneCount))]
            values[_snake(name)] = v
        text = _L.plbGetRenderReportJSON(ctypes.byref(rep))
        if text is None:
            check(1, None)
        return cls(**values, json_text=_str(text))


def _scene_args(scene: Scene, base_dir: Optional[PathLike]) -> tuple[Optional[str], Optional[str], Optional[str]]:
    """(path, json text, base dir) of a scene given as a file path, a dict or JSON text."""
    if isinstance(scene, Mapping):
        return None, json.dumps(scene), os.fspath(base_dir) if base_dir is not None else os.getcwd()
    if isinstance(scene, str) and scene.lstrip().startswith("{"):
        return None, scene, os.fspath(base_dir) if base_dir is not None else os.getcwd()
    return os.fspath(scene), None, None


def _model_path(text: Optional[str], base: Optional[str]) -> Optional[str]:
    """The model file a scene's JSON text names, resolved as the library resolves it."""
    try:
        model = json.loads(text or "").get("model")
    except (ValueError, AttributeError):
        return None
    if not isinstance(model, str):
        return None
    return model if os.path.isabs(model) or not base else os.path.join(base, model)


def render_paper(scene: Scene, *, device: Optional[Device] = None, size: int = 0, dpi: float = 0.0,
                 paper_mm: float = 0.0, seed: int = -1, frames: Optional[PathLike] = None, progress: Optional[Progress] = None,
                 base_dir: Optional[PathLike] = None, up: Optional[str] = None,
                 strokes: Union[None, bool, StrokeSet, StrokesCallback] = None,
                 confine_files: bool = False) -> tuple[Paper, RenderReport]:
    """As render(), but returns the Paper (to draw on or read further, at its cells) instead of
    the output image (scan(paper.intensity(), report.output_width, report.output_height) is
    that image)."""
    dev = device if device is not None else default_device()
    opt = _lib.RenderOptions()
    _L.plbDefaultRenderOptions(ctypes.byref(opt))
    for field, value in (("paperSize", size), ("dpi", dpi), ("paperMm", paper_mm), ("seed", seed)):
        _lib.set_field(opt, field, value)
    opt.confineFiles = 1 if confine_files else 0
    opt.up = _b(up) if up is not None else None
    if frames is not None:
        os.makedirs(frames, exist_ok=True)
        opt.framesDir = _b(frames)
    if progress is not None:
        def trampoline(_user: Any, stage: Optional[bytes], fraction: float) -> int:
            try:
                return 0 if progress(_str(stage), float(fraction)) is False else 1
            except BaseException as e:  # noqa: B902 - cancel, and re-raise it to the caller
                keep(e)
                return 0
        cb = _lib.PROGRESS(trampoline)
        opt.progress = cb
    gathered: Optional[StrokeSet] = None
    if strokes is not None and strokes is not False:
        gathered = strokes if isinstance(strokes, StrokeSet) else StrokeSet() if strokes is True else None
        func = None if gathered is not None else strokes
        if func is not None and not callable(func):
            raise InvalidArgument("strokes must be True, a StrokeSet or a callable(step_name, strokes)", 2)

        def strokes_trampoline(_user: Any, step: Optional[bytes], sp: Any, n: int, dp: Any, m: int) -> int:
            try:
                if gathered is not None:
                    gathered._append_c(_str(step), sp, n, dp, m)
                    return 1
                chunk = StrokeSet()
                chunk._append_c(_str(step), sp, n, dp, m)
                return 0 if func(_str(step), chunk) is False else 1  # type: ignore[misc]
            except BaseException as e:  # noqa: B902 - cancel, and re-raise it to the caller
                keep(e)
                return 0
        scb = _lib.STROKES_FUNCTION(strokes_trampoline)  # alive until the render returns
        opt.strokes = scb
    rep = _lib.RenderReport()
    rep.size = ctypes.sizeof(_lib.RenderReport)
    h = ctypes.c_void_p()
    path, text, base = _scene_args(scene, base_dir)
    model = path if path is not None else _model_path(text, base)  # for FileNotFound
    if path is not None:
        code = _L.plbRenderScene(dev._h, _b(path), ctypes.byref(opt), ctypes.byref(h), ctypes.byref(rep))
    else:
        code = _L.plbRenderSceneJSON(dev._h, _b(text), _b(base), ctypes.byref(opt), ctypes.byref(h),
                                     ctypes.byref(rep))
    paper = Paper._wrap(dev, h.value) if h.value else None  # owned before anything can raise
    check(code, dev._dev, model, reading=True)
    assert paper is not None
    report = RenderReport._from_c(rep)
    if gathered is not None:
        gathered.width, gathered.height, gathered.dpi = rep.width, rep.height, float(paper.get("dpi"))
        report.strokes = gathered
    return paper, report


def render(scene: Scene, *, device: Optional[Device] = None, size: int = 0, dpi: float = 0.0,
           paper_mm: float = 0.0, seed: int = -1, frames: Optional[PathLike] = None, progress: Optional[Progress] = None,
           base_dir: Optional[PathLike] = None, up: Optional[str] = None,
           strokes: Union[None, bool, StrokeSet, StrokesCallback] = None,
           confine_files: bool = False) -> tuple[np.ndarray, RenderReport]:
    """Draws a 3D model in pencil; returns the intensity as a (height, width) float32 array and
    the report.

    scene: a scene file (JSON, docs/scenes.md) or an OBJ model, or a scene as a dict or JSON
    text (relative model paths from base_dir, default the current folder). device: default
    default_device(). paper_mm: the paper's longest side in mm (0 = the scene's, default 210,
    A5); dpi: the paper's cells (grains) per inch (0 = the scene's, default 127, 5 per mm);
    size: the output's longest side in pixels, the paper scanned to it (0 = the scene's,
    default the paper's cells); seed (< 0 = the scene's). up: the model's up axis, "x", "y", "z" or "auto" (None = the
    scene's; docs/scenes.md). frames: a folder (made if missing) that gets one PNG per step. progress(stage,
    fraction) is called along the way: returning False cancels (Cancelled), and an exception it
    raises ends the render and is re-raised here.

    strokes: True gathers the render's strokes and dabs into report.strokes, a StrokeSet (its
    write_svg() writes them as SVG on the render's paper); a StrokeSet gathers into that one;
    a callable strokes(step_name, chunk) gets each batch as it is drawn, before it is applied
    (chunk a StrokeSet of that batch alone), and cancels the render by returning False; an
    exception it raises is re-raised here, as with progress.

    confine_files: for scene text from an untrusted source, the model and the paper's height
    image must lie inside base_dir (the scene file's folder), and errors about them name no file
    (PlbRenderOptions.confineFiles).
    """
    paper, report = render_paper(scene, device=device, size=size, dpi=dpi, paper_mm=paper_mm, seed=seed,
                                 frames=frames, progress=progress, base_dir=base_dir, up=up, strokes=strokes,
                                 confine_files=confine_files)
    with paper:
        return scan(paper.intensity(), report.output_width, report.output_height), report


def scan(intensity: ArrayLike, width: int, height: int) -> np.ndarray:
    """A paper's intensity (a (rows, columns) array of cells) resampled to width x height
    pixels as a scanner reads it (plbScanIntensity): each pixel the exact mean of the cells it
    covers where the output is smaller, linear interpolation where it is larger."""
    a = _floats(intensity)
    if a.ndim != 2:
        raise InvalidArgument(f"scan takes a (rows, columns) array, not shape {a.shape}", 2)
    out = np.empty((int(height), int(width)), np.float32)
    check(_L.plbScanIntensity(_fptr(a), a.shape[1], a.shape[0], _fptr(out), int(width), int(height)), None)
    return out


@dataclass(frozen=True)
class ToneChartEntry:
    """One entry of a tone value chart (fig. 6.8): the tone range it covers, its mean tone, and
    the grade ("paper" for none), pressure and passes that draw it."""

    vmin: float
    vmax: float
    av: float
    grade: str
    pressure: float
    passes: int


def tone_chart(scene: PathLike, step: int, image: Optional[PathLike] = None,
               device: Optional[Device] = None) -> list[ToneChartEntry]:
    """Builds the tone value chart of step `step` (0-based) of a scene file; writes its swatches
    side by side to `image` if given."""
    dev = device if device is not None else default_device()
    table = ctypes.c_char_p()
    path = os.fspath(scene)
    check(_L.plbMakeToneChart(dev._h, _b(path), int(step), _b(image) if image is not None else None,
                              ctypes.byref(table)), dev._dev, path, reading=True)
    out = []
    for line in _str(table.value).splitlines():
        if not line or line.startswith("#"):
            continue
        _, vmin, vmax, av, grade, pressure, passes = line.split()
        out.append(ToneChartEntry(float(vmin), float(vmax), float(av), grade, float(pressure), int(passes)))
    return out


def write_demo_models(folder: PathLike) -> None:
    """Writes the demo models (cube, parallelepipeds, church, desk, chair, sphere) as OBJ files."""
    check(_L.plbWriteDemoModels(_b(folder)), None, os.fspath(folder))


@dataclass(frozen=True)
class CacheInfo:
    """The cache on disk (plbGetCacheInfo): its folder ("" when off), entries, their bytes and
    the bound in bytes."""
    folder: str
    files: int
    bytes: int
    limit_bytes: int


def cache_info() -> CacheInfo:
    """Where the cache on disk of tone value charts lives and what it holds (plbGetCacheInfo:
    $PLUMBAGO_CACHE_DIR, else $XDG_CACHE_HOME/plumbago, else ~/.cache/plumbago; "off" turns it
    off; bound $PLUMBAGO_CACHE_MB, default 256)."""
    folder = ctypes.c_char_p()
    files, size, limit = ctypes.c_uint64(), ctypes.c_uint64(), ctypes.c_uint64()
    check(_L.plbGetCacheInfo(ctypes.byref(folder), ctypes.byref(files), ctypes.byref(size), ctypes.byref(limit)), None)
    return CacheInfo(_str(folder.value), int(files.value), int(size.value), int(limit.value))


def clear_cache() -> int:
    """Removes every entry of the cache on disk; returns how many (plbClearCache)."""
    n = ctypes.c_uint64()
    check(_L.plbClearCache(ctypes.byref(n)), None)
    return int(n.value)


# ---- image files and measures ------------------------------------------------------------------

def read_image(path: PathLike) -> np.ndarray:
    """An image file's luminance (Rec. 709 weights for colour) as a (height, width) float32
    array in [0, 1], through OpenImageIO."""
    p = os.fspath(path)
    w, h = ctypes.c_int(), ctypes.c_int()
    check(_L.plbReadImageLuminance(_b(p), ctypes.byref(w), ctypes.byref(h), None, 0), None, p, reading=True)
    arr = np.empty((h.value, w.value), dtype=np.float32)
    check(_L.plbReadImageLuminance(_b(p), ctypes.byref(w), ctypes.byref(h), _fptr(arr), arr.size), None, p,
          reading=True)
    return arr


def write_file(path: PathLike, data: Union[bytes, bytearray, memoryview, str]) -> None:
    """Writes a file whole as the library's writers do (plbWriteFile): into a temporary created
    exclusively beside it, flushed, given the target's mode and renamed over it, so a full disk
    or a failed write leaves the old file as it was. A str is written as UTF-8."""
    p = os.fspath(path)
    raw = data.encode("utf-8") if isinstance(data, str) else bytes(data)
    buf = ctypes.create_string_buffer(raw, len(raw))
    check(_L.plbWriteFile(_b(p), ctypes.cast(buf, ctypes.c_void_p), len(raw)), None, p)


def read_file(path: PathLike, max_bytes: int = 1 << 30) -> bytes:
    """A whole regular file of at most max_bytes, read as the library's readers read (plbReadFile):
    a FIFO, a device, a folder or a /proc file raises FileError at once."""
    p = os.fspath(path)
    if not isinstance(max_bytes, int) or isinstance(max_bytes, bool) or not 0 <= max_bytes < 1 << 63:
        raise ValueError(f"max_bytes must be an integer in [0, 2^63), not {max_bytes!r}")
    got: list[bytes] = []
    sink = _BYTES_FN(lambda _user, data, size: got.append(ctypes.string_at(data, size)))
    check(_L.plbReadFile(_b(p), max_bytes, sink, None), None, p, reading=True)
    return got[0] if got else b""


_BYTES_FN = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t)


def write_image(path: PathLike, values: ArrayLike, *, bits: Optional[int] = None, alpha: bool = False,
                tint: Optional[bool] = None, paper_color: Optional[Color] = None,
                graphite_color: Optional[Color] = None) -> None:
    """Writes a (height, width) array of grey values in [0, 1] (row 0 at the top) in any format
    OpenImageIO writes: by default .png (8-bit), .tif/.tiff (16-bit) or .exr (float). The
    keywords are Paper.save's (plbWriteImage): a bit depth, the values as intensities drawn in
    graphite over a transparent ground (alpha), or on a tinted paper."""
    a = _floats(values)
    if a.ndim != 2:
        raise InvalidArgument(f"the image must be a 2-D array, not shape {a.shape}", 2)
    o = _save_options(bits, alpha, tint, paper_color, graphite_color)
    if o is None:
        check(_L.plbWriteGreyImage(_b(path), a.shape[1], a.shape[0], _fptr(a)), None, os.fspath(path))
    else:
        check(_L.plbWriteImage(_b(path), a.shape[1], a.shape[0], _fptr(a), ctypes.byref(o)), None, os.fspath(path))


@dataclass(frozen=True)
class ImageMetrics:
    """What measure() finds in an image of intensities (docs/look.md): specks, drawn area, the
    5th/95th percentiles of the blurred image and, with a reference, the tone error."""

    specks: int
    drawn_megapixels: float
    specks_per_megapixel: float
    p5: float
    p95: float
    tone_error: float
    tone_error_max: float
    reference_p5: float
    reference_p95: float


def measure(image: ArrayLike, reference: Optional[ArrayLike] = None) -> ImageMetrics:
    """Measures a (height, width) image of intensities (1 = white), against the image it
    renders if `reference` (the same shape) is given."""
    a = _floats(image)
    if a.ndim != 2:
        raise InvalidArgument(f"the image must be a 2-D array, not shape {a.shape}", 2)
    ref = _floats(reference, a.shape, "the reference") if reference is not None else None
    m = _lib.ImageMetrics()
    m.size = ctypes.sizeof(_lib.ImageMetrics)
    check(_L.plbMeasureImage(_fptr(a), a.shape[1], a.shape[0], _fptr(ref) if ref is not None else None,
                             ctypes.byref(m)), None)
    return ImageMetrics(**{_snake(f): getattr(m, f) for f, _ in _lib.ImageMetrics._fields_ if f != "size"})


@dataclass(frozen=True)
class Anisotropy:
    """The direction strokes show in a window: the strongest directional bin of its power
    spectrum over the mean bin (1 for isotropic texture) and its direction in degrees [0, 180)
    from +x towards +y, and the strongest bin at least 30 degrees from it."""

    ratio: float
    degrees: float
    second_ratio: float
    second_degrees: float


def anisotropy(image: ArrayLike, x0: int, y0: int, size: int) -> Anisotropy:
    """Measures the stroke direction in the size x size window at (x0, y0) of an image (size a
    power of two from 8 to 1024, inside the image)."""
    a = _floats(image)
    if a.ndim != 2:
        raise InvalidArgument(f"the image must be a 2-D array, not shape {a.shape}", 2)
    r, d, r2, d2 = (ctypes.c_double() for _ in range(4))
    check(_L.plbMeasureAnisotropy(_fptr(a), a.shape[1], a.shape[0], int(x0), int(y0), int(size),
                                  ctypes.byref(r), ctypes.byref(d), ctypes.byref(r2), ctypes.byref(d2)), None)
    return Anisotropy(r.value, d.value, r2.value, d2.value)


@dataclass(frozen=True)
class TextureFigures:
    """The texture figures of a drawn tone in a window, less its least-squares plane: contrast
    (its standard deviation), beta (the spectral slope from 1/64 to 1/4 cycles per pixel, 0 for
    white noise) and blur_retention (the deviation a blur of sigma 4 px leaves, over contrast:
    about 0.07 for white noise). docs/look.md."""

    contrast: float
    beta: float
    blur_retention: float


def texture_figures(image: ArrayLike, x0: int, y0: int, size: int) -> TextureFigures:
    """Measures the texture of the size x size window at (x0, y0) of an image (size a power of two
    from 32 to 1024, inside the image, finite values)."""
    a = _floats(image)
    if a.ndim != 2:
        raise InvalidArgument(f"the image must be a 2-D array, not shape {a.shape}", 2)
    c, b, r = (ctypes.c_double() for _ in range(3))
    check(_L.plbMeasureTexture(_fptr(a), a.shape[1], a.shape[0], int(x0), int(y0), int(size), ctypes.byref(c),
                               ctypes.byref(b), ctypes.byref(r)), None)
    return TextureFigures(c.value, b.value, r.value)


# the dataclass mirrors the C struct: one field per struct field (tests/test_binding.py)
REPORT_FIELDS = [f.name for f in fields(RenderReport) if f.name not in ("json_text", "strokes")]
