"""Devices, pencils, papers and dab batches: the objects of the C API as Python classes."""

from __future__ import annotations

import ctypes
import enum
import json
import os
import threading
from dataclasses import dataclass
from typing import Any, Callable, Iterable, Mapping, Optional, Sequence, TypeVar, Union

import numpy as np

from . import _lib
from .errors import InvalidArgument, WrongType, check, fail, keep, raise_pending

_L = _lib.lib
PathLike = Union[str, "os.PathLike[str]"]
ArrayLike = Any  # anything numpy.asarray takes
_FLOAT_P = ctypes.POINTER(ctypes.c_float)


def _b(s: Optional[str]) -> Optional[bytes]:
    return None if s is None else os.fsencode(s) if isinstance(s, os.PathLike) else str(s).encode()


def _str(p: Optional[bytes]) -> str:
    return (p or b"").decode(errors="replace")


def _floats(a: ArrayLike, shape: Optional[tuple[int, ...]] = None, what: str = "array") -> np.ndarray:
    """a as a C-contiguous float32 array (no copy when it already is one)."""
    arr = np.ascontiguousarray(a, dtype=np.float32)
    if shape is not None and arr.shape != shape:
        raise InvalidArgument(f"{what} must have shape {shape}, not {arr.shape}", 2)
    return arr


def _fptr(arr: np.ndarray) -> Any:
    return arr.ctypes.data_as(_FLOAT_P)


def _out(shape: tuple[int, ...], dtype: Any, out: Optional[np.ndarray], what: str) -> np.ndarray:
    """An array the C call writes into: `out` when given (it must fit exactly), else a new one."""
    if out is None:
        return np.empty(shape, dtype=dtype)
    if out.shape != shape or out.dtype != np.dtype(dtype) or not out.flags.c_contiguous or not out.flags.writeable:
        raise InvalidArgument(f"out for {what} must be a writeable C-contiguous {np.dtype(dtype).name} "
                              f"array of shape {shape}", 2)
    return out


class Field(enum.IntEnum):
    """Fields of the paper that can be read back (PlbField)."""

    INTENSITY = 0
    HEIGHT = 1
    GRAPHITE = 2
    CLAY = 3
    WAX = 4
    SATURATION = 5


def _field(f: Union[str, int, Field]) -> Field:
    if isinstance(f, str):
        try:
            return Field[f.upper()]
        except KeyError:
            raise InvalidArgument(f"no paper field '{f}': use one of "
                                  f"{', '.join(x.name.lower() for x in Field)}", 2) from None
    return Field(f)


# ---- library-wide functions ------------------------------------------------------------------

def version() -> str:
    """The library's version, "major.minor.patch"."""
    return _str(_L.plbGetVersionString())


def version_info() -> tuple[int, int, int]:
    """The library's version as (major, minor, patch)."""
    v = int(_L.plbGetVersion())
    return v // 10000, v // 100 % 100, v % 100


@dataclass(frozen=True)
class DeviceInfo:
    """A device Device() can open: its config string and a one-line description."""

    config: str
    description: str


def devices() -> list[DeviceInfo]:
    """The devices Device() can open ("reference" included), best first."""
    return [DeviceInfo(_str(_L.plbGetDeviceConfig(i)), _str(_L.plbGetDeviceDescription(i)))
            for i in range(int(_L.plbGetDeviceCount()))]


def parameter_markdown() -> str:
    """Every object's parameters (name, type, range, default, meaning) as Markdown: the text of
    docs/parameters.md."""
    return _str(_L.plbGetParameterMarkdown())


@dataclass(frozen=True)
class Parameter:
    """One parameter of a pencil or paper, as docs/parameters.md lists it."""

    name: str
    type: str  # "int", "float", "string" or "floats"
    range: str
    default: str
    meaning: str


_param_cache: dict[str, dict[str, Parameter]] = {}


def parameters(obj: str) -> dict[str, Parameter]:
    """The parameters of "pencil" or "paper", by name (from the library's own table)."""
    if not _param_cache:
        section = None
        for line in parameter_markdown().splitlines():
            if line.startswith("## "):
                section = line[3:].strip()
                _param_cache[section] = {}
            elif section and line.startswith("| `"):
                cells = [c.strip() for c in line.strip().strip("|").split("|")]
                name = cells[0].strip("`")
                _param_cache[section][name] = Parameter(name, *cells[1:5])
    if obj not in _param_cache:
        raise InvalidArgument(f"no parameter table for '{obj}': use one of {', '.join(_param_cache)}", 2)
    return dict(_param_cache[obj])


