"""The binding against the built library: every exported plb function has a signature and a
Python caller; the dataclasses mirror the C structs; every public name is documented and typed."""
import dataclasses
import inspect
import os
import re
import shutil
import subprocess

import pytest

import plumbago
from plumbago import _lib, batch

PACKAGE = os.path.dirname(plumbago.__file__)


def loaded_library():
    """The libplumbago file this process mapped (whatever path the loader took)."""
    with open("/proc/self/maps") as f:
        for line in f:
            if "libplumbago" in line:
                return line.split()[-1]
    pytest.fail("libplumbago is not mapped into this process")


def exported():
    nm = shutil.which("nm")
    assert nm, "nm (binutils) is needed to list the library's symbols"
    out = subprocess.run([nm, "-D", "--defined-only", loaded_library()], check=True,
                         capture_output=True, text=True).stdout
    names = {line.split()[-1] for line in out.splitlines() if re.search(r" T plb\w+$", line)}
    assert len(names) > 50, out  # the listing really is the library's
    return names


def called_in_package():
    """plb* names the package's modules call (not counting the signature table)."""
    names = set()
    for root, _, files in os.walk(PACKAGE):
        for f in files:
            if f.endswith(".py") and f != "_lib.py":
                with open(os.path.join(root, f)) as src:
                    names |= set(re.findall(r"\b(?:_L|_lib\.lib)\.(plb[A-Z]\w*)\b", src.read()))
    return names


def test_every_exported_function_has_a_signature():
    assert sorted(exported() - set(_lib.SIGNATURES)) == [], "add these to _lib.SIGNATURES"
    assert sorted(set(_lib.SIGNATURES) - exported()) == [], "signatures of functions the library lacks"


def test_every_exported_function_is_called_by_the_package():
    assert sorted(exported() - called_in_package()) == [], "bind these in the public API"


def test_the_library_is_the_one_beside_the_package():
    if os.environ.get("PLUMBAGO_LIBRARY"):
        assert os.path.samefile(loaded_library(), os.environ["PLUMBAGO_LIBRARY"])
    else:  # an installed wheel: the package loads its own copy
        assert os.path.samefile(loaded_library(), os.path.join(PACKAGE, "libplumbago.so"))


def test_report_dataclass_has_every_struct_field():
    c_fields = [n for n, _ in _lib.RenderReport._fields_ if n != "size"]
    snake = [re.sub(r"(?<!^)(?=[A-Z])", "_", n).lower() for n in c_fields]
    py = [f.name for f in dataclasses.fields(plumbago.RenderReport) if f.name not in ("json_text", "strokes")]
    assert py == snake
    assert [f.name for f in dataclasses.fields(plumbago.AreaTone)] == [n for n, _ in _lib.AreaTone._fields_]
    metrics = [re.sub(r"(?<!^)(?=[A-Z])", "_", n).lower() for n, _ in _lib.ImageMetrics._fields_ if n != "size"]
    assert [f.name for f in dataclasses.fields(plumbago.ImageMetrics)] == metrics


def test_struct_sizes_match_the_library():
    # the library refuses a report or metrics struct whose size field is below its sizeof; a
    # smaller ctypes struct would fail every render and measure
    import ctypes
    # ... up, strokes, strokesUserPtr, paperMm, confineFiles (after 0.1.0; the int padded to 8):
    # plbDefaultRenderOptions writes all of it
    assert ctypes.sizeof(_lib.RenderOptions) == 8 + 4 + 4 + 8 + 8 + 8 + 8 + 8 + 8 + 8 + 8 + 4 + 4
    assert ctypes.sizeof(_lib.AreaTone) == 4 + 4 + 8 + 8 + 8
    assert ctypes.sizeof(_lib.Dab) == 8 * 4 + 4 + 4 + 4
    assert ctypes.sizeof(_lib.Stroke) == 8 + 8 + 6 * 4
    assert ctypes.sizeof(_lib.SaveOptions) == 8 + 3 * 4 + 6 * 4 + 4  # padded to size_t's alignment
    assert ctypes.sizeof(_lib.SvgOptions) == 8 + 8 + 8 + 8
    assert plumbago.DAB_DTYPE.itemsize == ctypes.sizeof(_lib.Dab)


def public_objects():
    for mod in (plumbago, batch):
        for name in mod.__all__:
            obj = getattr(mod, name)
            yield f"{mod.__name__}.{name}", obj
            if inspect.isclass(obj) and not issubclass(obj, BaseException):
                for attr in dir(obj):
                    if attr.startswith("_") and attr != "__len__":
                        continue
                    # members defined by the package, inherited ones (close, share) included
                    owner = next((k for k in obj.__mro__ if attr in vars(k)), None)
                    if owner is None or not owner.__module__.startswith("plumbago"):
                        continue
                    member = vars(owner)[attr]
                    if callable(member) or isinstance(member, (property, classmethod, staticmethod)):
                        yield f"{mod.__name__}.{name}.{attr}", member


def test_every_public_name_has_a_docstring():
    names = dict(public_objects())
    assert {"plumbago.Paper.close", "plumbago.Paper.share", "plumbago.Paper.intensity",
            "plumbago.batch.run", "plumbago.Device.__len__"} - set(names) == {"plumbago.Device.__len__"}
    missing = [n for n, o in names.items() if not (inspect.getdoc(o) or "").strip()]
    assert missing == []


def test_every_public_function_is_typed():
    untyped = []
    for name, obj in public_objects():
        fn = obj.fget if isinstance(obj, property) else obj
        if inspect.isfunction(fn):
            sig = inspect.signature(fn)
            params = [p for p in sig.parameters.values() if p.name not in ("self", "cls")]
            if any(p.annotation is inspect.Parameter.empty and p.kind not in (p.VAR_POSITIONAL,) for p in params) \
                    or (sig.return_annotation is inspect.Signature.empty and fn.__name__ != "__init__"):
                untyped.append(name)
    assert untyped == []
    assert os.path.exists(os.path.join(PACKAGE, "py.typed"))


def test_version_agrees():
    major, minor, patch = plumbago.version_info()
    assert plumbago.__version__ == plumbago.version() == f"{major}.{minor}.{patch}"


def test_name_sets_mirror_the_header_and_the_enums_the_tables():
    header = os.path.join(os.path.dirname(__file__), "..", "..", "include", "plumbago", "plumbago.h")
    if os.path.exists(header):  # the source tree (an installed wheel has no header beside it)
        with open(header) as f:
            body = re.search(r"typedef enum PlbNameSet[^{]*\{([^}]*)\}", f.read()).group(1)
        c = {m.group(1): int(m.group(2)) for m in re.finditer(r"PLB_NAMES_([A-Z_]+) = (\d+)", body)}
        assert c == {m.name: int(m) for m in plumbago.NameSet}
    for which in plumbago.NameSet:
        assert plumbago.names(which), which
    # the kinds are the library's tables, by value
    assert plumbago.names(plumbago.NameSet.TOOL)[plumbago.Tool.STUMP] == "stump"
    assert [k.name.lower() for k in plumbago.StrokeKind] == plumbago.names(plumbago.NameSet.STROKE_KIND)
    assert plumbago.StrokeKind.LINE == 0 and plumbago.StrokeKind.OUTLINE == 4
    assert [k.name.lower() for k in plumbago.EdgeKind] == plumbago.names(plumbago.NameSet.EDGE_KIND)
    assert "semi-rough" in plumbago.names(plumbago.NameSet.PAPER_PRESET)
