// Chain analysis: tight bounding boxes, arc length, joint continuity and the
// largest curvature, against dense sampling of an independent Bernstein-form
// evaluation and closed forms.
#include "swept/curve/chain_analysis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "swept/curve/arc_length.h"
#include "swept/curve/differential.h"
#include "swept/curve/piecewise_cubic.h"
#include "test_support.h"

namespace swept {
namespace {

using test::bernsteinPoint;
using test::Rng;

/// Pieces of degrees 1..7 that join (each starts where the last ended), in
/// the plane or in space, with random positive weights when rational.
BezierChain randomChain(Rng& rng, bool rational, bool planar) {
    return test::randomChain(rng, rational, test::RandomChainShape{}, [&] {
        Point3 p = rng.point(-3, 3);
        if (planar) p.z = 0.0;
        return p;
    });
}

BezierChain oneQuarterArcChain(double r, const Point3& c) {
    // The exact circle: four rational quadratic quarters, weights 1, √½, 1.
    const double w = std::sqrt(0.5);
    const Point3 axis[5] = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {1, 0, 0}};
    BezierChain chain;
    for (int k = 0; k < 4; ++k) {
        const Point3 corner = axis[k] + axis[k + 1];
        chain.pieces.push_back({{c + r * axis[k], c + r * corner, c + r * axis[k + 1]}, {1.0, w, 1.0}});
        chain.breaks.push_back(k);
    }
    chain.breaks.push_back(4);
    return chain;
}

double sizeOf(const Box3& box) { return std::max(maxAbs(box.hi - box.lo), 1e-300); }

/// The extreme of coordinate `axis` of piece over t in [0, 1]: a fine grid,
/// then golden-section refinement on the grid cells around the best sample.
double extremeOf(const BezierPiece& piece, int axis, bool largest) {
    const double sign = largest ? 1.0 : -1.0;
    return -sign *
           test::minimumOnGrid([&](double t) { return -sign * bernsteinPoint(piece, t)[axis]; }, 0.0, 1.0, 2000, 80);
}

TEST(ChainAnalysis, BoundingBoxHoldsTheCurveAndTouchesItOnEveryFace) {
    Rng rng(3101);
    for (int i = 0; i < 120; ++i) {
        const bool rational = i % 2 == 1;
        const BezierChain chain = randomChain(rng, rational, i % 3 == 0);
        SCOPED_TRACE("chain " + std::to_string(i) + (rational ? " (rational)" : ""));
        const Box3 box = chainBoundingBox(chain);
        const double size = sizeOf(box);
        const double slack = 1e-12 * std::max(size, maxAbs(box.hi) + maxAbs(box.lo));
        // Every point of a dense sampling lies in the box.
        for (const BezierPiece& piece : chain.pieces)
            for (int s = 0; s <= 500; ++s) {
                const Point3 p = bernsteinPoint(piece, s / 500.0);
                for (int a = 0; a < 3; ++a) {
                    EXPECT_GE(p[a], box.lo[a] - slack);
                    EXPECT_LE(p[a], box.hi[a] + slack);
                }
            }
        // Every face is touched: the box is the curve's, not the control hull's.
        for (int a = 0; a < 3; ++a) {
            double lo = INFINITY, hi = -INFINITY;
            for (const BezierPiece& piece : chain.pieces) {
                lo = std::min(lo, extremeOf(piece, a, false));
                hi = std::max(hi, extremeOf(piece, a, true));
            }
            EXPECT_NEAR(box.lo[a], lo, 1e-6 * size) << "axis " << a;
            EXPECT_NEAR(box.hi[a], hi, 1e-6 * size) << "axis " << a;
        }
    }
}

TEST(ChainAnalysis, BoundingBoxIsFarInsideALargeControlHull) {
    // A cubic arch: the control points reach y = 10, the curve only
    // 30 t (1 - t) <= 7.5 at t = 1/2.
    BezierChain arch{{{{{0, 0, 0}, {0, 10, 0}, {1, 10, 0}, {1, 0, 0}}, {}}}, {0.0, 1.0}};
    Box3 box = chainBoundingBox(arch);
    EXPECT_NEAR(box.hi.y, 7.5, 1e-14);
    EXPECT_NEAR(box.lo.y, 0.0, 1e-14);
    EXPECT_NEAR(box.lo.x, 0.0, 1e-14);
    EXPECT_NEAR(box.hi.x, 1.0, 1e-14);

    // A rational quadratic whose middle point is 100 away with a tiny
    // weight: y(t) = 2 t (1-t) w 100 / ((1-t)^2 + 2 t (1-t) w + t^2), at
    // most 100 w / (1 + w) at t = 1/2.
    const double w = 0.01;
    BezierChain pull{{{{{-1, 0, 0}, {0, 100, 0}, {1, 0, 0}}, {1.0, w, 1.0}}}, {0.0, 1.0}};
    box = chainBoundingBox(pull);
    EXPECT_NEAR(box.hi.y, 100 * w / (1 + w), 1e-12);
    EXPECT_LT(box.hi.y, 1.0);

    // The circle of radius 2 about (1, -1) from quarter arcs.
    const BezierChain circle = oneQuarterArcChain(2.0, {1, -1, 0});
    box = chainBoundingBox(circle);
    EXPECT_NEAR(box.lo.x, -1.0, 1e-14);
    EXPECT_NEAR(box.hi.x, 3.0, 1e-14);
    EXPECT_NEAR(box.lo.y, -3.0, 1e-14);
    EXPECT_NEAR(box.hi.y, 1.0, 1e-14);
    // Three arcs of 120 degrees (middle points at distance 2, w = cos 60° =
    // 1/2), starting at angle 30°: the control hull reaches 2 from the
    // centre, the curve only 1, and three of its extremes lie inside arcs.
    BezierChain tri;
    for (int k = 0; k < 3; ++k) {
        const double a0 = M_PI / 6 + k * 2 * M_PI / 3, a1 = a0 + 2 * M_PI / 3, am = 0.5 * (a0 + a1);
        tri.pieces.push_back({{{std::cos(a0), std::sin(a0), 0},
                               {2 * std::cos(am), 2 * std::sin(am), 0},
                               {std::cos(a1), std::sin(a1), 0}},
                              {1.0, 0.5, 1.0}});
        tri.breaks.push_back(k);
    }
    tri.breaks.push_back(3);
    box = chainBoundingBox(tri);
    EXPECT_NEAR(box.lo.x, -1.0, 1e-14);
    EXPECT_NEAR(box.hi.x, 1.0, 1e-14);
    EXPECT_NEAR(box.lo.y, -1.0, 1e-14);
    EXPECT_NEAR(box.hi.y, 1.0, 1e-14);
}

TEST(ChainAnalysis, ArcLengthOfTheExactCircleIsTwoPiR) {
    for (double r : {1.0, 0.25, 3.0, 40.0}) {
        const BezierChain circle = oneQuarterArcChain(r, {0.5, -2, 1});
        EXPECT_NEAR(chainArcLength(circle), 2 * M_PI * r, 1e-9 * std::max(1.0, r)) << r;
    }
}

TEST(ChainAnalysis, ArcLengthOfStraightChainsIsTheDistance) {
    // A line, a cubic with collinear points spaced unevenly (the speed
    // varies, the trace is straight and monotone) and a quintic likewise.
    BezierChain chain;
    chain.pieces.push_back({{{0, 0, 0}, {3, 4, 0}}, {}});
    chain.pieces.push_back({{{3, 4, 0}, {3.3, 4.4, 0}, {5.7, 7.6, 0}, {6, 8, 0}}, {}});
    chain.pieces.push_back({{{6, 8, 0}, {6, 8, 1}, {6, 8, 1.2}, {6, 8, 3}, {6, 8, 3.5}, {6, 8, 4}}, {}});
    chain.breaks = {0.0, 0.3, 2.0, 2.5};
    EXPECT_NEAR(chainArcLength(chain), 5.0 + 5.0 + 4.0, 1e-9);
}

TEST(ChainAnalysis, ArcLengthOfAParabolaMatchesItsClosedForm) {
    // y = a x^2 on [0, X]: the quadratic (0, 0), (X/2, 0), (X, a X^2) has
    // x = X t and y = a X^2 t^2. Length (X/2) sqrt(1 + 4a²X²) + asinh(2aX)/(4a).
    for (double a : {0.5, 2.0, 7.0})
        for (double X : {0.3, 1.0, 2.5}) {
            BezierChain c{{{{{0, 0, 0}, {X / 2, 0, 0}, {X, a * X * X, 0}}, {}}}, {-1.0, 1.5}};
            const double exact = 0.5 * X * std::sqrt(1 + 4 * a * a * X * X) + std::asinh(2 * a * X) / (4 * a);
            EXPECT_NEAR(chainArcLength(c), exact, 1e-9 * exact) << a << " " << X;
        }
}

TEST(ChainAnalysis, ArcLengthAddsOverPiecesAndIgnoresTheParameter) {
    Rng rng(3102);
    for (int i = 0; i < 60; ++i) {
        BezierChain chain = randomChain(rng, i % 2 == 1, false);
        const double whole = chainArcLength(chain, 1e-11);
        double sum = 0.0;
        for (std::size_t k = 0; k < chain.pieceCount(); ++k)
            sum += chainArcLength(BezierChain{{chain.pieces[k]}, {0.0, 1.0}}, 1e-11);
        EXPECT_NEAR(whole, sum, 1e-8 * whole);
        // Stretching the breaks reparameterizes; the length stays.
        for (double& b : chain.breaks) b = 7.0 * b + 3.0;
        EXPECT_NEAR(chainArcLength(chain, 1e-11), whole, 1e-8 * whole);
        // No chord is longer than its arc.
        const Point3 a = chain.pieces.front().cp.front(), b = chain.pieces.back().cp.back();
        EXPECT_LE(glm::length(b - a), whole * (1 + 1e-12));
    }
}

TEST(ChainAnalysis, UniformCubicBSplineIsC2AtEveryJoint) {
    Rng rng(3103);
    for (int i = 0; i < 30; ++i) {
        std::vector<Point3> cp;
        const int n = rng.integer(5, 10);
        for (int k = 0; k < n; ++k) cp.push_back(rng.point(-2, 2));
        const BezierChain chain = chainOf(*uniformCubicBSpline(cp));
        const std::vector<ChainJoint> joints = analyzeJoints(chain);
        ASSERT_EQ(joints.size(), static_cast<std::size_t>(n - 4));  // open: interior joints only
        for (std::size_t k = 0; k < joints.size(); ++k) {
            EXPECT_EQ(joints[k].continuity.level, ContinuityLevel::C2) << k;
            EXPECT_TRUE(joints[k].continuity.c2);
            EXPECT_FALSE(joints[k].closing);
            EXPECT_EQ(joints[k].u, chain.breaks[k + 1]);
        }
    }
}

TEST(ChainAnalysis, CornersAndUnequalHandlesAreReported) {
    // Two cubics; the joint at (3, 0).
    const std::vector<Point3> corner{{0, 0, 0}, {1, 1, 0}, {2, 1, 0}, {3, 0, 0}, {3, 1, 0}, {4, 2, 0}, {5, 0, 0}};
    std::vector<ChainJoint> j = analyzeJoints(bezierChainThrough(corner, 3));
    ASSERT_EQ(j.size(), 1u);
    EXPECT_EQ(j[0].continuity.level, ContinuityLevel::C0);
    EXPECT_TRUE(j[0].continuity.c0);
    EXPECT_FALSE(j[0].continuity.g1);
    EXPECT_NEAR(j[0].continuity.tangentAngle, 3 * M_PI / 4, 1e-12);  // (1, -1) against (0, 1)
    EXPECT_EQ(j[0].u, 1.0);

    // Handles on one line through the joint, the outgoing one twice as long.
    const std::vector<Point3> g1{{0, 0, 0}, {1, 2, 0}, {2, 1, 0}, {3, 0, 0}, {5, -2, 0}, {6, 1, 0}, {8, 0, 0}};
    j = analyzeJoints(bezierChainThrough(g1, 3));
    ASSERT_EQ(j.size(), 1u);
    EXPECT_EQ(j[0].continuity.level, ContinuityLevel::G1);
    EXPECT_TRUE(j[0].continuity.g1);
    EXPECT_FALSE(j[0].continuity.c1);
    EXPECT_NEAR(j[0].continuity.speedRatio, 2.0, 1e-12);

    // Equal handles: C1 at least.
    const std::vector<Point3> c1{{0, 0, 0}, {1, 2, 0}, {2, 1, 0}, {3, 0, 0}, {4, -1, 0}, {6, 1, 0}, {8, 0, 0}};
    j = analyzeJoints(bezierChainThrough(c1, 3));
    ASSERT_EQ(j.size(), 1u);
    EXPECT_TRUE(j[0].continuity.c1);
    EXPECT_GE(j[0].continuity.level, ContinuityLevel::C1);
}

TEST(ChainAnalysis, OnlyAClosedChainHasAClosingJoint) {
    const BezierChain circle = oneQuarterArcChain(1.5, {0, 0, 0});
    std::vector<ChainJoint> j = analyzeJoints(circle);
    ASSERT_EQ(j.size(), 4u);
    for (std::size_t k = 0; k < 3; ++k) EXPECT_FALSE(j[k].closing);
    EXPECT_TRUE(j[3].closing);
    EXPECT_EQ(j[3].u, 4.0);
    // The quarter arcs meet with one tangent and one curvature everywhere.
    for (const ChainJoint& x : j) EXPECT_TRUE(x.continuity.g2) << x.u;

    // The same arcs without the last: open, three pieces, two joints.
    BezierChain open = circle;
    open.pieces.pop_back();
    open.breaks.pop_back();
    j = analyzeJoints(open);
    ASSERT_EQ(j.size(), 2u);
    for (const ChainJoint& x : j) EXPECT_FALSE(x.closing);

    // A closed cubic loop with a corner at the start.
    const std::vector<Point3> loop{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 1, 0}, {0, 0.5, 0}, {0, 0, 0}};
    j = analyzeJoints(bezierChainThrough(loop, 3));
    ASSERT_EQ(j.size(), 2u);
    EXPECT_FALSE(j[0].closing);
    EXPECT_TRUE(j[1].closing);
    EXPECT_EQ(j[1].continuity.level, ContinuityLevel::C0);

