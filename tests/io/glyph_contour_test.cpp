// contourChain on hand-made contours: the cases a font's glyphs may or may
// not happen to hold (a contour starting off the curve, none on it, cubics).
#include "io/glyph_contour.h"

#include <gtest/gtest.h>

#include <vector>

namespace swept {
namespace {

using Kind = OutlinePoint::Kind;

constexpr OutlinePoint on(double x, double y) { return {x, y, Kind::On}; }
constexpr OutlinePoint conic(double x, double y) { return {x, y, Kind::Conic}; }
constexpr OutlinePoint cubic(double x, double y) { return {x, y, Kind::Cubic}; }

std::optional<BezierChain> chainOf(const std::vector<OutlinePoint>& points, const GlyphPlacement& place = {}) {
    return contourChain(Span<const OutlinePoint>(points.data(), points.size()), place);
}

/// The pieces' control points as (x, y) lists.
std::vector<std::vector<Point2>> piecesOf(const BezierChain& chain) {
    std::vector<std::vector<Point2>> pieces;
    for (const BezierPiece& piece : chain.pieces) {
        pieces.emplace_back();
        for (const Point3& p : piece.cp) pieces.back().push_back({p.x, p.y});
    }
    return pieces;
}

using Pieces = std::vector<std::vector<Point2>>;

TEST(Font, ContourRestoresTheImpliedMidpointAndClosesWithALine) {
    const auto chain = chainOf({on(0, 0), conic(10, 0), conic(10, 10), on(0, 10)});
    ASSERT_TRUE(chain);
    EXPECT_EQ(piecesOf(*chain), (Pieces{{{0, 0}, {10, 0}, {10, 5}}, {{10, 5}, {10, 10}, {0, 10}}, {{0, 10}, {0, 0}}}));
    EXPECT_EQ(chain->breaks, (std::vector<double>{0, 1, 2, 3}));
}

TEST(Font, ContourStartingOffTheCurveStartsAtItsFirstOnCurvePoint) {
    const auto chain = chainOf({conic(1, 0), on(2, 1), on(0, 1)});
    ASSERT_TRUE(chain);
    EXPECT_EQ(piecesOf(*chain), (Pieces{{{2, 1}, {0, 1}}, {{0, 1}, {1, 0}, {2, 1}}}));
}

TEST(Font, ContourWithNoOnCurvePointStartsBetweenItsLastAndFirst) {
    const auto chain = chainOf({conic(2, 0), conic(2, 2), conic(0, 2), conic(0, 0)});
    ASSERT_TRUE(chain);
    EXPECT_EQ(
        piecesOf(*chain),
        (Pieces{
            {{1, 0}, {2, 0}, {2, 1}}, {{2, 1}, {2, 2}, {1, 2}}, {{1, 2}, {0, 2}, {0, 1}}, {{0, 1}, {0, 0}, {1, 0}}}));
}

TEST(Font, ContourCubicsStayCubics) {
    const auto chain = chainOf({cubic(1, 1), on(0, 1), on(0, 0), cubic(1, 0)});
    ASSERT_TRUE(chain);
    EXPECT_EQ(piecesOf(*chain), (Pieces{{{0, 1}, {0, 0}}, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}}));
}

TEST(Font, ContourMidpointsAreTakenInFontUnitsThenPlaced) {
    const double third = 1.0 / 3.0;
    const GlyphPlacement place{3.0, -7.0, third};
    const auto chain = chainOf({on(0, 0), conic(1, 0), conic(2, 1)}, place);
    ASSERT_TRUE(chain);
    ASSERT_EQ(chain->pieces.size(), 2u);
    // The implied point (1.5, 0.5), exact in font units, placed as (origin + p) * scale.
    EXPECT_EQ(chain->pieces[0].cp[2], Point3((3.0 + 1.5) * third, (-7.0 + 0.5) * third, 0.0));
    EXPECT_EQ(chain->pieces[1].cp[0], chain->pieces[0].cp[2]);
    EXPECT_EQ(chain->pieces[1].cp[2], Point3(3.0 * third, -7.0 * third, 0.0));
}

TEST(Font, ContourLeavesOutZeroLengthLines) {
    const auto square = chainOf({on(0, 0), on(1, 0), on(1, 0), on(1, 1), on(0, 0)});
    ASSERT_TRUE(square);
    EXPECT_EQ(square->pieces.size(), 3u);
    const auto point = chainOf({on(5, 5)});
    ASSERT_TRUE(point);
    EXPECT_TRUE(point->pieces.empty());
}

TEST(Font, ContourOfMisplacedCubicPointsIsRefused) {
    EXPECT_FALSE(chainOf({on(0, 0), cubic(1, 0), on(1, 1)}));
    EXPECT_FALSE(chainOf({cubic(0, 0), cubic(1, 0), cubic(1, 1)}));
    EXPECT_FALSE(chainOf({on(0, 0), conic(1, 0), cubic(1, 1), on(0, 1)}));
}

}  // namespace
}  // namespace swept