class NameSet(enum.IntEnum):
    """The sets of names the library knows (PlbNameSet), each from one table in the library."""

    PAPER_TEXTURE = 0
    PAPER_PRESET = 1
    GRADE = 2
    TOOL = 3
    BLENDER = 4
    TIP = 5
    STROKE_KIND = 6
    STROKE_TYPE = 7
    EDGE_KIND = 8
    OUTLINE_METHOD = 9
    OUTLINE_ACCENT = 10
    SHADING_METHOD = 11
    CHART_APPROACH = 12


def names(which: NameSet) -> list[str]:
    """Every name of a set, in the library's table order (for the tool, stroke and edge kinds the
    index is the value: names(NameSet.TOOL)[Tool.STUMP] == "stump")."""
    n = int(_L.plbGetNameCount(int(which)))
    if n < 0:
        fail(None)
    out = []
    for i in range(n):
        name = _L.plbGetName(int(which), i)
        if name is None:
            fail(None)
        out.append(_str(name))
    return out


def _name_enum(cls: str, which: NameSet, doc: str) -> Any:
    """An IntEnum of the set's names (upper case, '-' as '_'), valued by their index."""
    e = enum.IntEnum(cls, [(n.upper().replace("-", "_"), i) for i, n in enumerate(names(which))],
                     module=__name__)
    e.__doc__ = doc
    return e


def field_range(obj: str, name: str) -> tuple[float, float]:
    """The range (min, max) of a numeric field: obj "pencil" or "paper" with a parameter name, or
    "scene" with a scene field's path ("paper.size", "outline.pressure"; docs/scenes.md)."""
    lo, hi = ctypes.c_double(), ctypes.c_double()
    check(_L.plbGetFieldRange(_b(obj), _b(name), ctypes.byref(lo), ctypes.byref(hi)), None)
    return lo.value, hi.value


# ---- handles ---------------------------------------------------------------------------------

_H = TypeVar("_H", bound="_Handle")


class _Handle:
    """A reference to a C object, released by close(), by leaving a with block or when collected.

    Each object also holds its own reference to its device's handle, so that its errors can be
    read even after the Device object that made it was closed."""

    _release: Callable[[Any], None]
    _retain: Callable[[Any], None]
    _h: Optional[int] = None
    _dev: Optional[int] = None

    def _adopt(self, handle: Optional[int], device: Optional[int]) -> None:
        self._h = handle
        if device is not None and device != handle:
            _L.plbRetainDevice(device)
        self._dev = device

    @property
    def handle(self) -> Optional[int]:
        """The C handle (an integer; None once closed), for passing to other bindings."""
        return self._h

    @property
    def closed(self) -> bool:
        """True once close() was called."""
        return self._h is None

    def close(self) -> None:
        """Drops this object's reference to the C object (its device memory is freed with the
        last one). Later calls on it raise InvalidHandle."""
        h, d = self._h, self._dev
        self._h = self._dev = None
        if h is not None:
            type(self)._release(h)
        if d is not None and d != h:
            _L.plbReleaseDevice(d)

    def share(self: _H) -> _H:
        """A second Python object for the same C object, holding its own reference: closing one
        leaves the other usable."""
        other = object.__new__(type(self))
        other.__dict__.update(self.__dict__)
        type(self)._retain(self._h)
        other._adopt(self._h, self._dev)
        return other

    def __enter__(self):
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __del__(self) -> None:
        try:
            self.close()
        except Exception:  # interpreter shutdown
            pass

    def _check(self, code: int, path: Optional[str] = None, reading: bool = False) -> None:
        check(code, self._dev, path, reading)


_error_functions: dict[int, list[Any]] = {}  # trampolines stay alive as long as C may call them
_error_lock = threading.Lock()


