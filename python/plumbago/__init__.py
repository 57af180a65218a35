"""Plumbago: graphite pencil drawing on OpenCL devices, from Python.

The C API (include/plumbago/plumbago.h) through ctypes; the library, libplumbago.so, is
installed beside this file by ``pip install .`` ($PLUMBAGO_LIBRARY overrides it, e.g. with a
build tree's). Every failure raises a subclass of plumbago.Error carrying the C error code.

    import numpy as np, plumbago
    with plumbago.Device("auto") as dev:
        paper = plumbago.Paper(dev, 128, 64, texture="rough", dpi=150)
        pencil = plumbago.Pencil(dev, grade="4B", tip="broad")
        paper.apply(pencil, [[x, 32, 0.7, 30, 0] for x in range(10, 118)])
        image = paper.intensity()              # float32 array, shape (64, 128)
    drawing, report = plumbago.render("examples/scenes/church.json", size=512)

Batches of renders, locally or on a Dask cluster: plumbago.batch (docs/python.md).
"""

from __future__ import annotations

from ._core import (DAB_DTYPE, Batch, Device, DeviceInfo, EdgeKind, Field, NameSet, Paper, Parameter, Pencil,
                    Stroke, StrokeKind, ToneResult, Tool, default_device, devices, field_range, names,
                    parameter_markdown, parameters, version, version_info)
from ._render import (Anisotropy, AreaTone, CacheInfo, ImageMetrics, RenderReport, TextureFigures, ToneChartEntry, anisotropy,
                      cache_info, clear_cache, measure, read_image, read_file, render, render_paper, scan, texture_figures, tone_chart,
                      write_demo_models, write_file, write_image)
from ._strokes import StrokeSet, write_svg
from .errors import (BuildFailed, Cancelled, DeviceFailure, Error, FileError, FileNotFound, InvalidArgument,
                     InvalidHandle, InvalidOperation, NoDevice, OutOfMemory, OutOfRange, UnknownError,
                     UnknownParameter, WrongType)

__version__ = version()

__all__ = [
    # objects
    "Device", "Pencil", "Paper", "Batch", "Field", "default_device",
    # library
    "version", "version_info", "devices", "DeviceInfo", "parameters", "Parameter", "parameter_markdown",
    "field_range", "names", "NameSet",
    # rendering and images
    "render", "render_paper", "scan", "RenderReport", "AreaTone", "tone_chart", "ToneChartEntry", "write_demo_models",
    "cache_info", "clear_cache", "CacheInfo",
    "read_image", "write_image", "read_file", "write_file", "measure", "ImageMetrics", "anisotropy", "Anisotropy", "texture_figures",
    "TextureFigures", "ToneResult",
    # strokes as data
    "Stroke", "StrokeSet", "StrokeKind", "EdgeKind", "Tool", "DAB_DTYPE", "write_svg",
    # errors
    "Error", "UnknownError", "InvalidArgument", "InvalidHandle", "UnknownParameter", "WrongType", "OutOfRange",
    "InvalidOperation", "OutOfMemory", "NoDevice", "BuildFailed", "FileError", "FileNotFound", "DeviceFailure",
    "Cancelled",
]
