"""The C library through ctypes: where it is found, its structs and every function's signature.

Binding a new C function takes one row in SIGNATURES (and a struct here if it has one) and a
Python function or method that calls it; tests/test_binding.py compares SIGNATURES and the calls
of the package with the symbols the built library exports.
"""

from __future__ import annotations

import ctypes
import math
import operator
import os
from typing import Any

try:
    from numpy import floating as np_floating
except ImportError:  # numpy is a dependency; this keeps the module importable without it
    np_floating = float

# ---- structs of plumbago.h, field for field ----------------------------------------------------

PROGRESS = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_double)
ERROR_FUNCTION = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_int, ctypes.c_char_p)


class ImageMetrics(ctypes.Structure):
    """PlbImageMetrics."""

    _fields_ = [("size", ctypes.c_size_t), ("specks", ctypes.c_size_t),
                ("drawnMegapixels", ctypes.c_double), ("specksPerMegapixel", ctypes.c_double),
                ("p5", ctypes.c_double), ("p95", ctypes.c_double),
                ("toneError", ctypes.c_double), ("toneErrorMax", ctypes.c_double),
                ("referenceP5", ctypes.c_double), ("referenceP95", ctypes.c_double)]


class SmudgeOptions(ctypes.Structure):
    """PlbSmudgeOptions."""

    _fields_ = [("size", ctypes.c_size_t), ("spacing", ctypes.c_float), ("length", ctypes.c_float),
                ("blendPressure", ctypes.c_float), ("highlight", ctypes.c_float),
                ("erasePressure", ctypes.c_float), ("seed", ctypes.c_uint32)]


class ImageToneOptions(ctypes.Structure):
    """PlbImageToneOptions."""

    _fields_ = [("size", ctypes.c_size_t), ("extraPressure", ctypes.c_float), ("passes", ctypes.c_int),
                ("tooth", ctypes.c_float), ("calibrate", ctypes.c_int),
                ("darkestPencil", ctypes.c_float), ("darkest", ctypes.c_float), ("darkLayer", ctypes.c_int),
                ("drawn", ctypes.c_int)]


class Dab(ctypes.Structure):
    """PlbDab: one dab as a batch holds it (never changes)."""

    _fields_ = [("x", ctypes.c_float), ("y", ctypes.c_float), ("pressure", ctypes.c_float),
                ("slant", ctypes.c_float), ("rotation", ctypes.c_float), ("size", ctypes.c_float),
                ("coefficients", ctypes.c_float), ("width", ctypes.c_float), ("pencil", ctypes.c_int32),
                ("tool", ctypes.c_int32), ("grade", ctypes.c_char * 4)]


class Stroke(ctypes.Structure):
    """PlbStroke: a run of consecutive dabs and what drew it (never changes)."""

    _fields_ = [("firstDab", ctypes.c_uint64), ("dabCount", ctypes.c_uint64), ("kind", ctypes.c_int),
                ("edge", ctypes.c_int), ("step", ctypes.c_int), ("repeat", ctypes.c_int),
                ("region", ctypes.c_int), ("shadow", ctypes.c_int)]


STROKES_FUNCTION = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_char_p, ctypes.POINTER(Stroke),
                                    ctypes.c_size_t, ctypes.POINTER(Dab), ctypes.c_size_t)


class SvgOptions(ctypes.Structure):
    """PlbSvgOptions."""

    _fields_ = [("size", ctypes.c_size_t), ("millimetres", ctypes.c_int),
                ("stepNames", ctypes.POINTER(ctypes.c_char_p)), ("stepNameCount", ctypes.c_size_t)]


class SaveOptions(ctypes.Structure):
    """PlbSaveOptions."""

    _fields_ = [("size", ctypes.c_size_t), ("bits", ctypes.c_int), ("alpha", ctypes.c_int), ("tint", ctypes.c_int),
                ("paper", ctypes.c_float * 3), ("graphite", ctypes.c_float * 3)]


