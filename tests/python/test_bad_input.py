"""Bad input from Python never crashes: a fixed-seed fuzz loop calls every
binding with random shapes, dtypes and values (NaN, infinities, empty,
non-contiguous and Fortran-ordered arrays, strings, None, huge numbers) and
accepts only a result or a TypeError, ValueError, KeyError or MemoryError.
Run in the sanitizer build too, with its runtime preloaded."""

import os

import numpy as np
import pytest

import swept

ALLOWED = (TypeError, ValueError, KeyError, MemoryError)
ROUNDS = 1500 if os.environ.get("SWEPT_PYTHON_SANITIZED") else 6000


def random_array(rng):
    kind = rng.integers(0, 12)
    ndim = int(rng.integers(0, 4))
    shape = tuple(int(rng.integers(0, 6)) for _ in range(ndim))
    if kind == 0:
        return None
    if kind == 1:
        return "text"
    if kind == 2:
        return [[1, 2], [3]]  # ragged
    if kind == 3:
        return float(rng.choice([np.nan, np.inf, -np.inf, 1e300, -0.0, 5e-324]))
    dtype = rng.choice([np.float64, np.float32, np.int32, np.int64, np.uint8, np.bool_, np.complex128, object, str])
    try:
        a = rng.uniform(-3, 3, shape).astype(dtype)
    except (TypeError, ValueError):
        a = np.zeros(shape, dtype=dtype)
    if kind == 5 and a.size and a.dtype.kind == "f":
        a.flat[int(rng.integers(0, a.size))] = rng.choice([np.nan, np.inf])
    if kind == 6 and a.ndim >= 1:
        a = a[::2]
    if kind == 7 and a.ndim >= 2:
        a = np.asfortranarray(a)
    if kind == 8:
        a = rng.uniform(-3, 3, (int(rng.integers(1, 9)), int(rng.choice([2, 3]))))
    if kind == 9:
        a = rng.uniform(-1e30, 1e30, (int(rng.integers(1, 9)), 3))
    return a


def points(rng):
    return rng.uniform(-3, 3, (int(rng.integers(1, 9)), int(rng.choice([2, 3]))))


def anything(rng):
    return random_array(rng) if rng.random() < 0.7 else points(rng)


def small_int(rng):
    return int(rng.choice([-1, 0, 1, 2, 3, 5, 16, 2**31 - 1, 2**40]))


CONSTRUCTORS = [
    lambda r: swept.BSpline(anything(r), degree=small_int(r), knots=anything(r) if r.random() < 0.5 else "clamped"),
    lambda r: swept.Nurbs(anything(r), anything(r), degree=small_int(r)),
    lambda r: swept.Bezier(anything(r), degree=small_int(r), steps=small_int(r)),
    lambda r: swept.CourseBezier(anything(r), steps=small_int(r)),
    lambda r: swept.CourseBSpline(anything(r), name=str(r.choice(["a", "", "b c", "x#", "."]))),
    lambda r: swept.Hermite(anything(r), anything(r)),
    lambda r: swept.CatmullRom(anything(r), param=str(r.choice(["uniform", "chordal", "x"])), closed=bool(r.random() < .5)),
    lambda r: swept.NaturalSpline(anything(r), closed=bool(r.random() < 0.5)),
    lambda r: swept.Circle(float(r.choice([1.0, 0.0, -2.0, np.nan, 1e300])), center=anything(r)),
    lambda r: swept.Conic(anything(r), float(r.choice([0.5, -1.0, 0.0, np.inf]))),
    lambda r: swept.Easing(*[float(v) for v in r.uniform(-1, 2, 4)]),
    lambda r: swept.Mesh(anything(r), anything(r), normals=anything(r) if r.random() < 0.3 else None),
    lambda r: swept.BezierPatches(anything(r), steps=small_int(r)),
    lambda r: swept.SplineSurface(anything(r), degree_u=small_int(r), degree_v=small_int(r)),
    lambda r: swept.Model.parse(str(r.choice(["", "bez2", "circ c 8 1\nsrev s 8 c", "srev s 8 q", "\x00\xff"]))),
]

GOOD = [
    lambda: swept.BSpline([[0, 0], [1, 2], [2, 2], [3, 0], [4, 1]]),
    lambda: swept.Nurbs([[0, 0, 0], [1, 2, 1], [2, 2, 0], [3, 0, 1]], [1, 2, 1, 0.5]),
    lambda: swept.Circle(1.0),
    lambda: swept.CatmullRom([[0, 0, 0], [1, 2, 1], [2, 0, 0]]),
]

