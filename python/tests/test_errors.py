"""Errors: each C error code raises its own class under plumbago.Error with the code; I/O errors
are OSErrors; exceptions raised in callbacks reach the caller."""
import builtins
import os

import numpy as np
import pytest

import plumbago
from plumbago import errors

BOX = ("v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
       "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 4 8 7 3\nf 1 5 8 4\nf 2 3 7 6\n")


@pytest.fixture
def box(tmp_path):
    p = tmp_path / "box.obj"
    p.write_text(BOX)
    return str(p)


def raises(cls, code, *also):
    """pytest.raises for cls that also checks the code, the message and the built-in bases."""
    class Check:
        def __enter__(self):
            self.ctx = pytest.raises(cls)
            self.info = self.ctx.__enter__()
            return self.info

        def __exit__(self, *exc):
            handled = self.ctx.__exit__(*exc)
            e = self.info.value
            assert type(e) is cls and e.code == code and e.message, (type(e), e.code, e.message)
            assert isinstance(e, plumbago.Error) and f"plumbago error {code}" in str(e)
            for base in also:
                assert isinstance(e, base)
            return handled
    return Check()


def test_invalid_argument(tmp_path, cl):
    with raises(plumbago.InvalidArgument, 2, ValueError):
        plumbago.write_image(tmp_path / "x.bmpx", np.ones((4, 4)))  # the library's check
    with raises(plumbago.InvalidArgument, 2, ValueError):
        plumbago.Paper(cl, 8, 8).apply(plumbago.Pencil(cl), np.zeros((3, 2)))  # the binding's


def test_invalid_handle(cl):
    pencil = plumbago.Pencil(cl)
    pencil.close()
    with raises(plumbago.InvalidHandle, 3, ValueError):
        pencil.get("c")
    with raises(plumbago.InvalidHandle, 3):
        plumbago.Paper(cl, 8, 8).apply(pencil, [[1, 1, 0.5, 0, 0]])


def test_unknown_parameter_and_wrong_type(cl):
    with raises(plumbago.UnknownParameter, 4, LookupError):
        plumbago.Paper(cl, 8, 8, no_such_parameter=1.0)
    with raises(plumbago.WrongType, 5, TypeError):
        plumbago.Pencil(cl, grade=2.0)
    with raises(plumbago.WrongType, 5, TypeError):
        plumbago.Paper(cl, 8, 8, seed=1.5)  # an integer parameter
    with raises(plumbago.WrongType, 5):
        plumbago.field_range("pencil", "grade")


def test_out_of_range(cl):
    with raises(plumbago.OutOfRange, 6, ValueError):
        plumbago.Pencil(cl, grade="11B")
    with raises(plumbago.OutOfRange, 6):
        plumbago.Paper(cl, 8, 8).apply(plumbago.Pencil(cl), [[1, np.nan, 0.5, 0, 0]])


def test_invalid_operation(ref, cl):
    with raises(plumbago.InvalidOperation, 7):
        plumbago.Batch(ref).add_dab(plumbago.Pencil(cl), 1, 1, 0.5)  # another device's pencil


def test_out_of_memory(ref):
    with raises(plumbago.OutOfMemory, 8, MemoryError):
        plumbago.Paper(ref, 1 << 20, 1 << 20)


def test_no_device():
    with raises(plumbago.NoDevice, 9):
        plumbago.Device("no-device-is-called-this")


def test_file_errors(tmp_path, cl):
    missing = str(tmp_path / "missing.obj")
    with raises(plumbago.FileNotFound, 11, FileNotFoundError, OSError, plumbago.FileError):
        plumbago.render(missing, device=cl)
    with pytest.raises(FileNotFoundError) as e:
        plumbago.read_image(tmp_path / "missing.png")
    assert e.value.filename == str(tmp_path / "missing.png") and e.value.errno == 2
    (tmp_path / "bad.png").write_bytes(b"not an image")
    with raises(plumbago.FileError, 11, OSError):  # exists, unreadable as an image
        plumbago.read_image(tmp_path / "bad.png")
    with raises(plumbago.FileError, 11, OSError):
        plumbago.Paper(cl, 8, 8).save(tmp_path / "no" / "folder" / "x.png")


