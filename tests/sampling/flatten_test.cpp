// Properties of flattening (sampling/flatten.h): the polyline is within the
// tolerance of the curve in Hausdorff distance, measured densely here in
// both directions, for random and for constructed hard cubics (cusps,
// near-cusps, inflections, loops, collinear and coincident control points),
// in the plane and in space; vertices are the curve at increasing t; the
// segment count is close to the ideal n*; and the hull-based fallback holds
// its bound for polynomial and rational curves of degree 2 to 7.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "swept/curve/bezier.h"
#include "swept/curve/piecewise_cubic.h"
#include "swept/sampling/flatten.h"
#include "test_support.h"

namespace swept::test {
namespace {

/// The vertices a flattener sends to its sink.
template <class P>
struct Polyline {
    std::vector<double> t;
    std::vector<P> points;
    [[nodiscard]] std::size_t segments() const { return points.empty() ? 0 : points.size() - 1; }
};

template <class P>
auto collector(Polyline<P>& line) {
    return [&line](double t, const P& p) {
        line.t.push_back(t);
        line.points.push_back(p);
    };
}

/// Golden-section search for the largest (sign = 1) or smallest (sign = -1)
/// value of f on [lo, hi]; returns the best value it evaluated.
template <class F>
double goldenSearch(const F& f, double lo, double hi, double sign, int iterations) {
    const double r = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = lo, b = hi;
    double c = b - r * (b - a), d = a + r * (b - a);
    double fc = sign * f(c), fd = sign * f(d);
    double best = std::max(fc, fd);
    for (int i = 0; i < iterations; ++i) {
        if (fc > fd) {
            b = d, d = c, fd = fc;
            c = b - r * (b - a), fc = sign * f(c);
        } else {
            a = c, c = d, fc = fd;
            d = a + r * (b - a), fd = sign * f(d);
        }
        best = std::max(best, std::max(fc, fd));
    }
    return sign * best;
}

/// Hausdorff distance between a curve and a polyline, measured arc by arc:
/// each arc [t_j, t_j+1] on a grid of 16 steps refined by golden section
/// around the farthest grid point, to its chord; and points of the chord at
/// 1/4, 1/2, 3/4 to the nearest point of the arc (grid, then golden
/// section). `eval(t)` is the curve, written independently of the library.
template <class P, class Eval>
double measuredDistance(const Eval& eval, const Polyline<P>& line) {
    constexpr int kGrid = 16;
    double worst = 0.0;
    std::array<P, kGrid + 1> grid;
    for (std::size_t j = 0; j + 1 < line.points.size(); ++j) {
        const double t0 = line.t[j], t1 = line.t[j + 1], h = (t1 - t0) / kGrid;
        const P& a = line.points[j];
        const P& b = line.points[j + 1];
        const auto toChord = [&](double t) { return distanceToSegment(eval(t), a, b); };
        int far = 0;
        double farthest = -1.0;
        for (int k = 0; k <= kGrid; ++k) {
            grid[k] = eval(k == kGrid ? t1 : t0 + k * h);
            const double d = distanceToSegment(grid[k], a, b);
            if (d > farthest) farthest = d, far = k;
        }
        worst = std::max(worst, farthest);
        worst = std::max(
            worst, goldenSearch(toChord, t0 + std::max(far - 1, 0) * h, std::min(t0 + (far + 1) * h, t1), 1.0, 30));
        for (const double lambda : {0.25, 0.5, 0.75}) {
            const P x = a + lambda * (b - a);
            int near = 0;
            double nearest = std::numeric_limits<double>::infinity();
            for (int k = 0; k <= kGrid; ++k)
                if (const double d = glm::length(grid[k] - x); d < nearest) nearest = d, near = k;
            const auto toPoint = [&](double t) { return glm::length(eval(t) - x); };
            nearest = std::min(nearest, goldenSearch(toPoint, t0 + std::max(near - 1, 0) * h,
                                                     std::min(t0 + (near + 1) * h, t1), -1.0, 30));
            worst = std::max(worst, nearest);
        }
    }
    return worst;
}

/// B(t) of a cubic, term by term in the Bernstein basis.
template <class P>
P bernstein(const CubicBezier<P>& c, double t) {
    const double s = 1.0 - t;
    return s * s * s * c.cp[0] + 3.0 * t * s * s * c.cp[1] + 3.0 * t * t * s * c.cp[2] + t * t * t * c.cp[3];
}

/// The properties every flattened cubic has: vertices are c.eval(t) at t
/// strictly increasing from 0 to 1, and the measured distance is <= tol.
/// Returns the number of segments.
template <class P>
std::size_t expectFlattenedCubic(const CubicBezier<P>& c, double tol, double* measured = nullptr) {
    Polyline<P> line;
    flattenCubic(c, tol, collector(line));
    EXPECT_GE(line.points.size(), 2u);
    if (line.points.size() < 2) return 0;
    EXPECT_EQ(line.t.front(), 0.0);
    EXPECT_EQ(line.t.back(), 1.0);
    for (std::size_t i = 0; i < line.t.size(); ++i) {
        if (i > 0) {
            EXPECT_LT(line.t[i - 1], line.t[i]) << "vertex " << i;
        }
        EXPECT_EQ(line.points[i], c.eval(line.t[i])) << "vertex " << i;
    }
    const double d = measuredDistance([&](double t) { return bernstein(c, t); }, line);
    EXPECT_LE(d, tol) << "tolerance " << tol << ", " << line.segments() << " segments";
    if (measured) *measured = d;
    return line.segments();
}

CubicBezier<Point2> cubic(double x0, double y0, double x1, double y1, double x2, double y2, double x3, double y3) {
    return {{Point2{x0, y0}, Point2{x1, y1}, Point2{x2, y2}, Point2{x3, y3}}};
}

CubicBezier<Point2> workloadCubic(Rng& rng) {
    const Point2 p0{rng.uniform(0.0, 100.0), rng.uniform(0.0, 100.0)};
    CubicBezier<Point2> c{{p0, p0, p0, p0}};
    for (int i = 1; i < 4; ++i) c.cp[i] = p0 + Point2{rng.uniform(-20.0, 20.0), rng.uniform(-20.0, 20.0)};
    return c;
}

TEST(FlattenCubic, RandomPlanarCubicsWithinToleranceAndNearTheIdealCount) {
    // The W6 distribution: P0 in [0,100)^2, P1..P3 = P0 + [-20,20)^2.
    for (const double tol : {1e-2, 1e-4}) {
        Rng rng(tol > 1e-3 ? 601 : 602);
        double segments = 0.0, ideal = 0.0, closest = 0.0;
        for (int i = 0; i < 10000; ++i) {
            const CubicBezier<Point2> c = workloadCubic(rng);
            double measured = 0.0;
            const std::size_t n = expectFlattenedCubic(c, tol, &measured);
            const double nStar = flattenedSegmentEstimate(c, tol);
            // Per curve: at most 2 (n* + 1) (1.76 measured: the ceiling of
            // Levien's count and a split weigh most on curves of few segments).
            EXPECT_LE(static_cast<double>(n), 2.0 * (nStar + 1.0)) << "curve " << i;
            segments += static_cast<double>(n);
            ideal += nStar;
            closest = std::max(closest, measured);
            if (::testing::Test::HasFailure()) return;
        }
        // All together within 10 % of the ideal (1.08 and 1.06 measured),
        // and the tolerance is used: the worst arc comes close to it.
        EXPECT_LE(segments, 1.10 * ideal) << "tolerance " << tol;
        EXPECT_GE(segments, ideal) << "tolerance " << tol;
        EXPECT_GT(closest, 0.99 * tol);
    }
}

/// The symmetric cusp (0,0), (1,1), (0,1), (1,0): B'(1/2) = 0 exactly.
CubicBezier<Point2> symmetricCusp(double scale, const Point2& offset) {
    return {{offset, offset + scale * Point2{1.0, 1.0}, offset + scale * Point2{0.0, 1.0},
             offset + scale * Point2{1.0, 0.0}}};
}

/// P2 such that B'(t0) = 0 for given P0, P1, P3:
///   (1-t0)^2 (P1 - P0) + 2 t0 (1-t0) (P2 - P1) + t0^2 (P3 - P2) = 0.
Point2 cuspControl(const Point2& p0, const Point2& p1, const Point2& p3, double t0) {
    const double s = 1.0 - t0;
    return (2.0 * t0 * s * p1 - s * s * (p1 - p0) - t0 * t0 * p3) / (2.0 * t0 * s - t0 * t0);
}

TEST(FlattenCubic, CuspsAndNearCuspsWithinTolerance) {
    Rng rng(603);
    for (int i = 0; i < 300; ++i) {
        const double tol = std::pow(10.0, rng.uniform(-6.0, -1.0));
        // Exact cusps (powers of two keep the construction exact).
        const CubicBezier<Point2> exact = symmetricCusp(std::ldexp(1.0, rng.integer(-3, 6)), {0.0, 0.0});
        ASSERT_EQ(exact.derivative().eval(0.5), Point2(0.0));
        expectFlattenedCubic(exact, tol);
        // Cusps at a random t0 and random points.
        const double t0 = rng.uniform(0.1, 0.6);
        const Point2 p0{rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0)};
        const Point2 p1{rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0)};
        const Point2 p3{rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0)};
        const CubicBezier<Point2> cusp{{p0, p1, cuspControl(p0, p1, p3, t0), p3}};
        EXPECT_LT(glm::length(cusp.derivative().eval(t0)), 1e-12 * 30.0);
        expectFlattenedCubic(cusp, tol);
        // Near-cusps: P2 moved off the cusp by 1e-9 .. 1e-3.
        CubicBezier<Point2> near = cusp;
        near.cp[2] += std::pow(10.0, rng.uniform(-9.0, -3.0)) * Point2{rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
        expectFlattenedCubic(near, tol);
        if (HasFailure()) return;
    }
}

