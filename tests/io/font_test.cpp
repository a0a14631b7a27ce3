#include "swept/io/font.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "font_support.h"
#include "test_support.h"

namespace swept {
namespace {

using test::dejaVuOutline;
using test::kDejaVuSans;
using test::pathArea;

/// Every control point of the figure, in order.
std::vector<Point3> controlPoints(const Figure& figure) {
    std::vector<Point3> points;
    for (const FigurePath& path : figure.paths)
        for (const BezierPiece& piece : path.chain.pieces)
            points.insert(points.end(), piece.cp.begin(), piece.cp.end());
    return points;
}

TEST(Font, GlyphContoursAreClosedChainsOfTheFontsQuadratics) {
    SWEPT_REQUIRE_DEJAVU();
    for (const std::string text : {"g", "&", "@", "B", "8", "o"}) {
        SCOPED_TRACE(text);
        const TextOutline outline = dejaVuOutline(text);
        EXPECT_EQ(outline.glyphs, 1u);
        EXPECT_TRUE(outline.missing.empty());
        EXPECT_EQ(outline.figure.name, text);
        EXPECT_EQ(outline.figure.rule, FillRule::NonZero);
        ASSERT_FALSE(outline.figure.paths.empty());
        EXPECT_EQ(outline.contours, outline.figure.paths.size());
        std::size_t pieces = 0;
        for (const FigurePath& path : outline.figure.paths) {
            EXPECT_TRUE(path.closed);
            const BezierChain& chain = path.chain;
            ASSERT_FALSE(chain.pieces.empty());
            ASSERT_EQ(chain.breaks.size(), chain.pieces.size() + 1);
            for (std::size_t k = 0; k < chain.pieces.size(); ++k) {
                EXPECT_EQ(chain.breaks[k], static_cast<double>(k));
                const BezierPiece& piece = chain.pieces[k];
                EXPECT_TRUE(piece.degree() == 1 || piece.degree() == 2) << "TrueType has lines and quadratics only";
                EXPECT_FALSE(piece.rational());
                EXPECT_NE(piece.cp.front(), piece.cp.back()) << "no piece of zero length";
                const BezierPiece& next = chain.pieces[(k + 1) % chain.pieces.size()];
                EXPECT_EQ(piece.cp.back(), next.cp.front()) << "piece " << k << " meets the next exactly";
                for (const Point3& p : piece.cp) EXPECT_EQ(p.z, 0.0);
            }
            pieces += chain.pieces.size();
        }
        EXPECT_EQ(outline.segmentsByDegree[0], 0u);
        EXPECT_EQ(outline.segmentsByDegree[3], 0u);
        EXPECT_EQ(outline.segmentsByDegree[1] + outline.segmentsByDegree[2], pieces);
        EXPECT_GT(outline.segmentsByDegree[2], 0u);
    }
}

TEST(Font, ContourCountsOfLettersWithHoles) {
    SWEPT_REQUIRE_DEJAVU();
    EXPECT_EQ(dejaVuOutline("B").contours, 3u);
    EXPECT_EQ(dejaVuOutline("o").contours, 2u);
    EXPECT_EQ(dejaVuOutline("8").contours, 3u);
    EXPECT_EQ(dejaVuOutline("l").contours, 1u);
}

TEST(Font, HolesWindAgainstTheOuterContourUnderTheNonZeroRule) {
    SWEPT_REQUIRE_DEJAVU();
    for (const std::string text : {"o", "B", "8"}) {
        SCOPED_TRACE(text);
        const TextOutline o = dejaVuOutline(text);
        ASSERT_GE(o.figure.paths.size(), 2u);
        EXPECT_EQ(o.figure.rule, FillRule::NonZero);
        // TrueType: the outer contour (the largest) clockwise, the holes counter-clockwise.
        std::size_t outer = 0;
        for (std::size_t k = 0; k < o.figure.paths.size(); ++k)
            if (std::abs(pathArea(o.figure.paths[k])) > std::abs(pathArea(o.figure.paths[outer]))) outer = k;
        EXPECT_LT(pathArea(o.figure.paths[outer]), 0.0);
        for (std::size_t k = 0; k < o.figure.paths.size(); ++k)
            if (k != outer) {
                EXPECT_GT(pathArea(o.figure.paths[k]), 0.0) << "contour " << k;
            }
    }
}

TEST(Text, KerningNarrowsTheAVPair) {
    SWEPT_REQUIRE_DEJAVU();
    const TextOutline av = dejaVuOutline("AV"), a = dejaVuOutline("A"), v = dejaVuOutline("V");
    ASSERT_EQ(av.lineWidths.size(), 1u);
    EXPECT_EQ(av.glyphs, 2u);
    EXPECT_LT(av.lineWidths[0], a.lineWidths[0] + v.lineWidths[0]);
    // A's contours come first and stand where A alone does.
    ASSERT_EQ(av.contours, a.contours + v.contours);
    for (std::size_t k = 0; k < a.contours; ++k)
        EXPECT_EQ(av.figure.paths[k].chain.pieces.front().cp, a.figure.paths[k].chain.pieces.front().cp);
}

TEST(Text, TheFiLigatureIsOneGlyph) {
    SWEPT_REQUIRE_DEJAVU();
    EXPECT_EQ(dejaVuOutline("fi").glyphs, 1u);
    EXPECT_EQ(dejaVuOutline("fx").glyphs, 2u);
}

TEST(Text, RightToLeftTextIsPlacedInVisualOrder) {
    SWEPT_REQUIRE_DEJAVU();
    const std::string alef = "\u05D0", bet = "\u05D1";
    const TextOutline word = dejaVuOutline(alef + bet);  // read right to left: bet stands at the left
    const TextOutline first = dejaVuOutline(bet);
    ASSERT_EQ(word.glyphs, 2u);
    ASSERT_GE(word.contours, first.contours);
    for (std::size_t k = 0; k < first.contours; ++k)
        EXPECT_EQ(word.figure.paths[k].chain.pieces.front().cp, first.figure.paths[k].chain.pieces.front().cp);
}

TEST(Text, AMissingCharacterIsListedAndDrawnAsNotdef) {
    SWEPT_REQUIRE_DEJAVU();
    const TextOutline text = dejaVuOutline("a\u4E2Db\u4E2D");
    EXPECT_EQ(text.glyphs, 4u);
    ASSERT_EQ(text.missing.size(), 1u);
    EXPECT_EQ(text.missing[0], "U+4E2D \u4E2D");
    // Another missing character draws the same .notdef glyph.
    const TextOutline zhong = dejaVuOutline("\u4E2D"), ding = dejaVuOutline("\u4E01");
    // DejaVu Sans's .notdef: a rectangle with a rectangular hole.
    EXPECT_EQ(zhong.contours, 2u);
    EXPECT_EQ(zhong.segmentsByDegree[1], 8u);
    EXPECT_EQ(zhong.segmentsByDegree[2], 0u);
    EXPECT_EQ(controlPoints(zhong.figure), controlPoints(ding.figure));
    EXPECT_EQ(ding.missing, std::vector<std::string>{"U+4E01 \u4E01"});
    // A byte that is not UTF-8 becomes U+FFFD, which DejaVu Sans draws.
    const TextOutline invalid = dejaVuOutline("\xFF");
    EXPECT_EQ(invalid.glyphs, 1u);
    EXPECT_TRUE(invalid.missing.empty());
}

TEST(Text, SizeScalesEveryCoordinate) {
    SWEPT_REQUIRE_DEJAVU();
    const std::vector<Point3> unit = controlPoints(dejaVuOutline("g&B").figure);
    TextOptions options;
    options.size = 8.0;  // a power of two: exactly
    const std::vector<Point3> eight = controlPoints(dejaVuOutline("g&B", options).figure);
    options.size = 3.7;
    const std::vector<Point3> other = controlPoints(dejaVuOutline("g&B", options).figure);
    ASSERT_EQ(unit.size(), eight.size());
    ASSERT_EQ(unit.size(), other.size());
    for (std::size_t k = 0; k < unit.size(); ++k) {
        EXPECT_EQ(eight[k], 8.0 * unit[k]);
        EXPECT_NEAR(other[k].x, 3.7 * unit[k].x, 1e-14);
        EXPECT_NEAR(other[k].y, 3.7 * unit[k].y, 1e-14);
    }
}

TEST(Text, AlignmentShiftsEachLineByItsWidth) {
    SWEPT_REQUIRE_DEJAVU();
    const TextOutline left = dejaVuOutline("Wo");
    TextOptions options;
    options.align = TextOptions::Align::Center;
    const TextOutline center = dejaVuOutline("Wo", options);
    options.align = TextOptions::Align::Right;
    const TextOutline right = dejaVuOutline("Wo", options);
    const double w = left.lineWidths[0];
    EXPECT_GT(w, 0.0);
    const std::vector<Point3> l = controlPoints(left.figure), c = controlPoints(center.figure),
                              r = controlPoints(right.figure);
    ASSERT_EQ(l.size(), c.size());
    ASSERT_EQ(l.size(), r.size());
    for (std::size_t k = 0; k < l.size(); ++k) {
        EXPECT_NEAR(c[k].x, l[k].x - w / 2, 1e-15);
        EXPECT_NEAR(r[k].x, l[k].x - w, 1e-15);
        EXPECT_EQ(c[k].y, l[k].y);
        EXPECT_EQ(r[k].y, l[k].y);
    }
}

TEST(Text, LinesStepDownByTheLineSpacing) {
    SWEPT_REQUIRE_DEJAVU();
    TextOptions options;
    options.size = 2.0;
    options.lineSpacing = 1.5;
    const TextOutline one = dejaVuOutline("o", options), three = dejaVuOutline("o\no\r\no", options);
    EXPECT_EQ(three.glyphs, 3u);
    EXPECT_EQ(three.lineWidths.size(), 3u);
    const std::vector<Point3> p = controlPoints(one.figure), q = controlPoints(three.figure);
    ASSERT_EQ(q.size(), 3 * p.size());
    for (std::size_t line = 0; line < 3; ++line)
        for (std::size_t k = 0; k < p.size(); ++k) {
            EXPECT_EQ(q[line * p.size() + k].x, p[k].x);
            EXPECT_NEAR(q[line * p.size() + k].y, p[k].y - 3.0 * static_cast<double>(line), 1e-14);
        }
}

TEST(Text, SpacingAddsToTheAdvanceBetweenGlyphs) {
    SWEPT_REQUIRE_DEJAVU();
    TextOptions options;
    options.spacing = 0.25;
    const TextOutline tight = dejaVuOutline("oo"), spaced = dejaVuOutline("oo", options);
    EXPECT_NEAR(spaced.lineWidths[0], tight.lineWidths[0] + 0.25, 1e-15);
    const std::vector<Point3> a = controlPoints(tight.figure), b = controlPoints(spaced.figure);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(b[k].x, a[k].x + (k < a.size() / 2 ? 0.0 : 0.25), 1e-15);
}

TEST(Text, ErrorsNameTheFontAndTheCause) {
    const std::string dir = test::makeTempDir();
    const std::string notAFont = test::writeFile(dir, "notes.ttf", "this is not a font\n");
    Expected<TextOutline> bad = outlineText("a", notAFont);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("'" + notAFont + "'"), std::string::npos) << bad.error().message;
    EXPECT_EQ(bad.error().message, "cannot read font '" + notAFont + "': FreeType: unknown file format");