def test_every_code_has_its_class():
    # BuildFailed, DeviceFailure and UnknownError cannot be provoked through the API on a
    # working PoCL; their mapping is checked here, the others' above by real failures
    want = {1: plumbago.UnknownError, 2: plumbago.InvalidArgument, 3: plumbago.InvalidHandle,
            4: plumbago.UnknownParameter, 5: plumbago.WrongType, 6: plumbago.OutOfRange,
            7: plumbago.InvalidOperation, 8: plumbago.OutOfMemory, 9: plumbago.NoDevice,
            10: plumbago.BuildFailed, 11: plumbago.FileError, 12: plumbago.DeviceFailure,
            13: plumbago.Cancelled}
    for code, cls in want.items():
        e = errors.make_error(code, "message")
        assert type(e) is cls and e.code == code and cls.code == code and isinstance(e, plumbago.Error)
    assert type(errors.make_error(99, "from a newer library")) is plumbago.Error
    assert type(errors.make_error(11, "m", "/no/such/file", reading=True)) is plumbago.FileNotFound
    assert type(errors.make_error(11, "m", "/no/such/file", reading=False)) is plumbago.FileError


def test_cancel_and_progress(box, cl):
    seen = []
    img, report = plumbago.render(box, device=cl, size=80, paper_mm=16, progress=lambda stage, f: seen.append((stage, f)))
    assert seen and all(isinstance(s, str) for s, _ in seen)
    fractions = [f for _, f in seen]
    assert fractions == sorted(fractions) and fractions[-1] == 1.0
    with raises(plumbago.Cancelled, 13):
        plumbago.render(box, device=cl, size=80, paper_mm=16, progress=lambda stage, f: f < 0.2)


class Stop(Exception):
    pass


def test_progress_exception_reaches_the_caller(box, cl):
    calls = []

    def progress(stage, f):
        calls.append(f)
        if f > 0.3:
            raise Stop(f"stopped at {f:.2f}")

    with pytest.raises(Stop) as e:
        plumbago.render(box, device=cl, size=80, paper_mm=16, progress=progress)
    assert "stopped at" in str(e.value)
    assert isinstance(e.value.__cause__, plumbago.Cancelled)  # how the render ended
    assert calls[-1] > 0.3 and calls[-1] < 1.0  # the render stopped there
    # nothing is left over for the next call
    img, _ = plumbago.render(box, device=cl, size=80, paper_mm=16, progress=lambda s, f: None)
    assert img.shape[1] == 80 or img.shape[0] == 80
    with pytest.raises(KeyboardInterrupt):  # Ctrl-C in a progress callback stops the render too
        plumbago.render(box, device=cl, size=80, paper_mm=16, progress=lambda s, f: (_ for _ in ()).throw(KeyboardInterrupt()))


def test_error_function_sees_errors_and_its_exceptions_propagate():
    dev = plumbago.Device("reference")
    seen = []
    dev.on_error(lambda code, message: seen.append((code, message)))
    with raises(plumbago.OutOfRange, 6):
        plumbago.Pencil(dev, grade="11B")
    assert seen and seen[-1][0] == 6 and "11B" in seen[-1][1]

    def boom(code, message):
        raise Stop(f"error function saw {code}")
    dev.on_error(boom)
    with pytest.raises(Stop, match="saw 4") as e:
        plumbago.Paper(dev, 8, 8, no_such=1)
    assert isinstance(e.value.__cause__, plumbago.UnknownParameter)
    dev.on_error(None)
    with raises(plumbago.UnknownParameter, 4):  # removed: the plain error again
        plumbago.Paper(dev, 8, 8, no_such=1)
    plumbago.Paper(dev, 8, 8)  # and no stale exception afterwards


def test_builtin_names_are_not_shadowed():
    assert not hasattr(plumbago, "IOError") and builtins.IOError is OSError
    assert os.path.basename(plumbago.__file__) == "__init__.py"
