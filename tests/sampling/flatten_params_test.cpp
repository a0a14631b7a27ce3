// flattenParams: the polyline of sampleChainAt stays within the tolerance of
// the chain both ways (curve to polyline and polyline to curve), measured
// densely with an independent evaluation; circleStepsWithin is the smallest
// step count within a tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "swept/sampling/chain_sampling.h"
#include "test_support.h"

namespace swept {
namespace {

using test::bernsteinPoint;
using test::distanceToSegment;
using test::Rng;

/// Joined pieces of degrees 1..7, in the plane or in space, at a random
/// scale and offset (the offset drawn with the first point), with weights
/// in [1/4, 4] when rational.
BezierChain randomChain(Rng& rng, bool rational, bool planar, double scale) {
    test::RandomChainShape shape;
    shape.minWeight = 0.25;
    shape.maxWeight = 4.0;
    std::optional<Point3> offset;
    return test::randomChain(rng, rational, shape, [&] {
        if (!offset) offset = rng.point(-2 * scale, 2 * scale);
        Point3 p = *offset + scale * rng.point(-1, 1);
        if (planar) p.z = 0.0;
        return p;
    });
}

/// Distance from p to the segments first .. last of the polyline (an upper
/// bound of its distance to the whole polyline).
double distanceToPolyline(const Point3& p, const std::vector<Point3>& poly, std::size_t first, std::size_t last) {
    double d = INFINITY;
    for (std::size_t i = first; i <= last && i + 1 < poly.size(); ++i)
        d = std::min(d, distanceToSegment(p, poly[i], poly[i + 1]));
    return d;
}

/// A dense sampling of the chain: its parameters u and points.
struct DenseCurve {
    std::vector<double> u;
    std::vector<Point3> points;
};
DenseCurve denseCurve(const BezierChain& chain) {
    constexpr int kPerPiece = 800;
    DenseCurve dense;
    for (std::size_t k = 0; k < chain.pieceCount(); ++k)
        for (int i = 0; i <= kPerPiece; ++i) {
            const double t = double(i) / kPerPiece;
            dense.u.push_back(chain.breaks[k] + t * (chain.breaks[k + 1] - chain.breaks[k]));
            dense.points.push_back(bernsteinPoint(chain.pieces[k], t));
        }
    return dense;
}

/// Distance from p to the arc of the piece on [t0, t1]: a fine grid, then
/// golden-section search on the cells beside the nearest grid point (an
/// upper bound of the distance to the curve, close to the distance to the arc).
double distanceToArc(const BezierPiece& piece, double t0, double t1, const Point3& p) {
    return test::minimumOnGrid([&](double t) { return glm::length(bernsteinPoint(piece, t) - p); }, t0, t1, 16, 45);
}

double sizeOf(const BezierChain& chain) {
    Point3 lo{INFINITY}, hi{-INFINITY};
    for (const BezierPiece& piece : chain.pieces)
        for (const Point3& p : piece.cp) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    return glm::length(hi - lo);
}

/// Checks flattenParams(chain, steps, tol): at least STEPS parameters per
/// piece, the equal steps among them, no more segments than
/// flattenedSegmentBound, and a polyline within tol of the chain both ways.
/// `magnitude` is the size of the coordinates (for the rounding allowance).
void checkFlattening(const BezierChain& chain, std::uint32_t steps, double tol, double magnitude) {
    const std::vector<std::vector<double>> params = flattenParams(chain, steps, tol);
    ASSERT_EQ(params.size(), chain.pieceCount());
    std::size_t segments = 0;
    for (const std::vector<double>& ts : params) {
        // At least STEPS per piece, starting at 0, increasing in [0, 1).
        ASSERT_GE(ts.size(), steps);
        EXPECT_EQ(ts.front(), 0.0);
        for (std::size_t s = 0; s + 1 < ts.size(); ++s) EXPECT_LT(ts[s], ts[s + 1]);
        EXPECT_LT(ts.back(), 1.0);
        // The equal steps are kept.
        for (std::uint32_t s = 0; s < steps; ++s)
            EXPECT_TRUE(std::find(ts.begin(), ts.end(), double(s) / steps) != ts.end()) << s;
        segments += ts.size();
    }
    EXPECT_LE(segments, flattenedSegmentBound(chain, steps, tol));

    const std::vector<CurveSample> samples = sampleChainAt(chain, params);
    ASSERT_EQ(samples.size(), segments + 1);
    std::vector<Point3> poly;
    for (const CurveSample& s : samples) poly.push_back(s.position);
    const double allowed = tol * (1 + 1e-9) + 1e-13 * magnitude;
    // Curve to polyline: each dense point against the segments near its
    // parameter.
    const DenseCurve dense = denseCurve(chain);
    double worst = 0.0;
    for (std::size_t d = 0; d < dense.points.size(); ++d) {
        const auto at = std::upper_bound(samples.begin(), samples.end(), dense.u[d],
                                         [](double u, const CurveSample& x) { return u < x.u; });
        const auto s = static_cast<std::size_t>(std::max<std::ptrdiff_t>(at - samples.begin() - 1, 0));
        worst = std::max(worst, distanceToPolyline(dense.points[d], poly, s < 2 ? 0 : s - 2, s + 2));
    }
    EXPECT_LE(worst, allowed) << "curve strays " << worst / tol << " tol from the polyline";
    // Polyline to curve: points along each segment against the arc between
    // its end samples (each segment lies within one piece).
    worst = 0.0;
    for (std::size_t s = 0; s + 1 < samples.size(); ++s) {
        std::size_t k = 0;
        while (k + 1 < chain.pieceCount() && samples[s].u >= chain.breaks[k + 1]) ++k;
        const double h = chain.breaks[k + 1] - chain.breaks[k];
        const double t0 = (samples[s].u - chain.breaks[k]) / h;
        const double t1 = std::min(1.0, (samples[s + 1].u - chain.breaks[k]) / h);
        ASSERT_LT(t0, t1) << s;
        for (double f : {0.0, 0.25, 0.5, 0.75})
            worst = std::max(worst, distanceToArc(chain.pieces[k], t0, t1, poly[s] + f * (poly[s + 1] - poly[s])));
    }
    EXPECT_LE(worst, allowed) << "polyline strays " << worst / tol << " tol from the curve";
}

TEST(FlattenParams, PolylineStaysWithinTheToleranceBothWays) {
    Rng rng(4101);
    for (int i = 0; i < 48; ++i) {
        const bool rational = i % 2 == 1, planar = i % 4 < 2;
        const double scale = std::pow(10.0, rng.uniform(-2, 3));
        const BezierChain chain = randomChain(rng, rational, planar, scale);
        const auto steps = static_cast<std::uint32_t>(rng.integer(1, 4));
        const double size = sizeOf(chain);
        for (double relative : {1e-2, 1e-3, 1e-4, 1e-5}) {
            SCOPED_TRACE("chain " + std::to_string(i) + (rational ? " rational" : "") + (planar ? " 2D" : " 3D") +
                         ", steps " + std::to_string(steps) + ", tol " + std::to_string(relative) + " of the size");
            checkFlattening(chain, steps, relative * size, 3 * scale);
        }
    }
}

TEST(FlattenParams, ExtremeWeightsAndCuspsStayWithinTheTolerance) {
    std::vector<BezierChain> chains;
    // Rational quadratics pulled hard toward and away from their middle point.
    for (double w : {40.0, 0.02}) chains.push_back({{{{{-1, 0, 0}, {0, 1, 0}, {1, 0, 0}}, {1.0, w, 1.0}}}, {0.0, 1.0}});
    // A rational quintic in space with weights spread over four decades.
    chains.push_back(
        {{{{{0, 0, 0}, {1, 2, 1}, {2, -1, 0}, {3, 3, -1}, {4, 0, 2}, {5, 1, 0}}, {1.0, 100.0, 0.01, 3.0, 0.1, 1.0}}},
         {0.0, 2.0}});
    // A cubic with a cusp, and one whose end handles vanish (zero speed there).
    chains.push_back({{{{{0, 0, 0}, {1, 1, 0}, {0, 1, 0}, {1, 0, 0}}, {}}}, {0.0, 1.0}});
    chains.push_back({{{{{0, 0, 0}, {0, 0, 0}, {1, 1, 0}, {1, 1, 0}}, {}}}, {0.0, 1.0}});
    // A septic that folds back on itself.
    chains.push_back(
        {{{{{0, 0, 0}, {3, 0, 0}, {-2, 1, 0}, {2, 2, 0}, {2, -2, 0}, {-2, -1, 0}, {3, 0, 0}, {0, 0, 0}}, {}}},
         {0.0, 1.0}});
    for (std::size_t i = 0; i < chains.size(); ++i)
        for (double tol : {1e-3, 1e-6})
            for (std::uint32_t steps : {1u, 3u}) {
                SCOPED_TRACE("chain " + std::to_string(i) + ", tol " + std::to_string(tol) + ", steps " +
                             std::to_string(steps));
                checkFlattening(chains[i], steps, tol, 5.0);
            }
}

TEST(FlattenParams, StraightPiecesGetOnlyTheirSteps) {
    // A line and a cubic on a line with evenly spaced points (a linear
    // parameterization): nothing bends, so only the STEPS samples remain.
    BezierChain chain;
    chain.pieces.push_back({{{0, 0, 0}, {2, 1, 0}}, {}});
    chain.pieces.push_back({{{2, 1, 0}, {4, 2, 0}, {6, 3, 0}, {8, 4, 0}}, {}});
    chain.breaks = {0.0, 1.0, 2.0};
    for (std::uint32_t steps : {1u, 3u}) {
        const auto params = flattenParams(chain, steps, 1e-6);
        EXPECT_EQ(params[0].size(), steps);
        EXPECT_EQ(params[1].size(), steps);
    }
}

TEST(FlattenParams, SmallerTolerancesNeedMoreSegments) {
    // The exact quarter circle: a polyline of n equal chords strays
    // r (1 - cos(π/(4n))), so about π/(4 sqrt(2 tol)) chords are the fewest.
    BezierChain quarter{{{{{1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {1.0, std::sqrt(0.5), 1.0}}}, {0.0, 1.0}};
    std::size_t previous = 0;
    for (double tol : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
        const std::size_t n = flattenParams(quarter, 1, tol).front().size();
        const double fewest = M_PI / 4 / std::sqrt(2 * tol);
        EXPECT_GE(static_cast<double>(n), std::floor(fewest)) << tol;
        EXPECT_LE(static_cast<double>(n), 4 * fewest + 2) << tol;  // hull subdivision, not optimal
        EXPECT_GT(n, previous);
        previous = n;
    }
}

/// 1 - cos(x) without cancellation.
double versine(double x) { return 2 * std::sin(0.5 * x) * std::sin(0.5 * x); }

TEST(CircleStepsWithin, IsTheSmallestCountWithinTheTolerance) {
    Rng rng(4102);
    for (int i = 0; i < 2000; ++i) {
        const double r = std::pow(10.0, rng.uniform(-3, 4)) * (i % 7 == 0 ? -1 : 1);
        const double tol = std::abs(r) * std::pow(10.0, rng.uniform(-8, 0.5));
        const auto steps = static_cast<std::uint32_t>(rng.integer(1, 64));
        const std::uint64_t n = circleStepsWithin(r, tol, steps);
        SCOPED_TRACE("r " + std::to_string(r) + " tol " + std::to_string(tol) + " steps " + std::to_string(steps));
        ASSERT_GE(n, steps);
        const double nd = static_cast<double>(n);
        EXPECT_LE(std::abs(r) * versine(M_PI / nd), tol * (1 + 1e-12));
        if (n > steps) {
            EXPECT_GT(std::abs(r) * versine(M_PI / (nd - 1)), tol * (1 - 1e-12));
        }
    }
}

TEST(CircleStepsWithin, KeepsStepsWhenTheyAlreadySuffice) {
    EXPECT_EQ(circleStepsWithin(1.0, 0.5, 16), 16u);  // 16 steps stray 0.019
    EXPECT_EQ(circleStepsWithin(1.0, 3.0, 1), 1u);    // even one step strays only 2
    EXPECT_EQ(circleStepsWithin(1.0, 1.0, 1), 2u);    // two steps stray exactly 1
    EXPECT_EQ(circleStepsWithin(2.0, 2.0 * versine(M_PI / 10), 3), 10u);
    EXPECT_EQ(circleStepsWithin(0.0, 1e-3, 5), 5u);  // a point
}

}  // namespace
}  // namespace swept
