"""Every curve binding against the C++ library on the same inputs: the
curve made from NumPy arrays by its kind's class, the same curve written by
hand in a model, and the library's own answers for that model
(curve_reference) agree to the last bit."""

import numpy as np
import pytest

import swept
from conftest import reference

# (name, the curve written in SWP, the same curve from Python)
CASES = [
    ("bez2", "bez2 c 6 7 [0 0] [1 2] [2 2] [3 0] [4 -2] [5 -1] [6 1]",
     lambda: swept.CourseBezier([[0, 0], [1, 2], [2, 2], [3, 0], [4, -2], [5, -1], [6, 1]], steps=6, name="c")),
    ("bez3", "bez3 c 5 4 [0 0 0] [1 2 1] [2 2 -1] [3 0 2]",
     lambda: swept.CourseBezier([[0, 0, 0], [1, 2, 1], [2, 2, -1], [3, 0, 2]], steps=5, name="c")),
    ("bsp2", "bsp2 c 4 6 [0 0] [1 2] [2 2] [3 0] [4 -2] [5 -1]",
     lambda: swept.CourseBSpline(np.array([[0, 0], [1, 2], [2, 2], [3, 0], [4, -2], [5, -1]], dtype=np.int32),
                                 steps=4, name="c")),
    ("bsp3", "bsp3 c 4 5 [0 0 0] [1 2 1] [2 2 -1] [3 0 2] [1 1 1]",
     lambda: swept.CourseBSpline([[0, 0, 0], [1, 2, 1], [2, 2, -1], [3, 0, 2], [1, 1, 1]], steps=4, name="c")),
    ("circ", "circ c 12 1.5 center=0.5,-1",
     lambda: swept.Circle(1.5, center=(0.5, -1), steps=12, name="c")),
    ("bezier2", "bezier2 c 8 2 5 [0 0] [1 2] [2 0] [3 -2] [4 0]",
     lambda: swept.Bezier([[0, 0], [1, 2], [2, 0], [3, -2], [4, 0]], degree=2, steps=8, name="c")),
    ("bezier3", "bezier3 c 8 5 6 [0 0 0] [1 2 0] [2 0 1] [3 -2 1] [4 0 2] [5 1 0]",
     lambda: swept.Bezier([[0, 0, 0], [1, 2, 0], [2, 0, 1], [3, -2, 1], [4, 0, 2], [5, 1, 0]], degree=5, steps=8,
                          name="c")),
    ("bspline2", "bspline2 c 6 3 6 [0 0] [1 2] [2 2] [3 0] [4 -2] [5 -1]",
     lambda: swept.BSpline([[0, 0], [1, 2], [2, 2], [3, 0], [4, -2], [5, -1]], steps=6, name="c")),
    ("bspline3 uniform", "bspline3 c 6 2 5 [0 0 0] [1 2 1] [2 2 -1] [3 0 2] [1 1 1] knots=uniform",
     lambda: swept.BSpline([[0, 0, 0], [1, 2, 1], [2, 2, -1], [3, 0, 2], [1, 1, 1]], degree=2, knots="uniform",
                           steps=6, name="c")),
    ("bspline2 list", "bspline2 c 5 3 5 [0 0] [1 2] [2 2] [3 0] [4 -2] knots=0,0,0,0,0.3,1,1,1,1",
     lambda: swept.BSpline([[0, 0], [1, 2], [2, 2], [3, 0], [4, -2]], knots=[0, 0, 0, 0, 0.3, 1, 1, 1, 1], steps=5,
                           name="c")),
    ("bspline2 closed", "bspline2 c 5 3 5 [0 0] [1 2] [2 2] [3 0] [4 -2] knots=closed",
     lambda: swept.BSpline([[0, 0], [1, 2], [2, 2], [3, 0], [4, -2]], knots="closed", steps=5, name="c")),
    ("nurbs2", "nurbs2 c 6 2 5 [0 0] [1 2] [2 2] [3 0] [4 -2] weights=1,2,0.5,1,3",
     lambda: swept.Nurbs([[0, 0], [1, 2], [2, 2], [3, 0], [4, -2]], [1, 2, 0.5, 1, 3], degree=2, steps=6, name="c")),
    ("nurbs3", "nurbs3 c 6 3 4 [0 0 0] [1 2 1] [2 2 -1] [3 0 2] weights=1,0.7,1.3,1",
     lambda: swept.Nurbs([[0, 0, 0], [1, 2, 1], [2, 2, -1], [3, 0, 2]], [1, 0.7, 1.3, 1], steps=6, name="c")),
    ("hermite2", "hermite2 c 6 6 [0 0] [1 0] [1 1] [0 2] [2 0] [1 -1]",
     lambda: swept.Hermite([[0, 0], [1, 1], [2, 0]], [[1, 0], [0, 2], [1, -1]], steps=6, name="c")),
    ("catmull2", "catmull2 c 6 4 [0 0] [1 2] [3 2] [4 0] param=chordal",
     lambda: swept.CatmullRom([[0, 0], [1, 2], [3, 2], [4, 0]], param="chordal", steps=6, name="c")),
    ("catmull3 closed", "catmull3 c 6 4 [0 0 0] [1 2 1] [3 2 0] [4 0 -1] closed=yes",
     lambda: swept.CatmullRom([[0, 0, 0], [1, 2, 1], [3, 2, 0], [4, 0, -1]], closed=True, steps=6, name="c")),
    ("interp2", "interp2 c 6 4 [0 0] [1 2] [3 2] [4 0]",
     lambda: swept.NaturalSpline([[0, 0], [1, 2], [3, 2], [4, 0]], steps=6, name="c")),
    ("interp3 closed", "interp3 c 6 4 [0 0 0] [1 2 1] [3 2 0] [4 0 -1] closed=yes",
     lambda: swept.NaturalSpline([[0, 0, 0], [1, 2, 1], [3, 2, 0], [4, 0, -1]], closed=True, steps=6, name="c")),
    ("conic2", "conic2 c 10 [0 0] [1 1] [2 0] w=0.5",
     lambda: swept.Conic([[0, 0], [1, 1], [2, 0]], 0.5, steps=10, name="c")),
]