    // A single open piece has no joint at all.
    EXPECT_TRUE(analyzeJoints(bezierChainThrough(std::vector<Point3>{{0, 0, 0}, {1, 1, 0}, {2, 0, 0}}, 2)).empty());
}

/// The k-th derivative at t of sum_i B_i^n(t) c_i, from forward differences:
/// n!/(n-k)! sum_i B_i^{n-k}(t) Δ^k c_i, the Bernstein sum written out.
template <class T>
T bernsteinDerivativeAt(std::vector<T> c, int k, double t) {
    const int n = static_cast<int>(c.size()) - 1;
    if (k > n) return T(0.0);
    double factor = 1.0;
    for (int j = 0; j < k; ++j) {
        factor *= n - j;
        for (int i = 0; i + 1 < static_cast<int>(c.size()) - j; ++i) c[i] = c[i + 1] - c[i];
    }
    const int m = n - k;
    T sum(0.0);
    for (int i = 0; i <= m; ++i) {
        double binom = 1.0;
        for (int j = 1; j <= i; ++j) binom = binom * (m - i + j) / j;
        sum += binom * std::pow(t, i) * std::pow(1.0 - t, m - i) * c[i];
    }
    return factor * sum;
}

/// Curvature of a piece at t by the quotient rule on C = H / w, with H, w
/// and their derivatives from the explicit Bernstein sums: independent of
/// the library's hodographs and of its form A = H'w - Hw'.
double directCurvature(const BezierPiece& piece, double t) {
    std::vector<Vec3> h;
    std::vector<double> w;
    for (std::size_t i = 0; i < piece.cp.size(); ++i) {
        w.push_back(piece.rational() ? piece.weights[i] : 1.0);
        h.push_back(w.back() * piece.cp[i]);
    }
    const Vec3 h0 = bernsteinDerivativeAt(h, 0, t), h1 = bernsteinDerivativeAt(h, 1, t),
               h2 = bernsteinDerivativeAt(h, 2, t);
    const double w0 = bernsteinDerivativeAt(w, 0, t), w1 = bernsteinDerivativeAt(w, 1, t),
                 w2 = bernsteinDerivativeAt(w, 2, t);
    const Vec3 d1 = (h1 * w0 - h0 * w1) / (w0 * w0);
    const Vec3 d2 = (h2 * w0 - h0 * w2) / (w0 * w0) - 2.0 * w1 * (h1 * w0 - h0 * w1) / (w0 * w0 * w0);
    return glm::length(glm::cross(d1, d2)) / std::pow(glm::length(d1), 3);
}

