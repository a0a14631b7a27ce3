#include "swept/view/de_casteljau.h"

#include <gtest/gtest.h>

#include <cmath>

#include "swept/scene/build.h"
#include "swept/scene/swp_parse.h"

#include <glm/glm.hpp>

#include "swept/curve/piecewise_cubic.h"
#include "test_support.h"

namespace swept {
namespace {

using test::Rng;

TEST(DeCasteljau, LevelsShrinkByOneAndEndOnTheCurve) {
    Rng rng(3);
    for (int trial = 0; trial < 100; ++trial) {
        const std::vector<Point3> cp{rng.point(-3, 3), rng.point(-3, 3), rng.point(-3, 3), rng.point(-3, 3)};
        const double t = rng.uniform(0, 1);
        const auto levels = deCasteljauLevels(cp, t);
        ASSERT_EQ(levels.size(), 4u);
        for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(levels[k].size(), 4 - k);
        for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(levels[0][i], cp[i]);
        const CubicBezier<Point3> b{{cp[0], cp[1], cp[2], cp[3]}};
        EXPECT_NEAR(glm::length(levels[3][0] - b.eval(t)), 0.0, 1e-12);
    }
}

TEST(DeCasteljau, EdgesOfTheTriangleAreTheHalves) {
    Rng rng(4);
    for (int trial = 0; trial < 100; ++trial) {
        const CubicBezier<Point3> b{{rng.point(-3, 3), rng.point(-3, 3), rng.point(-3, 3), rng.point(-3, 3)}};
        const double t = rng.uniform(0.05, 0.95);
        const auto levels = deCasteljauLevels(std::vector<Point3>(b.cp.begin(), b.cp.end()), t);
        const auto [left, right] = b.splitAt(t);
        for (std::size_t k = 0; k < 4; ++k) {
            EXPECT_NEAR(glm::length(levels[k].front() - left.cp[k]), 0.0, 1e-12);
            EXPECT_NEAR(glm::length(levels[3 - k].back() - right.cp[k]), 0.0, 1e-12);
        }
        // And the halves trace the curve: left(s) = B(t s), right(s) = B(t + (1 - t) s).
        for (double s : {0.0, 0.3, 0.7, 1.0}) {
            EXPECT_NEAR(glm::length(left.eval(s) - b.eval(t * s)), 0.0, 1e-12);
            EXPECT_NEAR(glm::length(right.eval(s) - b.eval(t + (1 - t) * s)), 0.0, 1e-12);
        }
    }
}

TEST(DeCasteljau, AnyDegreeMatchesBernstein) {
    // Degree 5 against the Bernstein sum with binomials 1 5 10 10 5 1.
    Rng rng(5);
    const double binom[] = {1, 5, 10, 10, 5, 1};
    std::vector<Point3> cp;
    for (int i = 0; i < 6; ++i) cp.push_back(rng.point(-1, 1));
    for (double t : {0.0, 0.2, 0.5, 0.9, 1.0}) {
        Point3 sum{0.0};
        for (int i = 0; i < 6; ++i) sum += binom[i] * std::pow(t, i) * std::pow(1 - t, 5 - i) * cp[std::size_t(i)];
        const auto levels = deCasteljauLevels(cp, t);
        ASSERT_EQ(levels.size(), 6u);
        EXPECT_NEAR(glm::length(levels.back()[0] - sum), 0.0, 1e-12);
    }
    EXPECT_TRUE(deCasteljauLevels(std::vector<Point3>{}, 0.5).empty());
}

TEST(DeCasteljau, PiecesOfCurveObjects) {
    SwpObject bez;
    bez.kind = ObjectKind::Bez2;
    for (int i = 0; i < 7; ++i) bez.points.push_back({double(i), double(i * i), 0.0});
    EXPECT_EQ(bezierPieceCount(bez), 2u);
    const auto second = bezierPiece(bez, 1);
    ASSERT_TRUE(second);
    for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(second->cp[k], bez.points[3 + k]);
    EXPECT_FALSE(bezierPiece(bez, 2));

    SwpObject bsp = bez;
    bsp.kind = ObjectKind::Bsp3;
    EXPECT_EQ(bezierPieceCount(bsp), 4u);
    const auto spline = uniformCubicBSpline(bsp.points);
    ASSERT_TRUE(spline);
    for (std::size_t j = 0; j < 4; ++j) {
        const auto piece = bezierPiece(bsp, j);
        ASSERT_TRUE(piece);
        const auto levels = deCasteljauLevels(piece->cp, 0.25);
        EXPECT_NEAR(glm::length(levels.back()[0] - spline->eval(double(j) + 0.25)), 0.0, 1e-12);
    }
    SwpObject circ;
    circ.kind = ObjectKind::Circ;
    EXPECT_EQ(bezierPieceCount(circ), 0u);
}

TEST(DeCasteljau, PiecesOfEveryCurveKindEndOnTheCurve) {
    const ParseResult r = parseSwp(
        "bezier3 a 4 4 5 [0 0 0] [1 2 0] [2 2 1] [3 0 1] [4 1 0]\n"
        "nurbs2 b 4 2 5 [1 0] [1 1] [0 1] [-1 1] [-1 0] weights=1,0.7,1,0.7,1\n"
        "catmull3 c 4 4 [0 0 0] [1 1 0] [2 0 1] [3 1 1]\n",
        "k.swp");
    ASSERT_TRUE(r.model);
    for (const SwpObject& o : r.model->objects) {
        const BezierChain chain = chainOfObject(o);
        ASSERT_EQ(bezierPieceCount(o), chain.pieceCount()) << labelOf(o);
        for (std::size_t k = 0; k < chain.pieceCount(); ++k) {
            const auto piece = bezierPiece(o, k);
            ASSERT_TRUE(piece);
            for (double t : {0.0, 0.3, 0.8, 1.0}) {
                const auto levels = deCasteljauLevels(piece->cp, piece->weights, t);
                ASSERT_EQ(levels.size(), piece->cp.size());
                EXPECT_NEAR(glm::length(levels.back()[0] - pieceJet(chain, k, t).position), 0.0, 1e-12) << labelOf(o);
            }
        }
        EXPECT_FALSE(bezierPiece(o, chain.pieceCount()));
    }
}

TEST(DeCasteljau, RationalLevelsAreProjectedHomogeneousLevels) {
    // The quarter circle: every level's last point is on the circle, and the
    // intermediate points are the rational algorithm's, not the polynomial's.
    const std::vector<Point3> cp{{1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    const std::vector<double> w{1.0, std::sqrt(0.5), 1.0};
    for (double t : {0.1, 0.5, 0.9}) {
        const auto levels = deCasteljauLevels(cp, w, t);
        ASSERT_EQ(levels.size(), 3u);
        EXPECT_EQ(levels[0], cp);
        EXPECT_NEAR(glm::length(levels[2][0]), 1.0, 1e-15);
        const auto plain = deCasteljauLevels(cp, t);
        EXPECT_GT(glm::length(levels[2][0] - plain[2][0]), 1e-3);
    }
    EXPECT_EQ(deCasteljauLevels(cp, std::vector<double>{}, 0.5), deCasteljauLevels(cp, 0.5));
}

}  // namespace
}  // namespace swept