class RenderOptions(ctypes.Structure):
    """PlbRenderOptions."""

    # the whole C struct: plbDefaultRenderOptions fills sizeof(PlbRenderOptions) bytes, so a
    # shorter Structure would be written past its end
    _fields_ = [("size", ctypes.c_size_t), ("paperSize", ctypes.c_int), ("dpi", ctypes.c_float),
                ("seed", ctypes.c_int64), ("framesDir", ctypes.c_char_p), ("progress", PROGRESS),
                ("progressUserPtr", ctypes.c_void_p), ("up", ctypes.c_char_p),
                ("strokes", STROKES_FUNCTION), ("strokesUserPtr", ctypes.c_void_p), ("paperMm", ctypes.c_double),
                ("confineFiles", ctypes.c_int)]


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
        ("outputWidth", ctypes.c_int),
        ("outputHeight", ctypes.c_int),
        ("paperWidthMm", ctypes.c_double),
        ("paperHeightMm", ctypes.c_double),
        ("cellsPerMm", ctypes.c_double),
        ("outputPixelsPerMm", ctypes.c_double),
        ("chartsBuilt", ctypes.c_uint64),
        ("chartsFromDisk", ctypes.c_uint64),
        ("programsBuilt", ctypes.c_uint64),
        ("buildSeconds", ctypes.c_double),
    ]


# ---- signatures ------------------------------------------------------------------------------

_v, _s, _i, _f, _d = ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_float, ctypes.c_double
_z, _i64 = ctypes.c_size_t, ctypes.c_int64
_P = ctypes.POINTER
_fp, _dp, _ip = _P(ctypes.c_float), _P(ctypes.c_double), _P(ctypes.c_int)

