"""Shared fixtures. The tests import the plumbago on sys.path: the installed package (.ci/python,
in a fresh venv), or python/ of the source tree with $PLUMBAGO_LIBRARY set (the ctest test)."""
import os

import pytest

import plumbago

# The project's example scenes: beside the tests in a source tree.
SCENES = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", "examples", "scenes"))
DEVICES = ["reference", "opencl"]


@pytest.fixture(scope="session")
def scenes():
    if not os.path.isdir(SCENES):
        pytest.skip("examples/scenes is not beside the tests")
    return SCENES


@pytest.fixture(scope="session")
def cl():
    """The OpenCL device (PoCL on CI), opened once."""
    return plumbago.Device("opencl")


@pytest.fixture(scope="session")
def ref():
    """The host reference device."""
    return plumbago.Device("reference")


def require_dask():
    """Imports distributed, or skips, unless $PLUMBAGO_REQUIRE_DASK says the run must have it
    (.ci/python sets it: there a missing dask is a failure, not a skip)."""
    if os.environ.get("PLUMBAGO_REQUIRE_DASK"):
        import distributed  # noqa: F401 - fails the test if missing
        return distributed
    return pytest.importorskip("distributed")
