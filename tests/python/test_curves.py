"""Curve bindings checked by mathematics: an independent de Boor in NumPy,
derivatives against finite differences, closed forms (the circle), and the
identities of split, degree elevation, arc length and its inverse, nearest
points, frames and flattening; random inputs from a fixed seed."""

import math

import numpy as np
import pytest

import swept


def de_boor(points, knots, degree, u):
    """C(u) by de Boor's algorithm (The NURBS Book A2.1 and A3.1), for one u."""
    n = len(points) - 1
    k = degree
    while k < n and knots[k + 1] <= u:
        k += 1
    d = [np.array(points[j + k - degree], dtype=float) for j in range(degree + 1)]
    for r in range(1, degree + 1):
        for j in range(degree, r - 1, -1):
            i = j + k - degree
            alpha = (u - knots[i]) / (knots[i + degree + 1 - r] - knots[i])
            d[j] = (1 - alpha) * d[j - 1] + alpha * d[j]
    return d[degree]


def random_bspline(rng, dims):
    degree = int(rng.integers(1, 6))
    count = degree + 1 + int(rng.integers(0, 8))
    points = rng.uniform(-3, 3, (count, dims))
    inner = np.sort(rng.uniform(0, 1, count - degree - 1))
    knots = np.concatenate([np.zeros(degree + 1), inner, np.ones(degree + 1)])
    return points, knots, degree


def test_bspline_against_numpy_de_boor(rng):
    for trial in range(60):
        dims = 2 + trial % 2
        points, knots, degree = random_bspline(rng, dims)
        c = swept.BSpline(points, degree=degree, knots=knots)
        assert c.domain == (0.0, 1.0)
        t = rng.uniform(0, 1, 50)
        expected = np.array([de_boor(points, knots, degree, u) for u in t])
        np.testing.assert_allclose(c(t), expected, rtol=0, atol=1e-12)


def test_nurbs_against_homogeneous_de_boor(rng):
    for _ in range(40):
        points, knots, degree = random_bspline(rng, 3)
        weights = rng.uniform(0.2, 4, len(points))
        c = swept.Nurbs(points, weights, degree=degree, knots=knots)
        t = rng.uniform(0, 1, 40)
        h = np.hstack([points * weights[:, None], weights[:, None]])
        expected = np.array([de_boor(h, knots, degree, u) for u in t])
        np.testing.assert_allclose(c(t), expected[:, :3] / expected[:, 3:], rtol=0, atol=1e-11)


@pytest.mark.parametrize("make", [
    lambda rng: swept.BSpline(rng.uniform(-2, 2, (7, 3)), degree=3),
    lambda rng: swept.Nurbs(rng.uniform(-2, 2, (6, 3)), rng.uniform(0.5, 2, 6), degree=2),
    lambda rng: swept.CatmullRom(rng.uniform(-2, 2, (6, 2))),
    lambda rng: swept.NaturalSpline(rng.uniform(-2, 2, (5, 3))),
    lambda rng: swept.Bezier(rng.uniform(-2, 2, (9, 3)), degree=4),
    lambda rng: swept.Hermite(rng.uniform(-2, 2, (4, 2)), rng.uniform(-2, 2, (4, 2))),
    lambda rng: swept.Circle(2.5),
])
def test_derivatives_against_finite_differences(rng, make):
    c = make(rng)
    lo, hi = c.domain
    h = 1e-6 * (hi - lo)
    # Inside the pieces, away from joints where derivatives jump.
    breaks = np.array(c.breaks)
    t = rng.uniform(lo + 0.01, hi - 0.01, 30)
    t = t[np.min(np.abs(t[:, None] - breaks[None, :]), axis=1) > 10 * h]
    e = c.evaluate(t, derivatives=2)
    d1 = (c(t + h) - c(t - h)) / (2 * h)
    d2 = (c.derivative(t + h) - c.derivative(t - h)) / (2 * h)
    scale = 1 + np.max(np.abs(e[1]))
    np.testing.assert_allclose(e[1], d1, rtol=0, atol=1e-6 * scale)
    np.testing.assert_allclose(e[2], d2, rtol=0, atol=1e-5 * (1 + np.max(np.abs(e[2]))))