/// Random joined chains of degrees 2..7 (2..5 when rational, weights in
/// [0.2, 5]), no lines: those have no curvature to find.
BezierChain randomCurvedChain(Rng& rng, bool rational = false) {
    test::RandomChainShape shape;
    if (rational) shape.maxDegree = 5;
    BezierChain chain;
    do {
        chain = test::randomChain(rng, rational, shape, [&] { return rng.point(-3, 3); });
    } while (
        std::any_of(chain.pieces.begin(), chain.pieces.end(), [](const BezierPiece& p) { return p.degree() < 2; }));
    return chain;
}

TEST(ChainAnalysis, MaxCurvatureIsNeverBelowDenseSampling) {
    // The exact maximum (roots of N'P - 3NP', or of its rational form)
    // against a 4000-point grid and golden-section refinement of
    // differenced curvature, polynomial and rational chains: never below it,
    // and the value reported is the curvature where it is reported.
    Rng rng(3110);
    int compared = 0;
    for (int i = 0; i < 160; ++i) {
        const BezierChain chain = randomCurvedChain(rng, i % 2 == 1);
        const ChainCurvatureMax k = chainMaxCurvature(chain);
        if (k.cusp) continue;
        ++compared;
        double sampled = 0.0;
        for (const BezierPiece& piece : chain.pieces)
            sampled = std::max(sampled, -test::minimumOnGrid([&](double t) { return -directCurvature(piece, t); }, 0.0,
                                                             1.0, 4000, 60));
        EXPECT_GE(k.curvature, sampled * (1 - 1e-9)) << i;
        EXPECT_LE(k.curvature, sampled * (1 + 1e-9)) << i;
        // Where it is: a piece holding u (either, at a joint), at its own
        // parameter, has that curvature there and is there.
        bool found = false;
        for (std::size_t piece = 0; piece < chain.pieceCount(); ++piece) {
            const double b0 = chain.breaks[piece], b1 = chain.breaks[piece + 1];
            if (k.u < b0 || k.u > b1) continue;
            const double t = std::clamp((k.u - b0) / (b1 - b0), 0.0, 1.0);
            found = found || (std::abs(directCurvature(chain.pieces[piece], t) - k.curvature) <= 1e-9 * k.curvature &&
                              maxAbs(k.position - bernsteinPoint(chain.pieces[piece], t)) <= 1e-11);
        }
        EXPECT_TRUE(found) << i << " u = " << k.u;
    }
    EXPECT_GE(compared, 120);
}