TEST(FlattenCubic, InflectionsLoopsAndDegenerateControlPolygons) {
    const std::vector<CubicBezier<Point2>> shapes{
        cubic(0, 0, 1, 1, 2, -1, 3, 0),             // one inflection (S-curve)
        cubic(0, 0, 3, 3, -1, 3, 2, 0),             // a loop (self-intersection)
        cubic(0, 0, 4, 2, -2, 2, 2, 0),             // a wide loop
        cubic(0, 0, 1, 0, 2, 0, 3, 0),              // collinear, in order (a line)
        cubic(0, 0, 3, 0, -1, 0, 2, 0),             // collinear, doubling back twice
        cubic(0, 0, 2, 2, -1, -1, 1, 1),            // collinear, diagonal, doubling back
        cubic(1, 1, 1, 1, 1, 1, 1, 1),              // one point
        cubic(0, 0, 0, 0, 0, 0, 1, 2),              // three coincident
        cubic(0, 0, 0, 0, 1, 2, 1, 2),              // coincident pairs: a line with C' = 0 at the ends
        cubic(0, 0, 5, 1, 5, 1, 0, 0),              // closed, end points coincide
        cubic(0, 0, 1e-7, 1e-7, 0, 1e-7, 1e-7, 0),  // a tiny cusp
        cubic(-50, 30, 80, 120, -90, 110, 60, 20),  // a big loop
    };
    for (std::size_t i = 0; i < shapes.size(); ++i)
        for (const double tol : {1e-1, 1e-3, 1e-5, 1e-7}) {
            SCOPED_TRACE(::testing::Message() << "shape " << i << " tol " << tol);
            const std::size_t n = expectFlattenedCubic(shapes[i], tol);
            // A straight chord is one segment; coincident points too.
            if (i == 3 || i == 6 || i == 8) {
                EXPECT_EQ(n, 1u);
            }
            // A line doubling back has its turning points as vertices, however tight tol is.
            if (i == 4) {
                EXPECT_GE(n, 3u);
            }
        }
}

