// BezierChain: jets of polynomial and rational pieces against independent
// evaluations and finite differences.
#include "swept/curve/bezier_chain.h"

#include <gtest/gtest.h>

#include <cmath>

#include "swept/sampling/uniform_sampling.h"
#include "test_support.h"

namespace swept {
namespace {

using test::bernsteinPoint;
using test::Rng;

/// Up to four pieces of degrees 1..9, not joined, with weights in [0.2, 5]
/// when rational.
BezierChain randomChain(Rng& rng, bool rational) {
    test::RandomChainShape shape;
    shape.maxPieces = 4;
    shape.maxDegree = 9;
    shape.firstBreak = 5.0;
    shape.minGap = 0.1;
    shape.maxGap = 4.0;
    shape.joined = false;
    return test::randomChain(rng, rational, shape, [&] { return rng.point(-3, 3); });
}

double scaleOf(const BezierChain& c) {
    double m = 1.0;
    for (const auto& p : c.pieces)
        for (const auto& q : p.cp) m = std::max(m, maxAbs(q));
    return m;
}

TEST(BezierChain, PositionsAgreeWithTheBernsteinForm) {
    Rng rng(101);
    for (int i = 0; i < 500; ++i) {
        const BezierChain c = randomChain(rng, i % 2 == 1);
        for (std::size_t k = 0; k < c.pieceCount(); ++k)
            for (double t : {0.0, 0.1, 0.37, 0.5, 0.93, 1.0}) {
                const Point3 a = pieceJet(c, k, t).position;
                EXPECT_LE(maxAbs(a - bernsteinPoint(c.pieces[k], t)), 1e-13 * scaleOf(c));
            }
    }
}

TEST(BezierChain, DerivativesMatchFiniteDifferencesOfTheGlobalParameter) {
    Rng rng(102);
    for (int i = 0; i < 300; ++i) {
        const BezierChain c = randomChain(rng, i % 2 == 1);
        for (std::size_t k = 0; k < c.pieceCount(); ++k) {
            const double t = rng.uniform(0.2, 0.8);
            const double h = c.breaks[k + 1] - c.breaks[k];
            const double u = c.breaks[k] + t * h;
            const double du = 1e-4 * h;
            auto at = [&](double v) { return pieceJet(c, k, (v - c.breaks[k]) / h); };
            const Jet3 j = at(u), lo = at(u - du), hi = at(u + du);
            // Central differences: errors O(du^2) times the next derivative.
            const double tol = 1e-5 * scaleOf(c) * std::max(1.0, 1.0 / (h * h * h));
            EXPECT_LE(maxAbs(j.d1 - (hi.position - lo.position) / (2 * du)), tol * 10);
            EXPECT_LE(maxAbs(j.d2 - (hi.d1 - lo.d1) / (2 * du)), tol * 100 / h);
            EXPECT_LE(maxAbs(j.d3 - (hi.d2 - lo.d2) / (2 * du)), tol * 1000 / (h * h));
        }
    }
}

TEST(BezierChain, UnitWeightsGiveThePolynomialCurve) {
    Rng rng(103);
    for (int i = 0; i < 200; ++i) {
        BezierChain poly = randomChain(rng, false);
        BezierChain rat = poly;
        const double w = rng.uniform(0.1, 10.0);  // equal weights cancel
        for (auto& p : rat.pieces) p.weights.assign(p.cp.size(), w);
        for (std::size_t k = 0; k < poly.pieceCount(); ++k) {
            const double t = rng.uniform(0, 1);
            const Jet3 a = pieceJet(poly, k, t), b = pieceJet(rat, k, t);
            const double s = scaleOf(poly) / std::pow(poly.breaks[k + 1] - poly.breaks[k], 3) * 1e-11;
            EXPECT_LE(maxAbs(a.position - b.position), s);
            EXPECT_LE(maxAbs(a.d1 - b.d1), s);
            EXPECT_LE(maxAbs(a.d2 - b.d2), s);
            EXPECT_LE(maxAbs(a.d3 - b.d3), s);
        }
    }
}

TEST(BezierChain, RationalQuarterCircleIsExact) {
    // The quarter circle as a rational quadratic: weights 1, cos(45°), 1.
    BezierChain c;
    c.pieces.push_back({{{1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {1.0, std::sqrt(0.5), 1.0}});
    c.breaks = {0.0, 1.0};
    for (int i = 0; i <= 1000; ++i) {
        const Jet3 j = pieceJet(c, 0, i / 1000.0);
        EXPECT_NEAR(glm::length(j.position), 1.0, 1e-15);
        EXPECT_NEAR(glm::dot(j.position, j.d1), 0.0, 1e-14);  // tangent ⟂ radius
        // d/du |C|^2 = 0 twice: C·C'' = -|C'|^2.
        EXPECT_NEAR(glm::dot(j.position, j.d2), -glm::dot(j.d1, j.d1), 1e-13);
    }
}

TEST(BezierChain, LocatePicksTheFollowingPieceAtBreaks) {
    BezierChain c = bezierChainThrough(std::vector<Point3>{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}}, 2);
    ASSERT_EQ(c.pieceCount(), 2u);
    EXPECT_EQ(locate(c, 1.0).piece, 1u);
    EXPECT_EQ(locate(c, 1.0).t, 0.0);
    EXPECT_EQ(locate(c, 2.0).piece, 1u);
    EXPECT_EQ(locate(c, 2.0).t, 1.0);
    EXPECT_EQ(locate(c, -1.0).piece, 0u);
    EXPECT_EQ(locate(c, 0.25).t, 0.25);
    EXPECT_EQ(evalAt(c, 1.5), (Point3{3, 0, 0}));
    EXPECT_TRUE(bezierChainThrough(std::vector<Point3>(4, Point3{0.0}), 2).pieces.empty());
}

TEST(BezierChain, ChainOfAPiecewiseCubicSamplesLikeTheCourseSampler) {
    Rng rng(104);
    for (int i = 0; i < 100; ++i) {
        const std::vector<Point3> cp = test::randomPiecewisePoints(rng, 5, -2, 2);
        const PiecewiseCubic curve = *piecewiseBezier(cp);
        const BezierChain chain = chainOf(curve);
        const auto steps = static_cast<std::uint32_t>(rng.integer(1, 12));
        const auto a = sampleUniform(curve, steps);
        for (std::size_t s = 0; s < a.size(); ++s) {
            const Jet3 j = pieceJet(chain, std::min<std::size_t>(s / steps, chain.pieceCount() - 1),
                                    s == a.size() - 1 ? 1.0 : double(s % steps) / steps);
            EXPECT_LE(maxAbs(j.position - a[s].position), 1e-14);
            EXPECT_LE(maxAbs(j.d1 - a[s].d1), 1e-13);
            EXPECT_LE(maxAbs(j.d2 - a[s].d2), 1e-12);
        }
    }
}

}  // namespace
}  // namespace swept
