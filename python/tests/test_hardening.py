"""What crosses into C is checked before the call (integers in the C type's range, finite
numbers, strings without NUL), and files are read and written the library's one careful way."""
import os
import stat

import numpy as np
import pytest

import plumbago
from plumbago import _lib


def test_integers_outside_the_c_type_raise_before_the_call(ref):
    # before: ctypes wrapped 2**32 + 8 to 8 and made an 8-cell paper
    with pytest.raises(plumbago.OutOfRange, match="outside"):
        plumbago.Paper(ref, 2**32 + 8, 8)
    with pytest.raises(ValueError):
        plumbago.Paper(ref, -2**40, 8)
    with pytest.raises(plumbago.WrongType):
        plumbago.Paper(ref, 8.5, 8)
    with pytest.raises(TypeError):
        plumbago.Paper(ref, None, 8)
    with plumbago.Paper(ref, 8.0, np.int64(8)) as p:  # integral values of other types are integers
        assert p.intensity().shape == (8, 8)
    # a struct field: the seed of a render (before: 2**32 + 1 wrapped silently)
    with pytest.raises(plumbago.OutOfRange, match="seed"):
        plumbago.render({"model": "nothing.obj"}, seed=2**70)


def test_non_finite_numbers_raise_before_the_call(ref):
    p = plumbago.Pencil(ref)
    for bad in (float("nan"), float("inf"), -float("inf"), np.float32("nan")):
        with pytest.raises(plumbago.OutOfRange, match="finite"):
            _lib.lib.plbSetPencilFloat(p.handle, b"c", bad)
    with pytest.raises(plumbago.WrongType):
        _lib.lib.plbSetPencilFloat(p.handle, b"c", None)
    with pytest.raises(ValueError):
        p.set(point_size=float("nan"))
    assert p.get("point_size") == pytest.approx(1.0)  # nothing was set


def test_nul_inside_a_string_raises(ref, tmp_path):
    # before: the C side saw "2B" and the rest was silently dropped
    with pytest.raises(plumbago.InvalidArgument, match="NUL"):
        plumbago.Pencil(ref, grade="2B\0HB")
    with pytest.raises(ValueError, match="NUL"):
        plumbago.read_image(str(tmp_path / "a.png") + "\0.txt")


def test_readers_refuse_what_is_not_a_regular_file(tmp_path):
    fifo = tmp_path / "pipe.json"
    os.mkfifo(fifo)
    for path in (str(fifo), "/dev/zero", str(tmp_path), "/proc/self/status"):
        with pytest.raises(plumbago.FileError, match="not a regular file"):
            plumbago.read_file(path)
    with pytest.raises(plumbago.FileError, match="not a regular file"):
        plumbago.read_image(str(fifo))
    big = tmp_path / "big.bin"
    big.write_bytes(b"x" * 5000)
    with pytest.raises(plumbago.OutOfRange, match="5000 bytes"):
        plumbago.read_file(big, 4096)
    assert plumbago.read_file(big) == b"x" * 5000


def test_write_file_keeps_the_mode_and_leaves_nothing_behind(tmp_path):
    target = tmp_path / "index.json"
    plumbago.write_file(target, "{}\n")
    os.chmod(target, 0o600)
    plumbago.write_file(target, b'{"a": 1}\n')
    assert target.read_bytes() == b'{"a": 1}\n'
    assert stat.S_IMODE(os.stat(target).st_mode) == 0o600
    assert sorted(os.listdir(tmp_path)) == ["index.json"]
    fifo = tmp_path / "pipe.png"
    os.mkfifo(fifo)
    with pytest.raises(plumbago.FileError, match="not a regular file"):
        plumbago.write_file(fifo, b"x")
    with pytest.raises(plumbago.FileError, match="not a regular file"):
        plumbago.write_image(fifo, np.zeros((2, 2)))


def test_confined_scene_files_stay_in_the_base_folder(tmp_path, ref):
    base = tmp_path / "site"
    base.mkdir()
    plumbago.write_demo_models(str(base))
    outside = tmp_path / "secret.obj"
    outside.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    (base / "link.obj").symlink_to(outside)
    ok = {"model": "cube.obj", "paper": {"size_mm": 20}, "steps": [{"outline": {"method": "uniform"}}]}
    image, _ = plumbago.render(ok, device=ref, base_dir=str(base), confine_files=True)
    assert image.shape[0] > 0
    for model in (str(outside), "../secret.obj", "link.obj", "missing.obj", "/dev/zero"):
        scene = dict(ok, model=model)
        with pytest.raises(plumbago.FileError) as e:
            plumbago.render(scene, device=ref, base_dir=str(base), confine_files=True)
        assert "cannot read the model" in e.value.message and "secret" not in e.value.message
        assert str(tmp_path) not in e.value.message
    # without the option, files are read as given (the default for the command line)
    image, _ = plumbago.render(dict(ok, model=str(outside)), device=ref, base_dir=str(base))
    assert image.shape[0] > 0
    with pytest.raises(plumbago.FileError, match="cannot read the paper's height image"):
        plumbago.render(dict(ok, paper={"size_mm": 20, "texture": "image", "height_image": "/etc/hostname"}),
                        device=ref, base_dir=str(base), confine_files=True)