class Device(_Handle):
    """An OpenCL device, the host reference or the host loop.

    config: "auto" (the best OpenCL device, else the reference), "reference", "host" (the
    kernels' float arithmetic in a loop on one thread), "opencl",
    "opencl:platform=N,device=M" or a part of a device name; None or "" uses $PLUMBAGO_DEVICE,
    else "auto". Raises NoDevice when nothing matches.
    """

    _release = staticmethod(lambda h: _L.plbReleaseDevice(h))
    _retain = staticmethod(lambda h: _L.plbRetainDevice(h))

    def __init__(self, config: Optional[str] = "auto"):
        h = _L.plbNewDevice(_b(config) if config else None)
        if not h:
            fail(None)
        self._adopt(h, h)

    def get_string(self, name: str) -> str:
        """A string property: "name", "kind" ("reference" or "opencl"), "version", "notice"."""
        s = _L.plbGetDeviceString(self._h, _b(name))
        if s is None:
            fail(self._h)
        return _str(s)

    def get_int(self, name: str) -> int:
        """An integer property: "compute_units", "global_memory_mb", "max_allocation_mb",
        "program_builds", "last_build_us"."""
        v = int(_L.plbGetDeviceInt(self._h, _b(name)))
        if v == -1:
            fail(self._h)
        return v

    @property
    def name(self) -> str:
        """The device's name."""
        return self.get_string("name")

    @property
    def kind(self) -> str:
        """ "reference" or "opencl"."""
        return self.get_string("kind")

    @property
    def notice(self) -> str:
        """Why "auto" chose this device (may be "")."""
        return self.get_string("notice")

    @property
    def compute_units(self) -> int:
        """The device's compute units (PoCL: the threads it runs kernels on)."""
        return self.get_int("compute_units")

    def on_error(self, func: Optional[Callable[[int, str], Any]]) -> None:
        """Calls func(code, message) for each error of this device as it is recorded (None
        removes it). An exception func raises is re-raised by the call that failed."""
        def trampoline(_user: Any, code: int, message: Optional[bytes]) -> None:
            try:
                func(int(code), _str(message))
            except BaseException as e:  # noqa: B902 - re-raised by the Python caller
                keep(e)

        cb = _lib.ERROR_FUNCTION(trampoline) if func is not None else _lib.ERROR_FUNCTION()
        with _error_lock:
            if func is not None:
                # kept for the process: another thread may be inside the one this replaces
                _error_functions.setdefault(self._h, []).append(cb)
            _L.plbSetDeviceErrorFunction(self._h, cb, None)
        raise_pending()

    def __repr__(self) -> str:
        return f"<plumbago.Device {self.name!r}>" if self._h else "<plumbago.Device closed>"


_default_devices: dict[str, Device] = {}
_default_lock = threading.Lock()


def default_device(config: Optional[str] = None) -> Device:
    """A device opened once per process and config and kept (None: $PLUMBAGO_DEVICE, else
    "auto"). render() and the batch workers use it so that programs are built once."""
    key = config or os.environ.get("PLUMBAGO_DEVICE") or "auto"
    with _default_lock:
        dev = _default_devices.get(key)
        if dev is None or dev.closed:
            dev = _default_devices[key] = Device(key)
        return dev


def _set_params(obj: _Handle, setters: tuple[Any, Any, Any, Any], kind: str, params: Mapping[str, Any]) -> None:
    set_int, set_float, set_string, set_floats = setters
    for name, value in params.items():
        n = _b(name)
        if isinstance(value, (str, os.PathLike)):
            code = set_string(obj._h, n, _b(value))
        elif isinstance(value, (bool, int, np.integer)):
            v = int(value)
            code = set_int(obj._h, n, v) if -2**31 <= v < 2**31 else set_float(obj._h, n, float(v))
        elif isinstance(value, (float, np.floating)):
            code = set_float(obj._h, n, float(value))
        elif isinstance(value, (Sequence, np.ndarray)) or hasattr(value, "__array__"):
            if set_floats is None:
                raise WrongType(f"{kind} parameter '{name}': {kind} parameters take no arrays", 5)
            arr = _floats(value).ravel()
            code = set_floats(obj._h, n, _fptr(arr), arr.size)
        else:
            raise WrongType(f"{kind} parameter '{name}': {type(value).__name__} is not a number, "
                            "string or sequence of numbers", 5)
        obj._check(code)