def test_circle_closed_forms():
    r = 1.75
    c = swept.Circle(r, center=(0.5, -2))
    t = np.linspace(*c.domain, 101)
    p = c(t)
    np.testing.assert_allclose(np.hypot(p[:, 0] - 0.5, p[:, 1] + 2), r, rtol=0, atol=1e-14)
    assert c.arc_length() == pytest.approx(2 * math.pi * r, rel=1e-12)
    np.testing.assert_allclose(c.curvature(t), 1 / r, rtol=1e-12)
    np.testing.assert_allclose(c.curvature(t, signed=True), 1 / r, rtol=1e-12)  # counter-clockwise
    assert c.closed
    assert [j.level for j in c.continuity()][-1] in ("G2", "C2", "G1", "C1")
    lo, hi = c.bounding_box()
    np.testing.assert_allclose(lo, [0.5 - r, -2 - r], atol=1e-14)
    np.testing.assert_allclose(hi, [0.5 + r, -2 + r], atol=1e-14)
    with pytest.raises(ValueError):
        swept.BSpline(np.arange(12.0).reshape(4, 3)).curvature([0.5], signed=True)  # planar curves only


def test_split_and_elevate_keep_the_curve(rng):
    for make in (lambda: swept.BSpline(rng.uniform(-2, 2, (8, 3)), degree=3),
                 lambda: swept.Nurbs(rng.uniform(-2, 2, (6, 2)), rng.uniform(0.5, 2, 6), degree=2),
                 lambda: swept.CourseBezier(rng.uniform(-2, 2, (7, 2))),
                 lambda: swept.Circle(1.0)):
        c = make()
        lo, hi = c.domain
        s = lo + 0.37 * (hi - lo)
        left, right = c.split(s)
        assert left.domain == (lo, s) and right.domain == (s, hi)
        tl, tr = np.linspace(lo, s, 25), np.linspace(s, hi, 25)
        np.testing.assert_allclose(left(tl), c(tl), atol=1e-12)
        np.testing.assert_allclose(right(tr), c(tr), atol=1e-12)
        assert left.arc_length() + right.arc_length() == pytest.approx(c.arc_length(), rel=1e-10)
        e = c.elevate(2)
        assert e.degree == c.degree + 2
        t = np.linspace(lo, hi, 41)
        np.testing.assert_allclose(e(t), c(t), atol=1e-12)
        with pytest.raises(ValueError):
            c.split(lo)


def test_arc_length_inverse(rng):
    c = swept.CatmullRom(rng.uniform(-3, 3, (7, 3)))
    total = c.arc_length()
    s = np.linspace(0, total, 17)
    t = c.parameter_at_length(s, tolerance=1e-10)
    assert t[0] == c.domain[0] and t[-1] == pytest.approx(c.domain[1], abs=1e-9)
    for si, ti in zip(s, t):
        assert c.arc_length(c.domain[0], ti) == pytest.approx(si, abs=1e-8)
    with pytest.raises(ValueError):
        c.parameter_at_length(total * 1.01)


def test_nearest_is_no_farther_than_dense_samples(rng):
    c = swept.BSpline(rng.uniform(-2, 2, (9, 3)), degree=3)
    dense = c(np.linspace(*c.domain, 20001))
    queries = rng.uniform(-3, 3, (20, 3))
    t, points, distance = c.nearest(queries)
    assert t.shape == (20,) and points.shape == (20, 3)
    for q, d in zip(queries, distance):
        assert d <= np.min(np.linalg.norm(dense - q, axis=1)) + 1e-9
    np.testing.assert_allclose(np.linalg.norm(points - queries, axis=1), distance, atol=1e-12)