def parameters(domain, count=23):
    lo, hi = domain
    return np.concatenate([[lo, hi], np.linspace(lo, hi, count)[1:-1], [lo + (hi - lo) / 3]])


@pytest.mark.parametrize("label,text,make", CASES, ids=[c[0] for c in CASES])
def test_curve_matches_cxx(tmp_path, label, text, make):
    made = make()
    parsed = swept.Model.parse(text + "\n")["c"]
    assert type(made) is type(parsed)
    assert made.kind == parsed.kind and made.dims == parsed.dims
    assert made.to_swp() == parsed.to_swp()

    model = tmp_path / "curve.swp"
    model.write_text(text + "\n")
    t = parameters(made.domain)
    cxx = reference(model, "c", t)
    assert tuple(cxx["domain"][0]) == made.domain
    d = made.dims

    e = made.evaluate(t, derivatives=2)
    expected = np.array(cxx["eval"])
    assert e.shape == (3, len(t), d)
    np.testing.assert_array_equal(e[0], expected[:, 1:1 + d])
    np.testing.assert_array_equal(e[1], expected[:, 4:4 + d])
    np.testing.assert_array_equal(e[2], expected[:, 7:7 + d])
    np.testing.assert_array_equal(made(t), e[0])
    np.testing.assert_array_equal(parsed(t), e[0])
    np.testing.assert_array_equal(made.derivative(t), e[1])
    np.testing.assert_array_equal(made.derivative(t, order=2), e[2])
    np.testing.assert_array_equal(made.curvature(t), expected[:, 10])

    assert made.arc_length() == cxx["length"][0][0]
    lo, hi = made.bounding_box()
    box = cxx["box"][0]
    np.testing.assert_array_equal(lo, box[:d])
    np.testing.assert_array_equal(hi, box[3:3 + d])
    assert [(j.parameter, j.level) for j in made.continuity()] == cxx.get("joint", [])

    u, points = made.sample()
    samples = np.array(cxx["sample"])
    np.testing.assert_array_equal(u, samples[:, 0])
    np.testing.assert_array_equal(points, samples[:, 1:1 + d])
    u, points = made.flatten(1e-3)
    flat = np.array(cxx["flat"])
    np.testing.assert_array_equal(u, flat[:, 0])
    np.testing.assert_array_equal(points, flat[:, 1:1 + d])

    for q in cxx["nearest"]:
        tq, point, distance = made.nearest(q[:d])
        assert tq == q[3]
        assert distance == pytest.approx(q[4], rel=1e-15, abs=1e-15)
        np.testing.assert_array_equal(point, made(tq))


def test_scalar_and_shaped_parameters():
    c = swept.BSpline([[0, 0, 0], [1, 2, 1], [2, 2, -1], [3, 0, 2], [1, 1, 1]])
    assert c.evaluate(0.5).shape == (3,)
    assert c.evaluate(np.float32(0.5)).shape == (3,)
    grid = np.linspace(0, 2, 12).reshape(3, 4)
    out = c.evaluate(grid, derivatives=1)
    assert out.shape == (2, 3, 4, 3)
    np.testing.assert_array_equal(out[0].reshape(-1, 3), c.evaluate(grid.ravel()))
    # Non-contiguous parameters are read as a copy, with the same result.
    strided = np.linspace(0, 2, 40)[::3]
    assert not strided.flags.c_contiguous
    np.testing.assert_array_equal(c.evaluate(strided), c.evaluate(np.ascontiguousarray(strided)))


def test_evaluate_into_an_array_of_the_callers():
    c = swept.BSpline([[0, 0, 0], [1, 2, 1], [2, 2, -1], [3, 0, 2], [1, 1, 1]])
    t = np.linspace(0, 2, 9)
    out = np.empty((3, 9, 3))
    assert c.evaluate(t, derivatives=2, out=out) is out
    np.testing.assert_array_equal(out, c.evaluate(t, derivatives=2))
    with pytest.raises(TypeError):
        c.evaluate(t, out=np.empty((9, 3), dtype=np.float32))
    with pytest.raises(ValueError, match="shape"):
        c.evaluate(t, out=np.empty((9, 2)))
    with pytest.raises(ValueError, match="C-contiguous"):
        c.evaluate(t, out=np.empty((9, 6))[:, ::2])
    with pytest.raises(ValueError, match="writable"):
        frozen = np.empty((9, 3))
        frozen.flags.writeable = False
        c.evaluate(t, out=frozen)
    both = np.zeros(36)
    with pytest.raises(ValueError, match="share memory"):
        c.evaluate(both[:9], out=both[:27].reshape(9, 3))
