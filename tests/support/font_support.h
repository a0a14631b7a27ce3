// Helpers of the font tests: the font they read and what they measure on
// outlines.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "swept/io/font.h"
#include "swept/surface/cap.h"

namespace swept::test {

/// DejaVu Sans as Debian's fonts-dejavu-core installs it.
inline const std::string kDejaVuSans = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// Skips the current test when DejaVu Sans is not installed.
#define SWEPT_REQUIRE_DEJAVU()                                  \
    if (!::swept::test::fileExists(::swept::test::kDejaVuSans)) \
    GTEST_SKIP() << "DejaVu Sans not found at " << ::swept::test::kDejaVuSans << " (fonts-dejavu-core)"

/// FreeSerif as Debian's fonts-freefont-otf installs it: CFF outlines.
inline const std::string kFreeSerif = "/usr/share/fonts/opentype/freefont/FreeSerif.otf";

/// Skips the current test when FreeSerif is not installed.
#define SWEPT_REQUIRE_FREESERIF()                              \
    if (!::swept::test::fileExists(::swept::test::kFreeSerif)) \
    GTEST_SKIP() << "FreeSerif not found at " << ::swept::test::kFreeSerif << " (fonts-freefont-otf)"

/// The outline of a text in DejaVu Sans; fails the test when there is none.
inline TextOutline dejaVuOutline(const std::string& text, const TextOptions& options = {}) {
    Expected<TextOutline> outline = outlineText(text, kDejaVuSans, options);
    EXPECT_TRUE(outline.ok()) << (outline.ok() ? "" : outline.error().message);
    return outline.ok() ? *outline : TextOutline{};
}

/// The signed area of a closed path (positive when counter-clockwise), from
/// 32 points on each piece: enough for its sign and a few digits.
inline double pathArea(const FigurePath& path) {
    std::vector<Point2> points;
    for (const BezierPiece& piece : path.chain.pieces)
        for (int k = 0; k < 32; ++k) {
            const Point3 p = piece.eval(k / 32.0);
            points.push_back({p.x, p.y});
        }
    return signedArea(Span<const Point2>(points.data(), points.size()));
}

}  // namespace swept::test