TEST(ChainAnalysis, AnyNarrowCurvaturePeakIsFound) {
    // y = a x^2 on [-1, 1] with a up to 1e5: curvature 2a at the vertex,
    // falling to half within |x| ~ 0.4/a, a peak of width 1e-5 in t that
    // sampling misses. The exact maximum finds it to the last digits. (At
    // a = 1e6 the speed at the vertex is 1e-6 of the size: a cusp.)
    for (double a : {10.0, 1e3, 1e5}) {
        BezierChain c{{{{{-1, a, 0}, {0, -a, 0}, {1, a, 0}}, {}}}, {0.0, 1.0}};
        const ChainCurvatureMax k = chainMaxCurvature(c);
        EXPECT_FALSE(k.cusp);
        EXPECT_NEAR(k.curvature, 2 * a, 1e-10 * a) << a;
        EXPECT_NEAR(k.u, 0.5, 1e-12) << a;
    }
    // A cubic near a cusp: the arch's inner points almost swapped, so the
    // curvature peaks at 2.7e4 near t = 1/2; the sampler of any curve gives
    // no more.
    BezierChain near{{{{{0, 0, 0}, {1, 1, 0}, {0.02, 1, 0}, {1, 0, 0}}, {}}}, {0.0, 1.0}};
    const ChainCurvatureMax k = chainMaxCurvature(near);
    EXPECT_FALSE(k.cusp);
    const CurvatureMax sampled = maxCurvature(near);
    EXPECT_GE(k.curvature, sampled.curvature * (1 - 1e-9));
    // Its neighbours, from the explicit Bernstein derivatives, are lower.
    const auto direct = [&](double t) { return directCurvature(near.pieces[0], t); };
    EXPECT_NEAR(direct(k.u), k.curvature, 1e-9 * k.curvature);
    for (double dt : {-1e-5, -1e-7, 1e-7, 1e-5}) EXPECT_LE(direct(k.u + dt), k.curvature * (1 + 1e-12)) << dt;
}