TEST(FlattenCubic, SpaceCubicsWithinTolerance) {
    Rng rng(604);
    double segments = 0.0, ideal = 0.0;
    for (int i = 0; i < 2000; ++i) {
        const double tol = i % 2 ? 1e-2 : 1e-4;
        const CubicBezier<Point3> c{{rng.point(-10, 10), rng.point(-10, 10), rng.point(-10, 10), rng.point(-10, 10)}};
        segments += static_cast<double>(expectFlattenedCubic(c, tol));
        ideal += flattenedSegmentEstimate(c, tol);
        if (HasFailure()) return;
    }
    // In space the check bounds the offsets across the chord by their
    // lengths, a little above the exact distance, so a few more splits.
    EXPECT_LE(segments, 1.15 * ideal);

    // A planar cubic placed in space flattens within the same tolerance.
    const RigidMotion motion = randomMotion(rng);
    const CubicBezier<Point2> planar = cubic(0, 0, 3, 3, -1, 3, 2, 0);
    CubicBezier<Point3> lifted;
    for (int k = 0; k < 4; ++k) lifted.cp[k] = motion.apply(lift(planar.cp[k]));
    expectFlattenedCubic(lifted, 1e-4);
}

TEST(FlattenQuadratic, RandomQuadraticsWithinToleranceAndNearTheIdealCount) {
    Rng rng(605);
    double segments = 0.0, ideal = 0.0;
    for (int i = 0; i < 3000; ++i) {
        const double tol = std::pow(10.0, rng.uniform(-5.0, -1.0));
        QuadraticBezier<Point2> q;
        for (Point2& p : q.cp) p = {rng.uniform(-10, 10), rng.uniform(-10, 10)};
        if (i % 10 == 0) q.cp[2] = q.cp[0] + 0.5 * (q.cp[1] - q.cp[0]);  // collinear, doubling back
        Polyline<Point2> line;
        flattenQuadratic(q, tol, collector(line));
        ASSERT_GE(line.points.size(), 2u);
        EXPECT_EQ(line.t.front(), 0.0);
        EXPECT_EQ(line.t.back(), 1.0);
        for (std::size_t k = 0; k < line.t.size(); ++k) {
            if (k > 0) {
                EXPECT_LT(line.t[k - 1], line.t[k]);
            }
            EXPECT_EQ(line.points[k], q.eval(line.t[k]));
        }
        const auto eval = [&](double t) {
            const double s = 1.0 - t;
            return s * s * q.cp[0] + 2.0 * t * s * q.cp[1] + t * t * q.cp[2];
        };
        EXPECT_LE(measuredDistance(eval, line), tol);
        // The quadratic as a cubic (degree elevation) for n*.
        const CubicBezier<Point2> elevated{
            {q.cp[0], (q.cp[0] + 2.0 * q.cp[1]) / 3.0, (2.0 * q.cp[1] + q.cp[2]) / 3.0, q.cp[2]}};
        segments += static_cast<double>(line.segments());
        ideal += flattenedSegmentEstimate(elevated, tol);
        if (HasFailure()) return;
    }
    EXPECT_LE(segments, 1.10 * ideal);
}