    Expected<TextOutline> absent = outlineText("a", dir + "/absent.ttf");
    ASSERT_FALSE(absent.ok());
    EXPECT_NE(absent.error().message.find("No such file or directory"), std::string::npos);

    SWEPT_REQUIRE_DEJAVU();
    Expected<TextOutline> empty = outlineText("", kDejaVuSans);
    ASSERT_FALSE(empty.ok());
    EXPECT_NE(empty.error().message.find("the text is empty"), std::string::npos);
    TextOptions options;
    options.size = 0.0;
    EXPECT_FALSE(outlineText("a", kDejaVuSans, options).ok());
    options.size = 1.0;
    options.spacing = NAN;
    EXPECT_FALSE(outlineText("a", kDejaVuSans, options).ok());
}

TEST(Font, FindsAFileByPathOrByName) {
    SWEPT_REQUIRE_DEJAVU();
    const Expected<FontFile> byPath = findFont(kDejaVuSans);
    ASSERT_TRUE(byPath.ok());
    EXPECT_EQ(byPath->path, kDejaVuSans);
    EXPECT_TRUE(byPath->warnings.empty());

    const Expected<FontFile> byName = findFont("DejaVu Sans");
    ASSERT_TRUE(byName.ok()) << byName.error().message;
    EXPECT_EQ(byName->family, "DejaVu Sans");
    EXPECT_TRUE(byName->warnings.empty());
    EXPECT_EQ(byName->path.substr(byName->path.rfind('/') + 1), "DejaVuSans.ttf");

    const Expected<FontFile> bold = findFont("DejaVu Sans:bold");
    ASSERT_TRUE(bold.ok());
    EXPECT_EQ(bold->path.substr(bold->path.rfind('/') + 1), "DejaVuSans-Bold.ttf");

    const Expected<FontFile> generic = findFont("sans");
    ASSERT_TRUE(generic.ok());
    EXPECT_TRUE(generic->warnings.empty()) << generic->warnings.front();
    EXPECT_TRUE(outlineText("a", generic->path).ok());
}

TEST(Font, AFallbackIsReportedAndAMissingPathIsAnError) {
    const Expected<FontFile> fallback = findFont("No Such Family Swept");
    ASSERT_TRUE(fallback.ok()) << "fontconfig falls back to some font";
    ASSERT_EQ(fallback->warnings.size(), 1u);
    EXPECT_NE(fallback->warnings[0].find("'No Such Family Swept'"), std::string::npos) << fallback->warnings[0];
    EXPECT_NE(fallback->warnings[0].find("'" + fallback->family + "'"), std::string::npos) << fallback->warnings[0];

    const Expected<FontFile> absent = findFont("/no/such/font.ttf");
    ASSERT_FALSE(absent.ok());
    EXPECT_NE(absent.error().message.find("'/no/such/font.ttf'"), std::string::npos);
    EXPECT_FALSE(findFont("").ok());
}

}  // namespace
}  // namespace swept