TEST(ChainAnalysis, ArcLengthAgreesWithTheCurveProtocolsQuadrature) {
    // The exact path (hodograph speed, cuts at the roots of the speed's
    // derivative) against arcLengthEstimate over the chain as any curve:
    // within the tolerance, polynomial and rational.
    Rng rng(3111);
    for (int i = 0; i < 120; ++i) {
        const BezierChain chain = randomCurvedChain(rng, i % 2 == 1);
        const ArcLengthEstimate fast = chainArcLengthEstimate(chain, 1e-11);
        double generic = 0.0;
        for (std::size_t k = 0; k < chain.pieceCount(); ++k)
            generic += arcLengthEstimate(chain, chain.breaks[k], chain.breaks[k + 1], 1e-12).length;
        EXPECT_TRUE(fast.converged) << i;
        EXPECT_NEAR(fast.length, generic, 1e-10 * generic) << i;
    }
}

TEST(ChainAnalysis, LengthAndCurvatureScaleWithTheModelAtAnyMagnitude) {
    // Scaling a chain by s multiplies its length by s and divides its
    // curvature by s, exactly up to rounding, from 1e-200 to 1e200, where
    // the squared speed and the curvature's numerator (|B'|^2 |B''|^2)
    // would underflow or overflow without normalising.
    Rng rng(3112);
    for (int i = 0; i < 40; ++i) {
        const BezierChain chain = randomCurvedChain(rng, i % 2 == 1);
        const double length = chainArcLength(chain, 1e-11);
        const ChainCurvatureMax k = chainMaxCurvature(chain);
        for (double s : {1e-200, 1e-80, 1e80, 1e200}) {
            BezierChain scaled = chain;
            for (BezierPiece& piece : scaled.pieces)
                for (Point3& p : piece.cp) p *= s;
            const ArcLengthEstimate l = chainArcLengthEstimate(scaled, 1e-11 * s);
            EXPECT_TRUE(l.converged) << i << " " << s;
            EXPECT_NEAR(l.length / s, length, 1e-9 * length) << i << " " << s;
            const ChainCurvatureMax ks = chainMaxCurvature(scaled);
            EXPECT_EQ(ks.cusp, k.cusp) << i << " " << s;
            if (!k.cusp) {
                EXPECT_NEAR(ks.curvature * s, k.curvature, 1e-9 * k.curvature) << i << " " << s;
            }
            EXPECT_NEAR(ks.u, k.u, 1e-9 * (1 + std::abs(k.u))) << i << " " << s;
        }
    }
}

