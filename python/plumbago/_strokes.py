"""Strokes with their dabs, a batch's or a render's, and SVG (docs/strokes.md, "Strokes as data")."""

from __future__ import annotations

import ctypes
import os
from typing import Any, Iterable, Optional, Sequence, Union

import numpy as np

from . import _lib
from ._core import (_DAB_P, _STROKE_DTYPE, _STROKE_P, DAB_DTYPE, ArrayLike, Batch, PathLike, Stroke, _b, _dab_array,
                    _stroke_records, _strokes_from)
from .errors import InvalidArgument, check

_L = _lib.lib


class StrokeSet:
    """Strokes with their dabs (the C++ wrapper's plumbago::StrokeSet): a batch's
    (StrokeSet.from_batch), or a render's gathered as it draws (render(..., strokes=True) puts
    one in report.strokes). Each stroke's first_dab indexes dabs, a DAB_DTYPE array;
    step_names are a render's step names by step (SVG layer labels). width, height and dpi,
    when known (a render's), are the paper's and the defaults of write_svg."""

    def __init__(self, strokes: Iterable[Stroke] = (), dabs: Optional[ArrayLike] = None,
                 step_names: Sequence[str] = (), width: Optional[int] = None, height: Optional[int] = None,
                 dpi: Optional[float] = None):
        self.strokes: list[Stroke] = list(strokes)
        self.dabs: np.ndarray = _dab_array(dabs).copy()
        self.step_names: list[str] = list(step_names)
        self.width, self.height, self.dpi = width, height, dpi

    @classmethod
    def from_batch(cls, batch: Batch) -> "StrokeSet":
        """A batch's strokes and dabs."""
        return cls(batch.strokes(), batch.dabs())

    def __len__(self) -> int:
        """The number of strokes."""
        return len(self.strokes)

    def __repr__(self) -> str:
        return f"<plumbago.StrokeSet {len(self.strokes)} strokes, {self.dabs.size} dabs>"

    def dabs_of(self, stroke: Union[int, Stroke]) -> np.ndarray:
        """The dabs of a stroke (or of the stroke at that index), a view of dabs."""
        s = self.strokes[stroke] if isinstance(stroke, int) else stroke
        return self.dabs[s.dab_slice]

    def append(self, other: Union["StrokeSet", Batch]) -> None:
        """Appends another set's or a batch's strokes and dabs, renumbered into this set's dabs."""
        src = other if isinstance(other, StrokeSet) else StrokeSet.from_batch(other)
        base = self.dabs.size
        self.dabs = np.concatenate([self.dabs, src.dabs])
        self.strokes += [Stroke(s.first_dab + base, *[getattr(s, f) for f in _AFTER_FIRST]) for s in src.strokes]
        if len(src.step_names) > len(self.step_names):
            self.step_names += [""] * (len(src.step_names) - len(self.step_names))
        for i, name in enumerate(src.step_names):
            self.step_names[i] = name or self.step_names[i]

    def _append_c(self, step_name: str, strokes: Any, n: int, dabs: Any, m: int) -> None:
        """Appends C arrays of n PlbStroke and m PlbDab (valid during a strokes callback only)."""
        base = self.dabs.size
        d = np.ctypeslib.as_array(dabs, (m,)).view(DAB_DTYPE).copy() if m else np.empty(0, DAB_DTYPE)
        rec = np.ctypeslib.as_array(strokes, (n,)).view(_STROKE_DTYPE) if n else np.empty(0, _STROKE_DTYPE)
        new = _strokes_from(rec, base)
        self.dabs = np.concatenate([self.dabs, d]) if base else d
        self.strokes += new
        for s in new:
            if s.step >= 0:
                if len(self.step_names) <= s.step:
                    self.step_names += [""] * (s.step + 1 - len(self.step_names))
                self.step_names[s.step] = step_name

    def write_svg(self, path: PathLike, width: Optional[int] = None, height: Optional[int] = None,
                  dpi: Optional[float] = None, *, millimetres: bool = False) -> None:
        """Writes the strokes as SVG (see write_svg); width, height and dpi default to the set's."""
        write_svg(self, path, width, height, dpi, millimetres=millimetres)


_AFTER_FIRST = [f for f in Stroke.__dataclass_fields__ if f != "first_dab"]


def write_svg(strokes: Union[StrokeSet, Batch], path: PathLike, width: Optional[int] = None,
              height: Optional[int] = None, dpi: Optional[float] = None, *, millimetres: bool = False,
              step_names: Optional[Sequence[str]] = None) -> None:
    """Writes strokes (a StrokeSet or a Batch's) as SVG (plbWriteStrokesSVG): one <path> per
    stroke through its dabs, in Inkscape layers by render step and kind, on a paper of width x
    height cells at dpi (the width and height attributes in mm; the viewBox in cells, or mm with
    millimetres=True). width, height and dpi default to the StrokeSet's (a render's paper);
    step_names (layer labels) to its step_names."""
    s = strokes if isinstance(strokes, StrokeSet) else StrokeSet.from_batch(strokes)
    w, h, d = (v if v is not None else dv for v, dv in ((width, s.width), (height, s.height), (dpi, s.dpi)))
    if w is None or h is None or d is None:
        raise InvalidArgument("write_svg needs the paper's width, height and dpi (only a render's StrokeSet "
                              "knows them)", 2)
    rec = _stroke_records(s.strokes)
    dabs = _dab_array(s.dabs)
    names = list(s.step_names if step_names is None else step_names)
    o = _lib.SvgOptions()
    _L.plbDefaultSvgOptions(ctypes.byref(o))
    o.millimetres = 1 if millimetres else 0
    arr = (ctypes.c_char_p * max(len(names), 1))(*[n.encode() for n in names])
    o.stepNames = ctypes.cast(arr, ctypes.POINTER(ctypes.c_char_p)) if names else None
    o.stepNameCount = len(names)
    # 1-record buffers for empty arrays: the library checks counts, not empty pointers
    rec_buf = rec if rec.size else np.zeros(1, _STROKE_DTYPE)
    dab_buf = dabs if dabs.size else np.zeros(1, DAB_DTYPE)
    check(_L.plbWriteStrokesSVG(_b(path), int(w), int(h), float(d), rec_buf.ctypes.data_as(_STROKE_P), rec.size,
                                dab_buf.ctypes.data_as(_DAB_P), dabs.size, ctypes.byref(o)), None, os.fspath(path))
