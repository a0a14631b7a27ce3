// Bounds on a Bézier piece's derivatives over a stretch of its parameter
// (curve/derivative_bounds.h), against the derivatives themselves at many
// points of random pieces (polynomial and rational, degrees 1 to 6), and
// for polynomial pieces their closeness on short stretches.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "swept/curve/bezier_chain.h"
#include "swept/curve/derivative_bounds.h"
#include "test_support.h"

namespace swept::test {
namespace {

BezierPiece randomPiece(Rng& rng, int degree, bool rational) {
    BezierPiece p;
    for (int i = 0; i <= degree; ++i) {
        p.cp.emplace_back(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
        if (rational) p.weights.push_back(rng.uniform(0.2, 3.0));
    }
    return p;
}

/// The largest |C^(k)| at 201 points of [t0, t1], and the least speed.
struct Observed {
    std::array<double, 4> at{};
    double leastSpeed = std::numeric_limits<double>::infinity();
};

Observed observed(const BezierPiece& piece, double t0, double t1) {
    BezierChain chain;
    chain.pieces = {piece};
    chain.breaks = {0.0, 1.0};
    Observed o;
    for (int i = 0; i <= 200; ++i) {
        const double t = t0 + (t1 - t0) * i / 200.0;
        const Jet3 j = pieceJet(chain, 0, t);
        const std::array<double, 4> v{glm::length(j.position), glm::length(j.d1), glm::length(j.d2), glm::length(j.d3)};
        for (int k = 0; k < 4; ++k) o.at[k] = std::max(o.at[k], v[k]);
        o.leastSpeed = std::min(o.leastSpeed, v[1]);
    }
    return o;
}

TEST(DerivativeBounds, BoundEveryDerivativeOfRandomPiecesOverRandomStretches) {
    Rng rng(20261225);
    for (int trial = 0; trial < 600; ++trial) {
        const int degree = 1 + trial % 6;
        const bool rational = trial % 2 == 1;
        const BezierPiece piece = randomPiece(rng, degree, rational);
        double t0 = rng.uniform(0, 1), t1 = rng.uniform(0, 1);
        if (t0 > t1) std::swap(t0, t1);
        if (trial % 5 == 0) t0 = 0.0, t1 = 1.0;
        if (!(t1 - t0 > 1e-3)) continue;
        const DerivativeBounds b = pieceDerivativeBounds(piece, t0, t1);
        const Observed o = observed(piece, t0, t1);
        for (int k = 0; k < 4; ++k) {
            const double tolerance = 1e-12 * std::max(1.0, o.at[k]);
            EXPECT_LE(o.at[k], b.at[k] + tolerance) << "trial " << trial << " k " << k;
            if (!rational && k > degree) {
                EXPECT_EQ(b.at[k], 0.0) << "trial " << trial << " k " << k;
            }
        }
        EXPECT_LE(b.leastSpeed, o.leastSpeed * (1.0 + 1e-12)) << "trial " << trial;
        EXPECT_GE(b.leastSpeed, 0.0);
    }
}

TEST(DerivativeBounds, AreCloseToTheDerivativesOnShortStretchesOfPolynomials) {
    // The hull of a stretch's differences shrinks onto the derivative as
    // the stretch does: within 5 % at a twentieth of the piece, and the
    // highest derivative (a constant) exactly.
    Rng rng(7);
    for (int trial = 0; trial < 200; ++trial) {
        const int degree = 2 + trial % 4;
        const BezierPiece piece = randomPiece(rng, degree, false);
        const double t0 = rng.uniform(0, 0.95), t1 = t0 + 0.05;
        const DerivativeBounds b = pieceDerivativeBounds(piece, t0, t1);
        const Observed o = observed(piece, t0, t1);
        for (int k = 0; k <= std::min(degree, 3); ++k) EXPECT_LE(b.at[k], 1.05 * o.at[k] + 1e-9) << trial << " " << k;
        if (degree <= 3) {
            EXPECT_NEAR(b.at[degree], o.at[degree], 1e-7 * o.at[degree]) << trial;
        }
        EXPECT_GE(b.leastSpeed, o.leastSpeed - 0.025 * b.at[2] - 1e-9) << trial;
    }
}

TEST(DerivativeBounds, AnEmptyStretchOrPieceBoundsNothing) {
    BezierPiece p;
    EXPECT_EQ(pieceDerivativeBounds(p, 0.0, 1.0).at[0], 0.0);
    p.cp = {Point3(1, 0, 0), Point3(3, 0, 0)};
    const DerivativeBounds b = pieceDerivativeBounds(p, 0.0, 1.0);
    EXPECT_NEAR(b.at[0], 3.0, 1e-13);
    EXPECT_NEAR(b.at[1], 2.0, 1e-13);
    EXPECT_NEAR(b.leastSpeed, 2.0, 1e-13);
    EXPECT_EQ(b.at[2], 0.0);
}

}  // namespace
}  // namespace swept::test