METHODS = [
    lambda c, r: c.evaluate(anything(r), derivatives=small_int(r)),
    lambda c, r: c(anything(r)),
    lambda c, r: c.derivative(anything(r), order=small_int(r)),
    lambda c, r: c.curvature(anything(r), signed=bool(r.random() < 0.5)),
    lambda c, r: c.frames(anything(r) if r.random() < 0.7 else None, kind=str(r.choice(["rmf", "x", "mit"])),
                          up=anything(r) if r.random() < 0.3 else None),
    lambda c, r: c.nearest(anything(r)),
    lambda c, r: c.arc_length(float(r.uniform(-1, 5)), float(r.uniform(-1, 5)), tolerance=float(r.choice([1e-9, 0, -1]))),
    lambda c, r: c.parameter_at_length(anything(r)),
    lambda c, r: c.split(float(r.choice([0.0, 0.5, 1.0, 3.0, np.nan]))),
    lambda c, r: c.elevate(small_int(r)),
    lambda c, r: c.flatten(float(r.choice([1e-3, 0.0, -1.0, np.nan, 1e-300]))),
    lambda c, r: c.sample(steps=small_int(r) if small_int(r) >= 0 else None),
    lambda c, r: swept.Revolution(c, steps=small_int(r), angle=float(r.uniform(-400, 400))).build(),
    lambda c, r: swept.Sweep(swept.Circle(0.1), c, twist=float(r.uniform(-1e3, 1e3)), scale=anything(r)),
    lambda c, r: swept.Loft([c, c] if r.random() < 0.5 else [c], degree=small_int(r)),
    lambda c, r: swept.Extrusion(c, float(r.choice([1.0, 0.0, -1.0, np.nan])), bevel=float(r.uniform(-1, 2))),
    lambda c, r: swept.write_meshes(anything(r), "/nonexistent/folder/x.obj"),
]


def test_fuzz_never_crashes():
    rng = np.random.default_rng(20261224)
    outcomes = {"ok": 0, "refused": 0}
    for _ in range(ROUNDS):
        try:
            if rng.random() < 0.5:
                CONSTRUCTORS[int(rng.integers(0, len(CONSTRUCTORS)))](rng)
            else:
                c = GOOD[int(rng.integers(0, len(GOOD)))]()
                METHODS[int(rng.integers(0, len(METHODS)))](c, rng)
            outcomes["ok"] += 1
        except ALLOWED:
            outcomes["refused"] += 1
        except OSError:
            outcomes["refused"] += 1  # the write into a folder that does not exist
    assert outcomes["ok"] > ROUNDS // 20 and outcomes["refused"] > ROUNDS // 4


@pytest.mark.parametrize("value,error", [
    (np.array([[0, 0], [1, np.nan], [2, 0], [3, 1]]), ValueError),
    (np.zeros((0, 2)), ValueError),
    (np.zeros((4, 4)), ValueError),
    (np.zeros(4), ValueError),
    (np.array([["a", "b"]] * 4), TypeError),
    (np.ones((4, 2), dtype=np.complex128), TypeError),
    (np.ones((4, 2), dtype=bool), TypeError),
    (None, TypeError),
    ("points", TypeError),
])
def test_bad_points_are_named(value, error):
    with pytest.raises(error, match="points"):
        swept.BSpline(value)


def test_parameters_outside_the_domain_name_the_index():
    c = swept.BSpline([[0, 0], [1, 2], [2, 2], [3, 0]])
    with pytest.raises(ValueError, match=r"t\[2\] = 1.5 is outside the curve's domain \[0, 1\]"):
        c.evaluate([0.0, 0.5, 1.5])
    with pytest.raises(ValueError, match="NaN"):
        c.evaluate([0.0, np.nan])
    with pytest.raises(ValueError, match="3 coordinates; the curve has 2"):
        c.nearest([1, 2, 3])


def test_a_closed_file_is_refused(tmp_path):
    f = open(tmp_path / "model.swp", "w")
    f.close()
    with pytest.raises((TypeError, ValueError)):
        swept.Model.parse(f)
    with pytest.raises((TypeError, ValueError)):
        swept.Model.load(f)