TEST(ChainAnalysis, MaxCurvatureOfACircleIsOneOverR) {
    for (double r : {0.5, 1.0, 4.0}) {
        const BezierChain circle = oneQuarterArcChain(r, {1, 2, 0});
        const ChainCurvatureMax k = chainMaxCurvature(circle);
        EXPECT_FALSE(k.cusp);
        EXPECT_NEAR(k.curvature, 1.0 / r, 1e-9 / r) << r;
        EXPECT_NEAR(glm::length(k.position - Point3{1, 2, 0}), r, 1e-12 * r);
        EXPECT_LE(maxAbs(k.position - evalAt(circle, k.u)), 1e-12 * r);
        // Constant curvature: the first place it is reached, the start.
        EXPECT_EQ(k.u, circle.breaks.front()) << r;
    }
}

TEST(ChainAnalysis, MaxCurvatureOfAParabolaIsAtItsVertex) {
    // y = a x^2 on [-X, X]: the quadratic (-X, aX²), (0, -aX²), (X, aX²)
    // has x = X (2t - 1), y = a X² (1 - 2t)²; curvature 2a at the vertex t = 1/2.
    for (double a : {0.5, 1.0, 3.0}) {
        const double X = 1.5;
        BezierChain c{{{{{-X, a * X * X, 0}, {0, -a * X * X, 0}, {X, a * X * X, 0}}, {}}}, {2.0, 5.0}};
        const ChainCurvatureMax k = chainMaxCurvature(c);
        EXPECT_FALSE(k.cusp);
        EXPECT_NEAR(k.curvature, 2 * a, 1e-9 * a) << a;
        EXPECT_NEAR(k.u, 3.5, 1e-6) << a;
        EXPECT_LE(maxAbs(k.position), 1e-6) << a;
    }
    // Across two pieces the sharper one wins, and its position is reported.
    BezierChain two{{{{{-1, 1, 0}, {0, -1, 0}, {1, 1, 0}}, {}}, {{{1, 1, 0}, {2, -3, 0}, {3, 1, 0}}, {}}},
                    {0.0, 1.0, 2.0}};
    const ChainCurvatureMax k = chainMaxCurvature(two);
    EXPECT_NEAR(k.curvature, 4.0, 1e-9);  // y = 2 (x - 2)^2 - 1 has curvature 4
    EXPECT_NEAR(k.u, 1.5, 1e-6);
    EXPECT_LE(maxAbs(k.position - Point3{2, -1, 0}), 1e-6);
}