# name: (result type, argument types); PlbError results are c_int, handles c_void_p.
SIGNATURES: dict[str, tuple[object, list[object]]] = {
    # library
    "plbGetVersion": (_i, []),
    "plbGetVersionString": (_s, []),
    "plbReadImageLuminance": (_i, [_s, _ip, _ip, _fp, _z]),
    "plbWriteGreyImage": (_i, [_s, _i, _i, _fp]),
    "plbReadFile": (_i, [_s, _z, _v, _v]),
    "plbWriteFile": (_i, [_s, _v, _z]),
    "plbMeasureImage": (_i, [_fp, _i, _i, _fp, _P(ImageMetrics)]),
    "plbMeasureAnisotropy": (_i, [_fp, _i, _i, _i, _i, _i, _dp, _dp, _dp, _dp]),
    "plbMeasureTexture": (_i, [_fp, _i, _i, _i, _i, _i, _dp, _dp, _dp]),
    "plbGetParameterMarkdown": (_s, []),
    "plbGetFieldRange": (_i, [_s, _s, _dp, _dp]),
    "plbGetNameCount": (_i, [_i]),
    "plbGetName": (_s, [_i, _i]),
    # devices
    "plbGetDeviceCount": (_i, []),
    "plbGetDeviceConfig": (_s, [_i]),
    "plbGetDeviceDescription": (_s, [_i]),
    "plbNewDevice": (_v, [_s]),
    "plbRetainDevice": (None, [_v]),
    "plbReleaseDevice": (None, [_v]),
    "plbGetDeviceError": (_i, [_v, _P(_s)]),
    "plbSetDeviceErrorFunction": (None, [_v, ERROR_FUNCTION, _v]),
    "plbGetDeviceString": (_s, [_v, _s]),
    "plbGetDeviceInt": (_i64, [_v, _s]),
    # pencils
    "plbNewPencil": (_v, [_v]),
    "plbRetainPencil": (None, [_v]),
    "plbReleasePencil": (None, [_v]),
    "plbSetPencilInt": (_i, [_v, _s, _i]),
    "plbSetPencilFloat": (_i, [_v, _s, _f]),
    "plbSetPencilString": (_i, [_v, _s, _s]),
    "plbSetPencilFloats": (_i, [_v, _s, _fp, _z]),
    "plbGetPencilFloat": (_f, [_v, _s]),
    "plbCommitPencil": (_i, [_v]),
    # paper
    "plbNewPaper": (_v, [_v, _i, _i]),
    "plbRetainPaper": (None, [_v]),
    "plbReleasePaper": (None, [_v]),
    "plbSetPaperInt": (_i, [_v, _s, _i]),
    "plbSetPaperFloat": (_i, [_v, _s, _f]),
    "plbSetPaperString": (_i, [_v, _s, _s]),
    "plbGetPaperFloat": (_f, [_v, _s]),
    "plbGetPaperString": (_s, [_v, _s]),
    "plbCommitPaper": (_i, [_v]),
    "plbClearPaper": (_i, [_v]),
    "plbReadPaperField": (_i, [_v, _i, _fp, _z]),
    "plbSetPaperHeights": (_i, [_v, _fp, _z]),
    "plbGetToolBufferSide": (_i, [_v, _v]),
    "plbReadToolBuffer": (_i, [_v, _v, _i, _fp, _z]),
    "plbClearToolBuffer": (_i, [_v, _v]),
    "plbReadPaperIntensity8": (_i, [_v, _P(ctypes.c_uint8), _z]),
    "plbReadPaperIntensity16": (_i, [_v, _P(ctypes.c_uint16), _z]),
    "plbSavePaperImage": (_i, [_v, _s]),
    "plbDefaultSaveOptions": (None, [_P(SaveOptions)]),
    "plbSavePaperImageWithOptions": (_i, [_v, _s, _P(SaveOptions)]),
    "plbWriteImage": (_i, [_s, _i, _i, _fp, _P(SaveOptions)]),
    "plbSavePaperFields": (_i, [_v, _s]),
    # dab batches
    "plbNewBatch": (_v, [_v]),
    "plbRetainBatch": (None, [_v]),
    "plbReleaseBatch": (None, [_v]),
    "plbBatchAddDab": (_i, [_v, _v, _f, _f, _f, _f, _f]),
    "plbBatchAddDabs": (_i, [_v, _v, _fp, _z, _z]),
    "plbBatchAddStrokeJSON": (_i, [_v, _v, _s]),
    "plbGetBatchSize": (_z, [_v]),
    "plbClearBatch": (_i, [_v]),
    "plbApplyBatch": (_i, [_v, _v]),
    # strokes as data
    "plbGetBatchDabs": (_i, [_v, _z, _P(Dab), _z]),
    "plbGetBatchStrokeCount": (_z, [_v]),
    "plbGetBatchStrokes": (_i, [_v, _z, _P(Stroke), _z]),
    "plbDefaultSvgOptions": (None, [_P(SvgOptions)]),
    "plbWriteStrokesSVG": (_i, [_s, _i, _i, _f, _P(Stroke), _z, _P(Dab), _z, _P(SvgOptions)]),
    # image-based rendering
    "plbDefaultSmudgeOptions": (None, [_P(SmudgeOptions)]),
    "plbDrawImageTone": (_i, [_v, _v, _fp, _z, _f]),
    "plbDefaultImageToneOptions": (None, [_P(ImageToneOptions)]),
    "plbDrawImage": (_i, [_v, _v, _v, _fp, _z, _P(ImageToneOptions)]),
    "plbSmudgeImage": (_i, [_v, _v, _v, _fp, _z, _P(SmudgeOptions)]),
    "plbRubPaper": (_i, [_v, _v, _f]),
    # 3D models
    "plbDefaultRenderOptions": (None, [_P(RenderOptions)]),
    "plbScanIntensity": (_i, [_fp, _i, _i, _fp, _i, _i]),
    "plbRenderScene": (_i, [_v, _s, _P(RenderOptions), _P(_v), _P(RenderReport)]),
    "plbRenderSceneJSON": (_i, [_v, _s, _s, _P(RenderOptions), _P(_v), _P(RenderReport)]),
    "plbGetRenderReportJSON": (_s, [_P(RenderReport)]),
    "plbMakeToneChart": (_i, [_v, _s, _i, _s, _P(_s)]),
    "plbWriteDemoModels": (_i, [_s]),
    "plbGetCacheInfo": (_i, [_P(_s), _P(ctypes.c_uint64), _P(ctypes.c_uint64), _P(ctypes.c_uint64)]),
    "plbClearCache": (_i, [_P(ctypes.c_uint64)]),
}

# ---- loading -----------------------------------------------------------------------------------

LIBRARY_NAME = "libplumbago.so"


