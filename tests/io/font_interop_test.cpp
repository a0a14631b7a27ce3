// swept's outlines against opentype.js's (tests/interop/font_outlines.mjs),
// a reader written apart from FreeType and HarfBuzz: the same pieces, point
// for point. Skipped without node or the package, unless
// SWEPT_REQUIRE_INTEROP=1 asks for it (then their absence fails).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "font_support.h"
#include "swept/io/font.h"
#include "test_support.h"

namespace swept {
namespace {

/// A contour as its pieces' control points, in the plane.
using Contour = std::vector<std::vector<Point2>>;

/// What opentype.js read: the glyphs it shaped and its contours.
struct OracleOutline {
    std::vector<unsigned> glyphs;
    std::vector<Contour> contours;
};

/// opentype.js's outlines of ASCII texts (no quotes or blanks) at this
/// size, one node run for all, their zero-length lines left out as swept
/// leaves them out, every contour closed.
std::optional<std::vector<OracleOutline>> opentypeOutlines(const std::string& font,
                                                           const std::vector<std::string>& texts, double size) {
    const std::string script = std::string(SWEPT_SOURCE_DIR) + "/tests/interop/font_outlines.mjs";
    std::ostringstream command;
    command.precision(17);
    command << "node '" << script << "' '" << font << "' " << size;
    for (const std::string& text : texts) command << " '" << text << "'";
    const std::optional<std::string> out = test::commandOutput(command.str());
    if (!out) return std::nullopt;
    std::vector<OracleOutline> outlines;
    std::istringstream lines(*out);
    std::string line;
    Point2 start{0.0}, current{0.0};
    auto add = [&](std::vector<Point2> piece) {
        if (piece.size() == 2 && piece[0] == piece[1]) return;
        outlines.back().contours.back().push_back(piece);
        current = piece.back();
    };
    // A font's contours are closed: where the reader ends one without a Z
    // (opentype.js's CFF paths), the line back to its start closes it.
    const auto close = [&] {
        if (!outlines.empty() && !outlines.back().contours.empty() && current != start) add({current, start});
    };
    while (std::getline(lines, line)) {
        std::istringstream in(line);
        std::string op;
        in >> op;
        if (op == "text" || op == "M") close();
        if (op == "text") {
            outlines.emplace_back();
            continue;
        }
        std::vector<double> v;
        for (double x; in >> x;) v.push_back(x);
        const bool inText = !outlines.empty(), inContour = inText && !outlines.back().contours.empty();
        if (op == "glyphs" && inText) {
            for (const double g : v) outlines.back().glyphs.push_back(static_cast<unsigned>(g));
        } else if (op == "M" && v.size() == 2 && inText) {
            outlines.back().contours.emplace_back();
            start = current = {v[0], v[1]};
        } else if (op == "L" && v.size() == 2 && inContour) {
            add({current, {v[0], v[1]}});
        } else if (op == "Q" && v.size() == 4 && inContour) {
            add({current, {v[0], v[1]}, {v[2], v[3]}});
        } else if (op == "C" && v.size() == 6 && inContour) {
            add({current, {v[0], v[1]}, {v[2], v[3]}, {v[4], v[5]}});
        } else if (op == "Z" && inContour) {
            add({current, start});
        } else {
            ADD_FAILURE() << "unexpected line from font_outlines.mjs: " << line;
            return std::nullopt;
        }
    }
    close();
    if (outlines.size() != texts.size()) return std::nullopt;
    return outlines;
}

Contour contourOf(const FigurePath& path) {
    Contour contour;
    for (const BezierPiece& piece : path.chain.pieces) {
        contour.emplace_back();
        for (const Point3& p : piece.cp) contour.back().push_back({p.x, p.y});
    }
    return contour;
}

/// The largest distance between matching control points of the two
/// contours, the oracle's turned to start where swept's does; infinite if
/// they do not have the same pieces.
double contourDistance(const Contour& swept, const Contour& oracle) {
    double best = INFINITY;
    if (swept.size() != oracle.size()) return best;
    for (std::size_t r = 0; r < oracle.size(); ++r) {
        double worst = 0.0;
        for (std::size_t k = 0; k < swept.size() && worst < best; ++k) {
            const std::vector<Point2>& a = swept[k];
            const std::vector<Point2>& b = oracle[(k + r) % oracle.size()];
            if (a.size() != b.size()) worst = INFINITY;
            for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
                worst = std::max(worst, glm::length(a[i] - b[i]));
        }
        best = std::min(best, worst);
    }
    return best;
}

TEST(Text, OutlinesMatchOpentypeJsPointForPoint) {
    SWEPT_REQUIRE_DEJAVU();
    SWEPT_REQUIRE_NODE_PACKAGE("opentype.js", "2.0.0");
    const std::vector<std::string> texts = {"g", "&", "@", "B", "8", "o", "AV", "fi", "office"};
    for (const double size : {1.0, 72.0}) {
        const std::optional<std::vector<OracleOutline>> theirs = opentypeOutlines(test::kDejaVuSans, texts, size);
        ASSERT_TRUE(theirs.has_value()) << "font_outlines.mjs failed";
        for (std::size_t t = 0; t < texts.size(); ++t) {
            SCOPED_TRACE(texts[t] + " at size " + std::to_string(size));
            TextOptions options;
            options.size = size;
            const TextOutline ours = test::dejaVuOutline(texts[t], options);
            const OracleOutline& oracle = (*theirs)[t];
            ASSERT_EQ(oracle.glyphs.size(), ours.glyphs) << "the two shape the text into as many glyphs";
            ASSERT_EQ(oracle.contours.size(), ours.figure.paths.size());
            for (std::size_t c = 0; c < ours.figure.paths.size(); ++c)
                EXPECT_LE(contourDistance(contourOf(ours.figure.paths[c]), oracle.contours[c]), 1e-9 * size)
                    << "contour " << c;
        }
    }
}

TEST(Text, CffOutlinesMatchOpentypeJsPointForPoint) {
    // FreeSerif (fonts-freefont-otf) is an OpenType font with CFF outlines:
    // cubics, kept as cubics, and outer contours counter-clockwise.
    SWEPT_REQUIRE_FREESERIF();
    SWEPT_REQUIRE_NODE_PACKAGE("opentype.js", "2.0.0");
    const std::vector<std::string> texts = {"g", "&", "@", "B", "8", "o", "S"};
    const std::optional<std::vector<OracleOutline>> theirs = opentypeOutlines(test::kFreeSerif, texts, 10.0);
    ASSERT_TRUE(theirs.has_value()) << "font_outlines.mjs failed";
    std::size_t cubics = 0;
    for (std::size_t t = 0; t < texts.size(); ++t) {
        SCOPED_TRACE(texts[t]);
        TextOptions options;
        options.size = 10.0;
        Expected<TextOutline> ours = outlineText(texts[t], test::kFreeSerif, options);
        ASSERT_TRUE(ours.ok()) << ours.error().message;
        cubics += ours->segmentsByDegree[3];
        EXPECT_EQ(ours->segmentsByDegree[2], 0u) << "CFF has no quadratics";
        const OracleOutline& oracle = (*theirs)[t];
        ASSERT_EQ(oracle.glyphs.size(), ours->glyphs);
        ASSERT_EQ(oracle.contours.size(), ours->figure.paths.size());
        for (std::size_t c = 0; c < ours->figure.paths.size(); ++c)
            EXPECT_LE(contourDistance(contourOf(ours->figure.paths[c]), oracle.contours[c]), 1e-9 * 10.0)
                << "contour " << c;
    }
    EXPECT_GT(cubics, 20u);
}

}  // namespace
}  // namespace swept