TEST(ChainAnalysis, ACuspIsFlagged) {
    // (0,0), (1,1), (0,1), (1,0): the inner points of an arch swapped.
    // B'(t) = 3 ((1-2t)^2, 1-2t): the speed vanishes at t = 1/2, B = (1/2, 3/4).
    BezierChain cusp{{{{{0, 0, 0}, {1, 1, 0}, {0, 1, 0}, {1, 0, 0}}, {}}}, {0.0, 1.0}};
    const ChainCurvatureMax k = chainMaxCurvature(cusp);
    EXPECT_TRUE(k.cusp);
    EXPECT_NEAR(k.u, 0.5, 1e-3);
    EXPECT_LE(maxAbs(k.position - Point3{0.5, 0.75, 0}), 1e-3);
    // The arch itself (the points in order) has none.
    BezierChain arch{{{{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}, {}}}, {0.0, 1.0}};
    EXPECT_FALSE(chainMaxCurvature(arch).cusp);
    // A cusp in the second piece wins over a sharp but regular first piece.
    BezierChain both{{{{{-1, 0, 0}, {-0.5, 50, 0}, {0, 0, 0}}, {}}, {{{0, 0, 0}, {1, 1, 0}, {0, 1, 0}, {1, 0, 0}}, {}}},
                     {0.0, 1.0, 2.0}};
    const ChainCurvatureMax kb = chainMaxCurvature(both);
    EXPECT_TRUE(kb.cusp);
    EXPECT_NEAR(kb.u, 1.5, 1e-3);
}

}  // namespace
}  // namespace swept