def library_path() -> str:
    """The library this package loads: $PLUMBAGO_LIBRARY (a build tree's libplumbago.so), else
    the libplumbago.so installed beside this file, else libplumbago.so.0 on the loader's path."""
    env = os.environ.get("PLUMBAGO_LIBRARY")
    if env:
        return env
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), LIBRARY_NAME)
    return here if os.path.exists(here) else "libplumbago.so.0"


# What crosses into C is checked first (ctypes itself wraps integers silently to the C type's
# width, passes NaN on, and cuts a string at its first NUL): integers must be integers within
# the C type's range, floating-point values finite numbers, strings free of NUL.
_INT_RANGES = {ctypes.c_int: (-2**31, 2**31 - 1), ctypes.c_int64: (-2**63, 2**63 - 1),
               ctypes.c_uint32: (0, 2**32 - 1), ctypes.c_size_t: (0, 2**64 - 1)}
_REALS = (ctypes.c_float, ctypes.c_double)


def _bad(kind: str, message: str) -> Exception:
    from . import errors  # errors imports this module: imported when needed

    cls = {"type": errors.WrongType, "range": errors.OutOfRange, "value": errors.InvalidArgument}[kind]
    return cls(message, {"type": 5, "range": 6, "value": 2}[kind])


def checked(kind: Any, v: Any, where: str) -> Any:
    """v as the C type `kind` takes it, or the package's error: an integer (an integral float
    too) within the type's range, a finite number, bytes without NUL; other kinds as given."""
    if kind in _INT_RANGES:
        if isinstance(v, (float, np_floating)):
            if not float(v).is_integer():  # 8.5, NaN and infinities
                raise _bad("type", f"{where} must be an integer, not {v!r}")
            v = int(v)
        if v is None or not hasattr(v, "__index__"):
            raise _bad("type", f"{where} must be an integer, not {v!r}")
        lo, hi = _INT_RANGES[kind]
        n = operator.index(v)
        if not lo <= n <= hi:
            raise _bad("range", f"{where} is {n}, outside [{lo}, {hi}] (the C type {kind.__name__})")
        return n
    if kind in _REALS:
        if v is None or isinstance(v, (str, bytes)):
            raise _bad("type", f"{where} must be a number, not {v!r}")
        x = float(v)
        if not math.isfinite(x):
            raise _bad("range", f"{where} must be a finite number, not {x}")
        return x
    if kind is ctypes.c_char_p and isinstance(v, bytes) and b"\0" in v:
        raise _bad("value", f"{where} holds a NUL character")
    return v


def set_field(struct: ctypes.Structure, name: str, value: Any, what: str = "") -> None:
    """Sets a struct field, the value checked against the field's C type first (ctypes wraps
    integers silently: a seed of 2**32 + 1 became 1)."""
    kind = dict((f[0], f[1]) for f in type(struct)._fields_)[name]
    setattr(struct, name, checked(kind, value, what or name))


class _Checked:
    """A C function whose arguments are checked (_check_arg) before each call."""

    __slots__ = ("fn", "name", "kinds")

    def __init__(self, name: str, fn: Any, kinds: list[Any]):
        self.fn, self.name = fn, name
        self.kinds = [(i, k) for i, k in enumerate(kinds) if k in _INT_RANGES or k in _REALS or k is ctypes.c_char_p]

    def __call__(self, *args: Any) -> Any:
        values = list(args)
        for i, k in self.kinds:
            if i < len(values):
                values[i] = checked(k, values[i], f"{self.name}: argument {i + 1}")
        return self.fn(*values)


class _Library:
    """The library's functions by name, each checked; the CDLL itself is .cdll."""

    def __init__(self, cdll: ctypes.CDLL):
        self.cdll = cdll


def _load() -> _Library:
    cdll = ctypes.CDLL(library_path())
    lib = _Library(cdll)
    for name, (res, args) in SIGNATURES.items():
        # A library older than this package lacks the newest functions: those stay unbound and
        # raise AttributeError when called, the rest keep working.
        fn = getattr(cdll, name, None)
        if fn is None:
            continue
        fn.restype = res
        fn.argtypes = args
        setattr(lib, name, _Checked(name, fn, args))
    return lib


lib = _load()
path = library_path()