TEST(FlattenPiecewise, GlobalParametersJointsOnceWithinTolerance) {
    Rng rng(606);
    for (int trial = 0; trial < 200; ++trial) {
        const std::size_t pieces = static_cast<std::size_t>(rng.integer(1, 12));
        std::vector<Point3> cp;
        for (std::size_t i = 0; i < 3 * pieces + 1; ++i) cp.push_back(rng.point(-5.0, 5.0));
        const PiecewiseCubic curve = trial % 2 ? *piecewiseBezier(cp) : *uniformCubicBSpline(cp);
        const double tol = trial % 3 ? 1e-3 : 1e-5;
        Polyline<Point3> line;
        flatten(curve, tol, collector(line));
        const double hi = static_cast<double>(curve.pieceCount());
        ASSERT_GE(line.points.size(), 2u);
        EXPECT_EQ(line.t.front(), 0.0);
        EXPECT_EQ(line.t.back(), hi);
        std::size_t joints = 0;
        for (std::size_t i = 0; i < line.t.size(); ++i) {
            if (i > 0) {
                ASSERT_LT(line.t[i - 1], line.t[i]);
            }
            EXPECT_EQ(line.points[i], curve.eval(line.t[i]));
            if (line.t[i] == std::floor(line.t[i])) ++joints;
        }
        EXPECT_EQ(joints, curve.pieceCount() + 1);  // 0, every joint once, the end
        // Measured piece by piece, each against the polyline between its joints.
        for (std::size_t k = 0; k < curve.pieceCount(); ++k) {
            Polyline<Point3> part;
            for (std::size_t i = 0; i < line.t.size(); ++i)
                if (line.t[i] >= static_cast<double>(k) && line.t[i] <= static_cast<double>(k + 1)) {
                    part.t.push_back(line.t[i] - static_cast<double>(k));
                    part.points.push_back(line.points[i]);
                }
            const CubicBezier<Point3>& piece = curve.pieces[k];
            EXPECT_LE(measuredDistance([&](double t) { return bernstein(piece, t); }, part), tol) << "piece " << k;
        }
        if (HasFailure()) return;
    }
}