def test_frames_are_orthonormal_and_follow_the_tangent(rng):
    c = swept.BSpline(rng.uniform(-2, 2, (8, 3)), degree=3)
    for kind in ("rmf", "frenet", "mit"):
        f = c.frames(kind=kind)
        assert f.kind == kind and len(f) == len(f.parameters)
        for a in (f.tangents, f.normals, f.binormals):
            np.testing.assert_allclose(np.linalg.norm(a, axis=1), 1, atol=1e-12)
        np.testing.assert_allclose(np.sum(f.tangents * f.normals, axis=1), 0, atol=1e-12)
        np.testing.assert_allclose(np.cross(f.tangents, f.normals), f.binormals, atol=1e-12)
        d1 = c.derivative(f.parameters)
        np.testing.assert_allclose(f.tangents, d1 / np.linalg.norm(d1, axis=1)[:, None], atol=1e-12)
        np.testing.assert_allclose(f.origins, c(f.parameters), atol=0)
    t = np.linspace(*c.domain, 50)
    f = c.frames(t, up=(0, 0, 1))
    np.testing.assert_array_equal(f.parameters, t)
    with pytest.raises(ValueError):
        c.frames(t[::-1])


def test_flatten_stays_within_its_tolerance(rng):
    c = swept.NaturalSpline(rng.uniform(-3, 3, (6, 2)))
    for tol in (1e-2, 1e-3):
        u, poly = c.flatten(tol)
        dense = c(np.linspace(*c.domain, 4001))
        # Distance of each dense point to the polyline.
        a, b = poly[:-1], poly[1:]
        ab = b - a
        worst = 0.0
        for p in dense:
            s = np.clip(np.sum((p - a) * ab, axis=1) / np.maximum(np.sum(ab * ab, axis=1), 1e-300), 0, 1)
            worst = max(worst, np.min(np.linalg.norm(a + s[:, None] * ab - p, axis=1)))
        assert worst <= tol * (1 + 1e-9)
        np.testing.assert_allclose(poly, c(u), rtol=0, atol=1e-12)


def test_easing():
    linear = swept.Easing("linear")
    x = np.linspace(0, 1, 11)
    np.testing.assert_array_equal(linear(x), x)
    e = swept.Easing(0.42, 0, 1, 1)
    assert (e.x1, e.y1, e.x2, e.y2) == (0.42, 0, 1, 1)
    y = e(x)
    assert y[0] == 0 and y[-1] == 1 and np.all(np.diff(y) > 0)
    np.testing.assert_array_equal(swept.Easing("ease-in")(x), y)
    with pytest.raises(ValueError):
        e(1.5)
    with pytest.raises(ValueError):
        swept.Easing(1.5, 0, 0, 1)
    with pytest.raises(ValueError):
        swept.Easing("bounce")


def test_every_type_has_a_repr():
    c = swept.BSpline([[0, 0], [1, 2], [2, 2], [3, 0], [4, 1]])
    m = swept.Model.parse("circ c 8 1\nsrev s 8 c\n")
    mesh = m.build()["s"]
    joint = c.continuity()[0]
    objects = [c, swept.Circle(1.0), swept.Easing("ease"), c.frames(), joint, joint.continuity, m, m["s"], mesh,
               mesh.check(), swept.Text("A", name="a"), None]  # the last: a Diagnostic, below
    try:
        swept.Model.parse("foo")
    except swept.ModelError as e:
        objects[-1] = e.errors[0]
    for value in objects:
        text = repr(value)
        assert text.startswith("<swept.") or text.startswith("swept."), text
        assert " object at 0x" not in text
    assert "radius 2, 2D" in repr(swept.Circle(2.0))
    assert swept.BSpline.__module__ == "swept" and type(m["s"]).__name__ == "Revolution"
