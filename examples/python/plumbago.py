"""Plumbago from Python through ctypes: papers, pencils and dab batches over the C API.

The shared library is found through $PLUMBAGO_LIBRARY, else libplumbago.so.0 on the loader's
path. Errors raise PlumbagoError with the C error code and message.

    import numpy as np, plumbago
    dev = plumbago.Device("auto")
    paper = plumbago.Paper(dev, 128, 64, texture="rough", dpi=150)
    pencil = plumbago.Pencil(dev, grade="4B", tip="broad")
    dabs = np.array([[x, 32, 0.7, 30, 0] for x in range(10, 118)], dtype=np.float32)
    paper.apply(pencil, dabs)
    image = paper.intensity()          # float32 array, shape (64, 128)
    drawing, report = plumbago.render(dev, "examples/scenes/church.json", size=512)
"""

import ctypes
import os

import numpy as np

FIELDS = {"intensity": 0, "height": 1, "graphite": 2, "clay": 3, "wax": 4, "saturation": 5}


class PlumbagoError(RuntimeError):
    """A failed Plumbago call: .code is the PlbError value."""

    def __init__(self, code, message):
        super().__init__(f"plumbago error {code}: {message}")
        self.code = code


PROGRESS = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_double)
# PlbStrokesFunction (the strokes are not read here: the pointer stays NULL)
STROKES = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_void_p, ctypes.c_size_t,
                           ctypes.c_void_p, ctypes.c_size_t)


class RenderOptions(ctypes.Structure):
    """PlbRenderOptions."""

    _fields_ = [("size", ctypes.c_size_t), ("paperSize", ctypes.c_int), ("dpi", ctypes.c_float),
                ("seed", ctypes.c_int64), ("framesDir", ctypes.c_char_p), ("progress", PROGRESS),
                ("progressUserPtr", ctypes.c_void_p), ("strokes", STROKES), ("strokesUserPtr", ctypes.c_void_p)]


class AreaTone(ctypes.Structure):
    """PlbAreaTone: one shaded area's target and achieved mean tone."""

    _fields_ = [("region", ctypes.c_int), ("shadow", ctypes.c_int), ("cells", ctypes.c_uint64),
                ("target", ctypes.c_double), ("achieved", ctypes.c_double)]


class RenderReport(ctypes.Structure):
    """PlbRenderReport."""

    # one field a line, in plumbago.h's order (tests/test_report_table.cpp reads this list)
    _fields_ = [
        ("size", ctypes.c_size_t),
        ("width", ctypes.c_int),
        ("height", ctypes.c_int),
        ("faces", ctypes.c_uint64),
        ("triangles", ctypes.c_uint64),
        ("edges", ctypes.c_uint64),
        ("visibleFaces", ctypes.c_uint64),
        ("regions", ctypes.c_uint64),
        ("visibleRegions", ctypes.c_uint64),
        ("visibleEdges", ctypes.c_uint64),
        ("segments", ctypes.c_uint64),
        ("areas", ctypes.c_uint64),
        ("outlineDabs", ctypes.c_uint64),
        ("shadingDabs", ctypes.c_uint64),
        ("visibilitySeconds", ctypes.c_double),
        ("chartSeconds", ctypes.c_double),
        ("outlineSeconds", ctypes.c_double),
        ("shadingSeconds", ctypes.c_double),
        ("totalSeconds", ctypes.c_double),
        ("notices", ctypes.c_char_p),
        ("grains", ctypes.c_uint64),
        ("deviceBytes", ctypes.c_uint64),
        ("areaTones", ctypes.POINTER(AreaTone)),
        ("areaToneCount", ctypes.c_uint64),
        ("outlineStrokes", ctypes.c_uint64),
        ("shadingStrokes", ctypes.c_uint64),
    ]