/// A rational Bézier curve sum B_i w_i P_i / sum B_i w_i in Bernstein form,
/// binomials by Pascal's rule (weights 1 for a polynomial curve).
template <class P>
struct RationalBernstein {
    const std::vector<P>& cp;
    const std::vector<double>& w;
    std::vector<double> binomial;

    RationalBernstein(const std::vector<P>& points, const std::vector<double>& weights)
        : cp(points), w(weights), binomial(points.size(), 0.0) {
        binomial[0] = 1.0;
        for (std::size_t r = 1; r < cp.size(); ++r)
            for (std::size_t i = r; i > 0; --i) binomial[i] += binomial[i - 1];
    }
    P operator()(double t) const {
        const std::size_t n = cp.size() - 1;
        P sum(0.0);
        double weight = 0.0, ti = 1.0;
        for (std::size_t i = 0; i <= n; ++i, ti *= t) {
            double si = 1.0;
            for (std::size_t k = i; k < n; ++k) si *= 1.0 - t;
            const double b = binomial[i] * ti * si * (w.empty() ? 1.0 : w[i]);
            sum += b * cp[i];
            weight += b;
        }
        return sum / weight;
    }
};

template <class P>
void expectHullFlattening(const std::vector<P>& cp, const std::vector<double>& w, double tol) {
    Polyline<P> line;
    flattenByHull<P>(cp, w, tol, collector(line));
    ASSERT_GE(line.points.size(), 2u);
    EXPECT_EQ(line.t.front(), 0.0);
    EXPECT_EQ(line.t.back(), 1.0);
    const RationalBernstein<P> curve(cp, w);
    double scale = 0.0;
    for (const P& p : cp) scale = std::max(scale, glm::length(p));
    for (std::size_t i = 0; i < line.t.size(); ++i) {
        if (i > 0) {
            EXPECT_LT(line.t[i - 1], line.t[i]);
        }
        EXPECT_LE(glm::length(line.points[i] - curve(line.t[i])), 1e-13 * scale);
    }
    EXPECT_LE(measuredDistance(curve, line), tol);
}