class Pencil(_Handle):
    """A pencil, blender or eraser. Keyword arguments are parameters (docs/parameters.md):
    strings (grade="2B", tip="broad", tool="stump"), numbers (point_size=1.2) and float arrays
    (tip_polygon=[x0, y0, x1, y1, ...] or [[x, y], ...], ci_vertices=[...]); they are set and
    committed."""

    _release = staticmethod(lambda h: _L.plbReleasePencil(h))
    _retain = staticmethod(lambda h: _L.plbRetainPencil(h))

    def __init__(self, device: Device, **params: Any):
        h = _L.plbNewPencil(device._h)
        if not h:
            fail(device._h)
        self._adopt(h, device._dev)
        self.device = device
        self.set(**params)

    def set(self, commit: bool = True, **params: Any) -> "Pencil":
        """Sets parameters by keyword and (unless commit=False) commits them; returns self."""
        _set_params(self, (_L.plbSetPencilInt, _L.plbSetPencilFloat, _L.plbSetPencilString,
                           _L.plbSetPencilFloats), "pencil", params)
        if commit:
            self.commit()
        return self

    def commit(self) -> None:
        """Validates the pending parameters and makes them the pencil's state."""
        self._check(_L.plbCommitPencil(self._h))

    def get(self, name: str) -> float:
        """A numeric parameter's committed value."""
        v = float(_L.plbGetPencilFloat(self._h, _b(name)))
        if v != v:
            fail(self._dev)
        return v


DabArray = ArrayLike  # (n, 5..7) records: x, y, pressure, slant, rotation[, size scale[, c scale]]
StrokeSpec = Union[str, Mapping[str, Any]]  # a stroke or mark to draw, as docs/strokes.md describes it


# ---- strokes as data (docs/strokes.md, "Strokes as data") ------------------------------------

# The kinds as the library's tables name them (PlbTool, PlbStrokeKind, PlbEdgeKind values).
Tool = _name_enum("Tool", NameSet.TOOL, """What a dab is laid with (PlbTool; the "tool" of DAB_DTYPE).""")
StrokeKind = _name_enum("StrokeKind", NameSet.STROKE_KIND, """What drew a stroke (PlbStrokeKind).""")
EdgeKind = _name_enum("EdgeKind", NameSet.EDGE_KIND, """The edges an outline stroke follows (PlbEdgeKind).""")


# PlbDab as a numpy record, field for field (x, y, pressure, slant, rotation, size,
# coefficients, width, pencil, tool, grade): dabs are copied straight into such arrays.
# (grade as one S4 bytes field, where numpy's own reading of the Structure gives 4 S1s).
DAB_DTYPE = np.dtype({"names": [n for n, _ in _lib.Dab._fields_],
                      "formats": [np.float32] * 8 + [np.int32] * 2 + ["S4"],
                      "offsets": [getattr(_lib.Dab, n).offset for n, _ in _lib.Dab._fields_],
                      "itemsize": ctypes.sizeof(_lib.Dab)})
_STROKE_DTYPE = np.dtype(_lib.Stroke)
_DAB_P, _STROKE_P = ctypes.POINTER(_lib.Dab), ctypes.POINTER(_lib.Stroke)


def _kind(cls: Any, v: int) -> Any:
    """v as a member of enum cls, or the plain int for a value a newer library added."""
    try:
        return cls(v)
    except ValueError:
        return int(v)


@dataclass(frozen=True)
class Stroke:
    """One stroke (PlbStroke): dab_count consecutive dabs from first_dab (an index into the
    dabs it came with, the path's points) and what drew it. edge is None but for outlines;
    step, repeat and region are -1 outside a render's steps and shading."""

    first_dab: int
    dab_count: int
    kind: StrokeKind
    edge: Optional[EdgeKind]
    step: int
    repeat: int
    region: int
    shadow: bool

    @property
    def dab_slice(self) -> slice:
        """The slice of the dabs array that holds this stroke's dabs."""
        return slice(self.first_dab, self.first_dab + self.dab_count)


def _strokes_from(records: np.ndarray, base: int = 0) -> list[Stroke]:
    """Stroke dataclasses from PlbStroke records, their first dabs moved by base."""
    return [Stroke(int(f) + base, int(n), _kind(StrokeKind, k), None if e < 0 else _kind(EdgeKind, e),
                   int(st), int(r), int(g), bool(sh))
            for f, n, k, e, st, r, g, sh in records.tolist()]


def _stroke_records(strokes: Sequence[Stroke]) -> np.ndarray:
    """PlbStroke records of Stroke dataclasses, for the C library."""
    return np.array([(s.first_dab, s.dab_count, int(s.kind), -1 if s.edge is None else int(s.edge), s.step,
                      s.repeat, s.region, int(s.shadow)) for s in strokes], dtype=_STROKE_DTYPE)


