"""What the Python tests share: where the command line, the C++ reference
program and the data are (set by ctest; defaults for a run by hand from the
repository with PYTHONPATH=build/python)."""

import os
import pathlib
import subprocess

import numpy as np
import pytest

HERE = pathlib.Path(__file__).resolve().parent
SOURCE = pathlib.Path(os.environ.get("SWEPT_SOURCE_DIR", HERE.parent.parent))
BUILD = SOURCE / "build"
CLI = os.environ.get("SWEPT_CLI", str(BUILD / "swept"))
REFERENCE = os.environ.get("SWEPT_CURVE_REFERENCE", str(BUILD / "tests" / "curve_reference"))
DATA = pathlib.Path(os.environ.get("SWEPT_DEFAULT_DATA_DIR", SOURCE.parent / "shared" / "data"))
# Newell's teapot: the shared data's, else the copy in examples/ (the same file).
TEAPOT = DATA / "teapot.bpt" if (DATA / "teapot.bpt").exists() else SOURCE / "examples" / "teapot.bpt"


def run_cli(*args, check=True):
    """Runs the swept program; its standard output and error as text."""
    r = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"swept {' '.join(map(str, args))} failed ({r.returncode}): {r.stderr}")
    return r


def reference(model_path, name, params=()):
    """The C++ library's answers for curve `name` of a model file
    (tests/python/curve_reference.cpp), parsed into a dict of lists."""
    r = subprocess.run([REFERENCE, str(model_path), name, *[repr(float(t)) for t in params]],
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise AssertionError(f"curve_reference failed: {r.stderr}")
    out = {}
    for line in r.stdout.splitlines():
        tag, *rest = line.split()
        if tag == "joint":
            out.setdefault(tag, []).append((float(rest[0]), rest[1]))
        else:
            out.setdefault(tag, []).append([float(v) for v in rest])
    return out


@pytest.fixture
def rng():
    return np.random.default_rng(6837)