TEST(FlattenByHull, PolynomialAndRationalCurvesOfDegreeTwoToSeven) {
    Rng rng(607);
    for (int trial = 0; trial < 300; ++trial) {
        const int degree = 2 + trial % 6;
        const double tol = std::pow(10.0, rng.uniform(-4.0, -1.0));
        std::vector<Point2> cp2;
        std::vector<Point3> cp3;
        std::vector<double> w;
        for (int i = 0; i <= degree; ++i) {
            cp2.push_back({rng.uniform(-10, 10), rng.uniform(-10, 10)});
            cp3.push_back(rng.point(-10, 10));
            w.push_back(std::pow(10.0, rng.uniform(-1.0, 1.0)));
        }
        SCOPED_TRACE(::testing::Message() << "degree " << degree << " tol " << tol);
        expectHullFlattening(cp2, {}, tol);
        expectHullFlattening(cp2, w, tol);
        expectHullFlattening(cp3, {}, tol);
        expectHullFlattening(cp3, w, tol);
        if (HasFailure()) return;
    }
    // A quarter circle as a rational quadratic (weights 1, 1/sqrt 2, 1):
    // every vertex is on the circle and the count is close to the chord
    // count of a circle, an arc of angle 2 acos(1 - tol/r) per segment.
    const std::vector<Point2> quarter{{1, 0}, {1, 1}, {0, 1}};
    const std::vector<double> w{1.0, std::sqrt(0.5), 1.0};
    for (const double tol : {1e-2, 1e-4, 1e-6}) {
        Polyline<Point2> line;
        flattenByHull<Point2>(quarter, w, tol, collector(line));
        for (const Point2& p : line.points) EXPECT_NEAR(glm::length(p), 1.0, 1e-15 * 8);
        const double fewest = std::ceil(0.5 * M_PI / (2.0 * std::acos(1.0 - tol)));
        EXPECT_GE(static_cast<double>(line.segments()), fewest);
        EXPECT_LE(static_cast<double>(line.segments()), 4.0 * fewest);
        expectHullFlattening(quarter, w, tol);
    }
}

TEST(FlattenedSegmentEstimate, MatchesAnIndependentQuadratureAndScales) {
    Rng rng(608);
    for (int i = 0; i < 50; ++i) {
        const CubicBezier<Point2> c = workloadCubic(rng);
        // The midpoint rule on 200,000 panels of |C' x C''|^(1/2) |C'|^(-1/2),
        // derivatives in Bernstein form.
        const auto integrand = [&](double t) {
            const double s = 1.0 - t;
            const Point2 d1 =
                3.0 * (s * s * (c.cp[1] - c.cp[0]) + 2.0 * t * s * (c.cp[2] - c.cp[1]) + t * t * (c.cp[3] - c.cp[2]));
            const Point2 d2 = 6.0 * (s * (c.cp[2] - 2.0 * c.cp[1] + c.cp[0]) + t * (c.cp[3] - 2.0 * c.cp[2] + c.cp[1]));
            return std::sqrt(std::abs(d1.x * d2.y - d1.y * d2.x) / glm::length(d1));
        };
        constexpr int kPanels = 200000;
        double sum = 0.0;
        for (int k = 0; k < kPanels; ++k) sum += integrand((k + 0.5) / kPanels);
        const double reference = sum / kPanels / std::sqrt(8.0 * 1e-3);
        EXPECT_NEAR(flattenedSegmentEstimate(c, 1e-3), reference, 1e-5 * reference) << "curve " << i;
        // n* grows like tol^(-1/2) and like the square root of the size.
        EXPECT_NEAR(flattenedSegmentEstimate(c, 0.25e-3), 2.0 * reference, 1e-5 * reference);
        CubicBezier<Point2> big = c;
        for (Point2& p : big.cp) p *= 4.0;
        EXPECT_NEAR(flattenedSegmentEstimate(big, 1e-3), 2.0 * reference, 1e-5 * reference);
    }
    // A straight cubic needs no more than its one chord: n* = 0.
    EXPECT_EQ(flattenedSegmentEstimate(cubic(0, 0, 1, 1, 2, 2, 4, 4), 1e-3), 0.0);
    // A space cubic in a plane has the n* of its planar original.
    const CubicBezier<Point2> planar = cubic(0, 0, 3, 3, -1, 3, 2, 0);
    CubicBezier<Point3> lifted;
    const RigidMotion motion = randomMotion(rng);
    for (int k = 0; k < 4; ++k) lifted.cp[k] = motion.apply(lift(planar.cp[k]));
    EXPECT_NEAR(flattenedSegmentEstimate(lifted, 1e-3), flattenedSegmentEstimate(planar, 1e-3), 1e-6 * 10);
}

}  // namespace
}  // namespace swept::test