def _dab_array(dabs: Optional[ArrayLike]) -> np.ndarray:
    """dabs as a C-contiguous DAB_DTYPE array (empty for None)."""
    if dabs is None:
        return np.empty(0, DAB_DTYPE)
    a = np.ascontiguousarray(dabs)
    if a.dtype != DAB_DTYPE or a.ndim != 1:
        raise InvalidArgument(f"dabs must be a 1-D array of plumbago.DAB_DTYPE (Batch.dabs()), not {a.dtype} "
                              f"of shape {a.shape}", 2)
    return a


# ---- image saving options (PlbSaveOptions) ------------------------------------------------

Color = Union[str, Sequence[float]]  # "#rrggbb" or (r, g, b) in [0, 1]


def _color(c: Color, what: str) -> tuple[float, float, float]:
    if isinstance(c, str):
        h = c.lstrip("#")
        if len(h) != 6:
            raise InvalidArgument(f"{what} must be \"#rrggbb\" or (r, g, b), not {c!r}", 2)
        try:
            return tuple(int(h[i:i + 2], 16) / 255.0 for i in (0, 2, 4))  # type: ignore[return-value]
        except ValueError:
            raise InvalidArgument(f"{what} must be \"#rrggbb\" or (r, g, b), not {c!r}", 2) from None
    v = [float(x) for x in c]
    if len(v) != 3:
        raise InvalidArgument(f"{what} must have 3 components (r, g, b), not {len(v)}", 2)
    return v[0], v[1], v[2]


def _save_options(bits: Optional[int], alpha: bool, tint: Optional[bool], paper_color: Optional[Color],
                  graphite_color: Optional[Color]) -> Optional[_lib.SaveOptions]:
    """The PlbSaveOptions the keywords ask for, from the library's defaults; None when they ask
    for nothing but the defaults. tint None: tinted when a colour is given without alpha."""
    if bits is None and not alpha and not tint and paper_color is None and graphite_color is None:
        return None
    o = _lib.SaveOptions()
    _L.plbDefaultSaveOptions(ctypes.byref(o))
    if bits is not None:
        o.bits = int(bits)
    o.alpha = 1 if alpha else 0
    if tint is None:
        tint = not alpha and (paper_color is not None or graphite_color is not None)
    o.tint = 1 if tint else 0
    if paper_color is not None:
        o.paper[:] = _color(paper_color, "paper_color")
    if graphite_color is not None:
        o.graphite[:] = _color(graphite_color, "graphite_color")
    return o


class Batch(_Handle):
    """An ordered batch of dabs, strokes and marks (3.4), applied with Paper.apply()."""

    _release = staticmethod(lambda h: _L.plbReleaseBatch(h))
    _retain = staticmethod(lambda h: _L.plbRetainBatch(h))

    def __init__(self, device: Device):
        h = _L.plbNewBatch(device._h)
        if not h:
            fail(device._h)
        self._adopt(h, device._dev)
        self.device = device

    def add_dab(self, pencil: Pencil, x: float, y: float, pressure: float, slant: float = 0.0,
                rotation: float = 0.0) -> None:
        """Appends one dab: position in cells, pressure in [0, 1], slant and rotation in degrees."""
        self._check(_L.plbBatchAddDab(self._h, pencil._h, float(x), float(y), float(pressure),
                                      float(slant), float(rotation)))

    def add_dabs(self, pencil: Pencil, dabs: DabArray) -> None:
        """Appends an (n, 5) to (n, 7) array of records x, y, pressure, slant, rotation, then
        optionally a point size scale and a pressure distribution scale (nothing is added if
        any record is invalid)."""
        a = _floats(dabs)
        if a.ndim != 2 or not 5 <= a.shape[1] <= 7:
            raise InvalidArgument(f"dabs must be an (n, 5..7) array of x, y, pressure, slant, "
                                  f"rotation[, size[, c]], not shape {a.shape}", 2)
        self._check(_L.plbBatchAddDabs(self._h, pencil._h, _fptr(a), a.shape[0], a.shape[1]))

    def add_stroke(self, pencil: Pencil, stroke: StrokeSpec) -> None:
        """Appends a stroke or mark (hatching, zigzag, feathering) given as a dict or JSON text
        (docs/strokes.md), expanded into dabs from its seed."""
        text = stroke if isinstance(stroke, str) else json.dumps(stroke)
        self._check(_L.plbBatchAddStrokeJSON(self._h, pencil._h, _b(text)))

    def __len__(self) -> int:
        """The number of dabs in the batch."""
        n = int(_L.plbGetBatchSize(self._h))
        if n == 0 and self._h is None:
            fail(self._dev)
        return n

    def clear(self) -> None:
        """Removes all dabs."""
        self._check(_L.plbClearBatch(self._h))

    def dabs(self, first: int = 0, count: Optional[int] = None) -> np.ndarray:
        """The batch's dabs from index first (count of them, default to the end) as a numpy
        array of DAB_DTYPE records (PlbDab: x, y, pressure, slant, rotation, size, coefficients,
        width in mm, pencil, tool, grade), copied straight into the array's memory."""
        n = len(self) - int(first) if count is None else int(count)
        arr = np.empty(max(n, 0), DAB_DTYPE)
        # a 1-record buffer when none are asked for: the library still checks handle and range
        buf = arr if arr.size else np.empty(1, DAB_DTYPE)
        self._check(_L.plbGetBatchDabs(self._h, int(first), buf.ctypes.data_as(_DAB_P), n))
        return arr

    def stroke_count(self) -> int:
        """The number of strokes: one per stroke added, one per stroke of a mark (more where its
        clip lifts it); dabs added alone are in none."""
        n = int(_L.plbGetBatchStrokeCount(self._h))
        if n == 0 and self._h is None:
            fail(self._dev)
        return n

    def strokes(self) -> list[Stroke]:
        """The batch's strokes as Stroke dataclasses; their first_dab index dabs()."""
        n = self.stroke_count()
        rec = np.empty(max(n, 1), _STROKE_DTYPE)
        self._check(_L.plbGetBatchStrokes(self._h, 0, rec.ctypes.data_as(_STROKE_P), n))
        return _strokes_from(rec[:n])