def _load():
    path = os.environ.get("PLUMBAGO_LIBRARY") or "libplumbago.so.0"
    lib = ctypes.CDLL(path)
    vp, cp, f, i, sz = ctypes.c_void_p, ctypes.c_char_p, ctypes.c_float, ctypes.c_int, ctypes.c_size_t
    sigs = {
        "plbNewDevice": (vp, [cp]),
        "plbReleaseDevice": (None, [vp]),
        "plbGetDeviceError": (i, [vp, ctypes.POINTER(cp)]),
        "plbGetDeviceString": (cp, [vp, cp]),
        "plbNewPencil": (vp, [vp]),
        "plbReleasePencil": (None, [vp]),
        "plbSetPencilFloat": (i, [vp, cp, f]),
        "plbSetPencilString": (i, [vp, cp, cp]),
        "plbCommitPencil": (i, [vp]),
        "plbNewPaper": (vp, [vp, i, i]),
        "plbReleasePaper": (None, [vp]),
        "plbSetPaperInt": (i, [vp, cp, i]),
        "plbSetPaperFloat": (i, [vp, cp, f]),
        "plbSetPaperString": (i, [vp, cp, cp]),
        "plbCommitPaper": (i, [vp]),
        "plbReadPaperField": (i, [vp, i, ctypes.POINTER(f), sz]),
        "plbNewBatch": (vp, [vp]),
        "plbReleaseBatch": (None, [vp]),
        "plbBatchAddDabs": (i, [vp, vp, ctypes.POINTER(f), sz, sz]),
        "plbClearBatch": (i, [vp]),
        "plbApplyBatch": (i, [vp, vp]),
        "plbGetVersionString": (cp, []),
        "plbSetPaperHeights": (i, [vp, ctypes.POINTER(f), sz]),
        "plbBatchAddStrokeJSON": (i, [vp, vp, cp]),
        "plbGetToolBufferSide": (i, [vp, vp]),
        "plbReadToolBuffer": (i, [vp, vp, i, ctypes.POINTER(f), sz]),
        "plbDrawImageTone": (i, [vp, vp, ctypes.POINTER(f), sz, f]),
        "plbSmudgeImage": (i, [vp, vp, vp, ctypes.POINTER(f), sz, vp]),
        "plbDefaultRenderOptions": (None, [ctypes.POINTER(RenderOptions)]),
        "plbRenderScene": (i, [vp, cp, ctypes.POINTER(RenderOptions), ctypes.POINTER(vp), ctypes.POINTER(RenderReport)]),
        "plbGetPaperFloat": (f, [vp, cp]),
    }
    for name, (res, args) in sigs.items():
        fn = getattr(lib, name)
        fn.restype = res
        fn.argtypes = args
    return lib


_lib = _load()


def version():
    """Returns the library's version string."""
    return _lib.plbGetVersionString().decode()


def _raise(dev_handle):
    msg = ctypes.c_char_p()
    code = _lib.plbGetDeviceError(dev_handle, ctypes.byref(msg))
    if code == 0 and dev_handle:
        code = _lib.plbGetDeviceError(None, ctypes.byref(msg))
    raise PlumbagoError(code, (msg.value or b"").decode())


class Device:
    """An OpenCL device or the host reference ("auto", "reference", "opencl", ...)."""

    def __init__(self, config="auto"):
        self._h = _lib.plbNewDevice(config.encode() if config else None)
        if not self._h:
            _raise(None)

    def string(self, name):
        s = _lib.plbGetDeviceString(self._h, name.encode())
        if s is None:
            _raise(self._h)
        return s.decode()

    def _check(self, code):
        if code != 0:
            _raise(self._h)

    def __del__(self):
        if getattr(self, "_h", None):
            _lib.plbReleaseDevice(self._h)
            self._h = None


def _set(device, setters, handle, name, value):
    f_int, f_float, f_str = setters
    if isinstance(value, str):
        device._check(f_str(handle, name.encode(), value.encode()))
    elif isinstance(value, (int, np.integer)) and f_int is not None:
        device._check(f_int(handle, name.encode(), int(value)))
    else:
        device._check(f_float(handle, name.encode(), float(value)))


class Pencil:
    """A pencil; keyword arguments are parameters (grade="2B", tip="broad", point_size=1.2)."""

    def __init__(self, device, **params):
        self.device = device
        self._h = _lib.plbNewPencil(device._h)
        if not self._h:
            _raise(device._h)
        self.set(**params)

    def set(self, **params):
        for k, v in params.items():
            _set(self.device, (None, _lib.plbSetPencilFloat, _lib.plbSetPencilString), self._h, k, v)
        self.device._check(_lib.plbCommitPencil(self._h))
        return self

    def __del__(self):
        if getattr(self, "_h", None):
            _lib.plbReleasePencil(self._h)
            self._h = None


