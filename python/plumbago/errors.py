"""The exceptions: one class per PlbError code, all under plumbago.Error.

Each also derives from the built-in exception a Python caller would catch for the same failure
(ValueError for a bad argument, MemoryError, OSError and FileNotFoundError for files), so
``except ValueError`` and ``except plumbago.Error`` both work.
"""

from __future__ import annotations

import ctypes
import errno
import os
import threading
from typing import NoReturn, Optional

from . import _lib


class Error(Exception):
    """A failed Plumbago call. ``code`` is the PlbError value, ``message`` the library's text."""

    code: int = 0

    def __init__(self, message: str, code: Optional[int] = None):
        super().__init__(message)
        self.message = message
        if code is not None:
            self.code = code

    def __str__(self) -> str:
        return f"{self.message} (plumbago error {self.code}: {type(self).__name__})"


class UnknownError(Error):
    """PLB_ERROR_UNKNOWN: an unexpected internal failure."""

    code = 1


class InvalidArgument(Error, ValueError):
    """PLB_ERROR_INVALID_ARGUMENT: a bad string, a wrong count, a missing value."""

    code = 2


class InvalidHandle(Error, ValueError):
    """PLB_ERROR_INVALID_HANDLE: the object was closed (released) or is of the wrong type."""

    code = 3


class UnknownParameter(Error, LookupError):
    """PLB_ERROR_UNKNOWN_PARAMETER: no parameter of that name on that object."""

    code = 4


class WrongType(Error, TypeError):
    """PLB_ERROR_WRONG_TYPE: the parameter exists with another type."""

    code = 5


class OutOfRange(Error, ValueError):
    """PLB_ERROR_OUT_OF_RANGE: a number outside its range, NaN or infinite."""

    code = 6


class InvalidOperation(Error):
    """PLB_ERROR_INVALID_OPERATION: not committed, objects of different devices, ..."""

    code = 7


class OutOfMemory(Error, MemoryError):
    """PLB_ERROR_OUT_OF_MEMORY: host or device memory exhausted or too small."""

    code = 8


class NoDevice(Error):
    """PLB_ERROR_NO_DEVICE: no OpenCL platform, or no device matches the config string."""

    code = 9


class BuildFailed(Error):
    """PLB_ERROR_BUILD_FAILED: an OpenCL program failed to build (the message has the log)."""

    code = 10


class FileError(Error, OSError):
    """PLB_ERROR_IO: a file could not be read or written (an OSError; ``filename`` is set
    where the call had one path)."""

    code = 11

    def __init__(self, message: str, code: Optional[int] = None, filename: Optional[str] = None):
        Error.__init__(self, message, code)
        self.filename = filename
        self.strerror = message


class FileNotFound(FileError, FileNotFoundError):
    """PLB_ERROR_IO for a file to read that does not exist (also a FileNotFoundError)."""

    def __init__(self, message: str, code: Optional[int] = None, filename: Optional[str] = None):
        super().__init__(message, code, filename)
        self.errno = errno.ENOENT


class DeviceFailure(Error):
    """PLB_ERROR_DEVICE_FAILURE: the OpenCL runtime reported an error."""

    code = 12


class Cancelled(Error):
    """PLB_ERROR_CANCELLED: a progress callback returned False."""

    code = 13


CLASSES: dict[int, type[Error]] = {c.code: c for c in (
    UnknownError, InvalidArgument, InvalidHandle, UnknownParameter, WrongType, OutOfRange,
    InvalidOperation, OutOfMemory, NoDevice, BuildFailed, FileError, DeviceFailure, Cancelled)}


def error_class(code: int) -> type[Error]:
    """The exception class of a PlbError code (Error itself for a code this version lacks)."""
    return CLASSES.get(code, Error)


def make_error(code: int, message: str, path: Optional[str] = None, reading: bool = False) -> Error:
    """The exception for a code and message; an I/O error reading ``path`` that does not
    exist is a FileNotFound."""
    cls = error_class(code)
    if cls is FileError:
        if reading and path is not None and not os.path.exists(path):
            return FileNotFound(message, code, path)
        return FileError(message, code, path)
    return cls(message, code)


# ---- exceptions raised by Python callbacks (progress, error functions) ---------------------
# A ctypes callback cannot raise through C: the exception is kept here, the callback cancels
# (progress) or returns, and the Python call that made the C call re-raises it.
_pending = threading.local()


def keep(exc: BaseException) -> None:
    """Keeps an exception raised in a callback for the calling thread (the first one wins)."""
    if getattr(_pending, "exc", None) is None:
        _pending.exc = exc


def take() -> Optional[BaseException]:
    """Returns and clears this thread's kept callback exception."""
    exc = getattr(_pending, "exc", None)
    _pending.exc = None
    return exc


def raise_pending() -> None:
    """Re-raises a callback's exception kept on this thread, if any."""
    exc = take()
    if exc is not None:
        raise exc


def fail(device: Optional[int], path: Optional[str] = None, reading: bool = False) -> NoReturn:
    """Raises the error the last failed call recorded on this thread for ``device`` (a handle,
    or None for device-less calls); a callback's exception takes precedence, with the library's
    error as its context."""
    msg = ctypes.c_char_p()
    code = _lib.lib.plbGetDeviceError(device, ctypes.byref(msg))
    if code == 0 and device:
        # errors of calls given a bad handle have no device to go to
        code = _lib.lib.plbGetDeviceError(None, ctypes.byref(msg))
    text = (msg.value or b"").decode(errors="replace")
    pending = take()
    if code == 0:
        if pending is not None:
            raise pending
        raise UnknownError("the call failed without recording an error", 1)
    err = make_error(code, text, path, reading)
    if pending is not None:
        raise pending from err
    raise err


def check(code: int, device: Optional[int], path: Optional[str] = None, reading: bool = False) -> None:
    """Raises for a nonzero PlbError (see fail), and re-raises a kept callback exception."""
    if code != 0:
        fail(device, path, reading)
    raise_pending()