@dataclass(frozen=True)
class ToneResult:
    """What Paper.draw_image() reached: the darkest tone of the pencil alone, the darkest with
    the dark layer, and whether the dark layer was drawn."""

    darkest_pencil: float
    darkest: float
    dark_layer: bool


class Paper(_Handle):
    """A paper of width x height cells on a device. Keyword arguments are parameters (texture,
    dpi, seed, weight, ...; docs/parameters.md), set and committed; the first commit makes the
    heights. Fields are read as (height, width) numpy arrays, row 0 at the top."""

    _release = staticmethod(lambda h: _L.plbReleasePaper(h))
    _retain = staticmethod(lambda h: _L.plbRetainPaper(h))

    def __init__(self, device: Device, width: int, height: int, **params: Any):
        h = _L.plbNewPaper(device._h, width, height)
        if not h:
            fail(device._h)
        self._adopt(h, device._dev)
        self.device = device
        self.set(**params)

    @classmethod
    def _wrap(cls, device: Device, handle: int) -> "Paper":
        p = object.__new__(cls)
        p._adopt(handle, device._dev)
        p.device = device
        return p

    @property
    def width(self) -> int:
        """Width in cells."""
        return int(self.get("width"))

    @property
    def height(self) -> int:
        """Height in cells."""
        return int(self.get("height"))

    @property
    def shape(self) -> tuple[int, int]:
        """(height, width): the shape of the arrays read from the paper."""
        return self.height, self.width

    def set(self, commit: bool = True, **params: Any) -> "Paper":
        """Sets parameters by keyword and (unless commit=False) commits them; returns self."""
        _set_params(self, (_L.plbSetPaperInt, _L.plbSetPaperFloat, _L.plbSetPaperString, None),
                    "paper", params)
        if commit:
            self.commit()
        return self

    def commit(self) -> None:
        """Validates and applies the pending parameters; changing texture, seed or height_image
        remakes the heights and clears the lead."""
        self._check(_L.plbCommitPaper(self._h))

    def get(self, name: str) -> Union[float, str]:
        """A committed parameter or a property: numbers ("dpi", "seed", "width", "memory_mb",
        "last_apply_dabs", "last_apply_seconds", ...) as float, strings ("texture", "effects")
        as str."""
        p = parameters("paper").get(name)
        if name == "effects" or (p is not None and p.type == "string"):
            s = _L.plbGetPaperString(self._h, _b(name))
            if s is None:
                fail(self._dev)
            return _str(s)
        v = float(_L.plbGetPaperFloat(self._h, _b(name)))
        if v != v:
            fail(self._dev)
        return v

    @property
    def effects(self) -> str:
        """The effects the device simulates for this paper and the buffers it holds."""
        return str(self.get("effects"))

    def clear(self) -> None:
        """Clears all lead and restores the undamaged heights."""
        self._check(_L.plbClearPaper(self._h))

    def field(self, name: Union[str, Field], out: Optional[np.ndarray] = None) -> np.ndarray:
        """A field ("intensity", "height", "graphite", "clay", "wax", "saturation") as a
        (height, width) float32 array. The device copies straight into the array's memory; pass
        out (float32, C-contiguous, that shape) to reuse one."""
        f = _field(name)
        arr = _out(self.shape, np.float32, out, f.name.lower())
        self._check(_L.plbReadPaperField(self._h, int(f), _fptr(arr), arr.size))
        return arr

    def fields(self) -> dict[str, np.ndarray]:
        """Every field, by name."""
        return {f.name.lower(): self.field(f) for f in Field}

    def intensity(self, out: Optional[np.ndarray] = None) -> np.ndarray:
        """The reflected intensity I in [0, 1] (eq. 3.19) as a (height, width) float32 array."""
        return self.field(Field.INTENSITY, out)

    def intensity8(self, out: Optional[np.ndarray] = None) -> np.ndarray:
        """The intensity quantised to 8 bits (0 = black) as a (height, width) uint8 array."""
        arr = _out(self.shape, np.uint8, out, "intensity8")
        self._check(_L.plbReadPaperIntensity8(self._h, arr.ctypes.data_as(ctypes.POINTER(ctypes.c_uint8)), arr.size))
        return arr

    def intensity16(self, out: Optional[np.ndarray] = None) -> np.ndarray:
        """The intensity quantised to 16 bits as a (height, width) uint16 array."""
        arr = _out(self.shape, np.uint16, out, "intensity16")
        self._check(_L.plbReadPaperIntensity16(self._h, arr.ctypes.data_as(ctypes.POINTER(ctypes.c_uint16)), arr.size))
        return arr

    def save(self, path: PathLike, *, bits: Optional[int] = None, alpha: bool = False, tint: Optional[bool] = None,
             paper_color: Optional[Color] = None, graphite_color: Optional[Color] = None) -> None:
        """Writes the intensity to an image file in any format OpenImageIO writes: by default
        .png (8-bit), .tif/.tiff (16-bit), .exr (float).

        bits: 8 or 16 (integers; .exr 16 = half float) or 32 (float formats). alpha: graphite
        over a transparent ground (alpha = 1 - I) in graphite_color. tint: RGB, the paper in
        paper_color and the graphite in graphite_color (default: on when a colour is given
        without alpha). Colours are "#rrggbb" or (r, g, b) in [0, 1]. What the format cannot
        store (alpha in a .jpg) is InvalidArgument.
        """
        o = _save_options(bits, alpha, tint, paper_color, graphite_color)
        if o is None:
            self._check(_L.plbSavePaperImage(self._h, _b(path)), os.fspath(path))
        else:
            self._check(_L.plbSavePaperImageWithOptions(self._h, _b(path), ctypes.byref(o)), os.fspath(path))

    def save_fields(self, path: PathLike) -> None:
        """Writes every field as a float channel of one OpenEXR file (.exr): "intensity",
        "height", "graphite", "clay", "wax" and "saturation"."""
        self._check(_L.plbSavePaperFields(self._h, _b(path)), os.fspath(path))

    def set_heights(self, heights: ArrayLike) -> None:
        """Replaces the heights with a (height, width) array in [0, 1] and clears the lead."""
        a = _floats(heights, self.shape, "heights")
        self._check(_L.plbSetPaperHeights(self._h, _fptr(a), a.size))

    def tool_buffer_side(self, tool: Pencil) -> int:
        """The side of the square buffer a blender or eraser keeps on this paper (0 if the tool
        has not touched it)."""
        side = int(_L.plbGetToolBufferSide(self._h, tool._h))
        if side < 0:
            fail(self._dev)
        return side

    def tool_buffer(self, tool: Pencil, component: Union[str, Field] = "graphite") -> Optional[np.ndarray]:
        """One component ("graphite", "clay" or "wax") of a tool's buffer as a (side, side)
        array centred on the tool, or None if the tool has not touched this paper."""
        side = self.tool_buffer_side(tool)
        if side == 0:
            return None
        arr = np.empty((side, side), dtype=np.float32)
        self._check(_L.plbReadToolBuffer(self._h, tool._h, int(_field(component)), _fptr(arr), arr.size))
        return arr

    def clear_tool_buffer(self, tool: Pencil) -> None:
        """Empties a tool's buffer on this paper (its lead is discarded)."""
        self._check(_L.plbClearToolBuffer(self._h, tool._h))

    def apply(self, what: Union[Batch, Pencil], dabs: Optional[DabArray] = None) -> None:
        """Applies a Batch, or (pencil, dabs) an (n, 5..7) array of dab records, in order."""
        if isinstance(what, Batch):
            if dabs is not None:
                raise InvalidArgument("apply(batch) takes no dabs", 2)
            self._check(_L.plbApplyBatch(self._h, what._h))
            return
        with Batch(self.device) as b:
            b.add_dabs(what, dabs)
            self._check(_L.plbApplyBatch(self._h, b._h))

    def draw(self, pencil: Pencil, strokes: Union[StrokeSpec, Iterable[StrokeSpec]]) -> None:
        """Draws a stroke or mark (a dict or JSON text, docs/strokes.md), or a list of them."""
        items = [strokes] if isinstance(strokes, (str, Mapping)) else list(strokes)
        with Batch(self.device) as b:
            for s in items:
                b.add_stroke(pencil, s)
            self._check(_L.plbApplyBatch(self._h, b._h))

    def _image(self, intensity: ArrayLike) -> np.ndarray:
        return _floats(intensity, self.shape, "the image")

    def draw_image_tone(self, pencil: Pencil, intensity: ArrayLike, extra_pressure: float = 0.7) -> None:
        """One pass of the first stage of image-based rendering with a one-cell point:
        p = (now - i) * extra_pressure at each cell (plbDrawImageTone)."""
        a = self._image(intensity)
        self._check(_L.plbDrawImageTone(self._h, pencil._h, _fptr(a), a.size, float(extra_pressure)))

    def draw_image(self, pencil: Pencil, intensity: ArrayLike, dark_pencil: Optional[Pencil] = None, *,
                   extra_pressure: Optional[float] = None, passes: Optional[int] = None,
                   tooth: Optional[float] = None, calibrate: Optional[bool] = None,
                   drawn: Optional[bool] = None) -> ToneResult:
        """The whole first stage, calibrated on swatches of this paper (plbDrawImage); options
        left None keep the library's defaults. Set the heights first. drawn=True draws edge
        lines and hatching layers instead (PlbImageToneOptions.drawn)."""
        o = _lib.ImageToneOptions()
        _L.plbDefaultImageToneOptions(ctypes.byref(o))
        if extra_pressure is not None:
            o.extraPressure = float(extra_pressure)
        if passes is not None:
            o.passes = int(passes)
        if tooth is not None:
            o.tooth = float(tooth)
        if calibrate is not None:
            o.calibrate = 1 if calibrate else 0
        if drawn is not None:
            o.drawn = 1 if drawn else 0
        a = self._image(intensity)
        self._check(_L.plbDrawImage(self._h, pencil._h, dark_pencil._h if dark_pencil else None,
                                    _fptr(a), a.size, ctypes.byref(o)))
        return ToneResult(float(o.darkestPencil), float(o.darkest), bool(o.darkLayer))

    def smudge_image(self, blender: Pencil, eraser: Optional[Pencil], intensity: ArrayLike, *,
                     spacing: Optional[float] = None, length: Optional[float] = None,
                     blend_pressure: Optional[float] = None, highlight: Optional[float] = None,
                     erase_pressure: Optional[float] = None, seed: Optional[int] = None) -> None:
        """Second stage: blender strokes along the isophotes, then eraser strokes in the
        highlights (eraser may be None); options left None keep the library's defaults."""
        o = _lib.SmudgeOptions()
        _L.plbDefaultSmudgeOptions(ctypes.byref(o))
        for field, value in (("spacing", spacing), ("length", length), ("blendPressure", blend_pressure),
                             ("highlight", highlight), ("erasePressure", erase_pressure)):
            if value is not None:
                _lib.set_field(o, field, value)
        if seed is not None:
            _lib.set_field(o, "seed", seed)
        a = self._image(intensity)
        self._check(_L.plbSmudgeImage(self._h, blender._h, eraser._h if eraser else None,
                                      _fptr(a), a.size, ctypes.byref(o)))

    def rub(self, pencil: Pencil, pressure: float) -> None:
        """Rubs the pencil over the whole paper at one pressure (frottage, fig. 3.28)."""
        self._check(_L.plbRubPaper(self._h, pencil._h, float(pressure)))

    def __repr__(self) -> str:
        return f"<plumbago.Paper {self.width}x{self.height}>" if self._h else "<plumbago.Paper closed>"
