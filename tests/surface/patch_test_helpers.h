// Helpers shared by the tests of tensor-product patches: random Bézier
// patches and B-spline/NURBS surfaces, their scale, and parameters away from
// the knots for finite differences.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "swept/curve/bspline.h"
#include "swept/curve/knot_vector.h"
#include "swept/surface/bezier_patch.h"
#include "swept/surface/nurbs_surface.h"
#include "test_support.h"

namespace swept::test {

/// A weight log-uniform in [1/4, 4].
inline double randomWeight(Rng& rng) { return std::exp(rng.uniform(std::log(0.25), std::log(4.0))); }

/// A random Bézier patch of degrees 1..maxDegree each way, points in
/// [-1, 1]³, weights log-uniform in [1/4, 4] when rational.
inline BezierPatch randomPatch(Rng& rng, bool rational, int maxDegree = 7) {
    BezierPatch s;
    s.degreeU = rng.integer(1, maxDegree);
    s.degreeV = rng.integer(1, maxDegree);
    for (std::size_t k = 0; k < s.countU() * s.countV(); ++k) {
        s.points.push_back(rng.point(-1.0, 1.0));
        if (rational) s.weights.push_back(randomWeight(rng));
    }
    return s;
}

/// A random valid surface: the degree and knots of two random B-splines
/// (randomBSpline, `shape`: degrees 1..7, clamped or not, repeated knots),
/// points in [-1, 1]³, weights as randomPatch's when rational.
inline NurbsSurface randomSurface(Rng& rng, bool rational, const RandomSplineShape& shape = {}) {
    const BSpline a = randomBSpline(rng, shape), b = randomBSpline(rng, shape);
    NurbsSurface s{a.degree, b.degree, a.knots, b.knots, {}, {}};
    for (std::size_t k = 0; k < s.countU() * s.countV(); ++k) {
        s.points.push_back(rng.point(-1.0, 1.0));
        if (rational) s.weights.push_back(randomWeight(rng));
    }
    return s;
}

/// The largest coordinate of any control point (at least 1).
template <class Surface>
double scaleOf(const Surface& s) {
    double m = 1.0;
    for (const Point3& p : s.points) m = std::max(m, maxAbs(p));
    return m;
}

/// A parameter of [d.lo, d.hi] at least `margin` from every knot of U
/// (degree p), so that a difference of step up to margin stays on one
/// polynomial piece: a random non-empty span wider than 4 margin, then a
/// point inside it.
inline double awayFromKnots(Rng& rng, int p, const std::vector<double>& U, double margin) {
    const std::vector<double> b = domainBreakpoints(p, Span<const double>(U.data(), U.size()));
    for (;;) {
        const std::size_t k = static_cast<std::size_t>(rng.integer(0, static_cast<int>(b.size()) - 2));
        if (b[k + 1] - b[k] > 4.0 * margin) return rng.uniform(b[k] + margin, b[k + 1] - margin);
    }
}

/// The largest entry of each total order 0..order of a table, at least 1:
/// the scale that relative errors of that order are measured against.
inline std::vector<double> orderScales(const SurfacePartials& d) {
    std::vector<double> scale(static_cast<std::size_t>(d.order) + 1, 1.0);
    for (int k = 0; k <= d.order; ++k)
        for (int l = 0; k + l <= d.order; ++l)
            scale[static_cast<std::size_t>(k + l)] = std::max(scale[static_cast<std::size_t>(k + l)], maxAbs(d(k, l)));
    return scale;
}

}  // namespace swept::test