class Paper:
    """A paper of width x height cells; keyword arguments are parameters (texture, dpi, ...)."""

    def __init__(self, device, width, height, **params):
        self.device, self.width, self.height = device, int(width), int(height)
        self._h = _lib.plbNewPaper(device._h, self.width, self.height)
        if not self._h:
            _raise(device._h)
        self._batch = _lib.plbNewBatch(device._h)
        self.set(**params)

    def set(self, **params):
        for k, v in params.items():
            _set(self.device, (_lib.plbSetPaperInt, _lib.plbSetPaperFloat, _lib.plbSetPaperString), self._h, k, v)
        self.device._check(_lib.plbCommitPaper(self._h))
        return self

    def apply(self, pencil, dabs):
        """Applies dabs in order: an (n, 5) array of x, y, pressure, slant, rotation."""
        a = np.ascontiguousarray(dabs, dtype=np.float32)
        if a.ndim != 2 or a.shape[1] < 5:
            raise ValueError("dabs must be an (n, 5) array: x, y, pressure, slant, rotation")
        self.device._check(_lib.plbClearBatch(self._batch))
        ptr = a.ctypes.data_as(ctypes.POINTER(ctypes.c_float))
        self.device._check(_lib.plbBatchAddDabs(self._batch, pencil._h, ptr, a.shape[0], a.shape[1]))
        self.device._check(_lib.plbApplyBatch(self._h, self._batch))

    def draw(self, pencil, item):
        """Draws a stroke or mark given as a dict or JSON text (docs/strokes.md)."""
        import json
        text = item if isinstance(item, str) else json.dumps(item)
        self.device._check(_lib.plbClearBatch(self._batch))
        self.device._check(_lib.plbBatchAddStrokeJSON(self._batch, pencil._h, text.encode()))
        self.device._check(_lib.plbApplyBatch(self._h, self._batch))

    def field(self, name):
        """Returns a field ("intensity", "height", "graphite", ...) as a (height, width) array."""
        out = np.empty((self.height, self.width), dtype=np.float32)
        ptr = out.ctypes.data_as(ctypes.POINTER(ctypes.c_float))
        self.device._check(_lib.plbReadPaperField(self._h, FIELDS[name], ptr, out.size))
        return out

    def intensity(self):
        """Returns the reflected intensity (eq. 3.19) as a (height, width) float32 array."""
        return self.field("intensity")

    def _image(self, a, what):
        a = np.ascontiguousarray(a, dtype=np.float32)
        if a.shape != (self.height, self.width):
            raise ValueError(f"{what} must have shape ({self.height}, {self.width})")
        return a, a.ctypes.data_as(ctypes.POINTER(ctypes.c_float))

    def set_heights(self, heights):
        """Replaces the heights with a (height, width) array in [0, 1] and clears the lead."""
        a, ptr = self._image(heights, "heights")
        self.device._check(_lib.plbSetPaperHeights(self._h, ptr, a.size))

    def tool_buffer(self, tool, component="graphite"):
        """Returns a blender's or eraser's buffer on this paper (side x side), or None."""
        side = _lib.plbGetToolBufferSide(self._h, tool._h)
        if side < 0:
            _raise(self.device._h)
        if side == 0:
            return None
        out = np.empty((side, side), dtype=np.float32)
        ptr = out.ctypes.data_as(ctypes.POINTER(ctypes.c_float))
        self.device._check(_lib.plbReadToolBuffer(self._h, tool._h, FIELDS[component], ptr, out.size))
        return out

    def draw_image_tone(self, pencil, intensity, extra_pressure=0.7):
        """First stage of image-based rendering: a one-cell pencil, p = (1 - i) * extra_pressure."""
        a, ptr = self._image(intensity, "intensity")
        self.device._check(_lib.plbDrawImageTone(self._h, pencil._h, ptr, a.size, float(extra_pressure)))

    def smudge_image(self, blender, eraser, intensity):
        """Second stage: blender strokes along the isophotes, eraser in the highlights (or None)."""
        a, ptr = self._image(intensity, "intensity")
        self.device._check(_lib.plbSmudgeImage(self._h, blender._h, eraser._h if eraser else None, ptr, a.size, None))

    def __del__(self):
        if getattr(self, "_batch", None):
            _lib.plbReleaseBatch(self._batch)
            self._batch = None
        if getattr(self, "_h", None):
            _lib.plbReleasePaper(self._h)
            self._h = None


def render(device, path, size=0, dpi=0.0, seed=-1, frames=None, progress=None):
    """Renders a scene file (.json) or an OBJ model; returns (Paper, report dict).

    progress(stage, fraction) may return False to cancel (PlumbagoError with code 13)."""
    opt = RenderOptions()
    _lib.plbDefaultRenderOptions(ctypes.byref(opt))
    opt.paperSize, opt.dpi, opt.seed = int(size), float(dpi), int(seed)
    opt.framesDir = frames.encode() if frames else None
    if progress is not None:
        cb = PROGRESS(lambda _u, stage, f: 1 if progress(stage.decode(), f) is not False else 0)
        opt.progress = cb
    rep = RenderReport()
    rep.size = ctypes.sizeof(RenderReport)
    h = ctypes.c_void_p()
    device._check(_lib.plbRenderScene(device._h, path.encode(), ctypes.byref(opt), ctypes.byref(h), ctypes.byref(rep)))
    paper = Paper.__new__(Paper)
    paper.device, paper._h = device, h.value
    paper.width, paper.height = rep.width, rep.height
    paper._batch = _lib.plbNewBatch(device._h)
    skip = ("size", "notices", "areaTones")
    report = {name: getattr(rep, name) for name, _ in RenderReport._fields_ if name not in skip}
    report["notices"] = (rep.notices or b"").decode()
    report["areaTones"] = [{name: getattr(rep.areaTones[i], name) for name, _ in AreaTone._fields_}
                           for i in range(rep.areaToneCount)]
    return paper, report
