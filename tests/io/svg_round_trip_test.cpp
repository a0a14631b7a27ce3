// What `swept svg` writes, read back by swept's own SVG reader, is the
// model's curves: every point of each read-back path within the writer's
// rounding of the curve it drew (a twentieth of the tolerance, in x and y)
// where SVG has the command (lines, quadratics, cubics, arcs of circles and
// ellipses), within the tolerance where the writer drew a polyline (higher
// degrees, hyperbolic arcs), and every point of each curve as near the path.
// GCC 12 warns, wrongly, that std::regex's std::function members may be
// used uninitialized when it is built with the sanitizers (-O2 and -Werror
// make that a failed build): the warning is off for this file alone.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>

#include "swept/io.h"
#include "swept/io/svg.h"
#include "swept/io/svg_read.h"
#include "test_support.h"

namespace swept::test {
namespace {

/// Where writeSvg's document puts the model: the reader maps the view box
/// onto the width and height (xMidYMid meet) and flips y back, so a model
/// point (x, y) reads as (s x + tx, s y - ty).
struct Placement {
    double s = 1.0, tx = 0.0, ty = 0.0;
    [[nodiscard]] Point3 toModel(const Point3& read) const { return {(read.x - tx) / s, (read.y + ty) / s, 0.0}; }
};

Placement placementOf(const std::string& doc) {
    std::smatch m;
    const std::regex size(
        R"re(width="([0-9.]+)px" height="([0-9.]+)px" viewBox="([-0-9.e]+) ([-0-9.e]+) ([-0-9.e]+) ([-0-9.e]+)")re");
    EXPECT_TRUE(std::regex_search(doc, m, size)) << doc.substr(0, 300);
    if (m.empty()) return {};
    const double width = std::stod(m[1]), height = std::stod(m[2]);
    const double vx = std::stod(m[3]), vy = std::stod(m[4]), vw = std::stod(m[5]), vh = std::stod(m[6]);
    Placement p;
    p.s = std::min(width / vw, height / vh);
    p.tx = (width - p.s * vw) / 2 - p.s * vx;
    p.ty = (height - p.s * vh) / 2 - p.s * vy;
    return p;
}

/// The distance from p to the chain, by a grid and refinement on each piece.
double distanceToChain(const BezierChain& chain, const Point3& p) {
    double best = 1e300;
    for (std::size_t k = 0; k < chain.pieceCount(); ++k)
        best = std::min(best, minimumOnGrid([&](double t) { return glm::length(pieceJet(chain, k, t).position - p); },
                                            0.0, 1.0, 400, 40));
    return best;
}

bool hasSvgCommands(const BezierChain& chain) {
    for (const BezierPiece& piece : chain.pieces) {
        if (piece.degree() > 3) return false;
        if (piece.rational() &&
            !(piece.degree() == 2 && piece.weights[1] < std::sqrt(piece.weights[0] * piece.weights[2])))
            return false;
    }
    return true;
}

TEST(SvgRoundTrip, SweptsOwnDrawingReadsBackAsTheSameCurves) {
    int exact = 0, flattened = 0;
    // Besides the examples, what SVG has no command for: a quartic, a
    // hyperbolic conic, and an ellipse's arc (a conic below weight 1).
    const std::string drawnApart =
        "bezier2 quartic 8 4 5 [0 0] [1 2] [2 -2] [3 3] [4 0]\n"
        "conic2 hyperbolic 8 [0 0] [1 1] [2 0] w=2\n"
        "conic2 elliptic 8 [0 0] [1 1] [2 0] w=0.3\n";
    for (const char* file : {"curve-kinds.swp", "de-casteljau.swp", "washer.swp", "vase.swp", ""}) {
        SCOPED_TRACE(file);
        const std::optional<std::string> text =
            *file ? readFile(std::string(SWEPT_SOURCE_DIR) + "/examples/" + file) : drawnApart;
        ASSERT_TRUE(text.has_value());
        const ParseResult parsed = parseSwp(*text, file);
        ASSERT_TRUE(parsed.model.has_value());
        const SwpModel& model = *parsed.model;
        std::vector<SvgCurve> curves;
        for (std::size_t i = 0; i < model.objects.size(); ++i)
            if (isCurve(model.objects[i].kind) && isPlanarCurve(model.objects[i].kind))
                curves.push_back(svgCurveOf(model, i, false, {}));
        ASSERT_FALSE(curves.empty());
        SvgOptions options;
        options.tolerance = 1e-3;
        const std::string doc = writeSvg(curves, options);
        const SvgRead read = readSvg(doc, "round-trip.svg");
        for (const Diagnostic& d : read.errors) ADD_FAILURE() << formatDiagnostic(d);
        EXPECT_TRUE(read.warnings.empty());
        ASSERT_EQ(read.figures.size(), curves.size());
        const Placement place = placementOf(doc);
        const std::vector<std::string> ids = svgIds(curves);
        for (std::size_t k = 0; k < curves.size(); ++k) {
            const BezierChain& original = curves[k].chain;
            const Figure& figure = read.figures[k];
            EXPECT_EQ(figure.name, ids[k]);
            ASSERT_EQ(figure.paths.size(), 1u) << ids[k];
            const bool commands = hasSvgCommands(original);
            (commands ? exact : flattened) += 1;
            // The writer's rounding, in x and y, and the reading's arithmetic.
            const double bound = commands ? std::sqrt(2.0) * options.tolerance / 20 * 1.01 : options.tolerance * 1.01;
            BezierChain back = figure.paths[0].chain;
            for (BezierPiece& piece : back.pieces)
                for (Point3& p : piece.cp) p = place.toModel(p);
            for (std::size_t j = 0; j < back.pieceCount(); ++j)
                for (int i = 0; i <= 8; ++i)
                    EXPECT_LE(distanceToChain(original, pieceJet(back, j, i / 8.0).position), bound)
                        << ids[k] << " piece " << j;
            for (std::size_t j = 0; j < original.pieceCount(); ++j)
                for (int i = 0; i <= 8; ++i)
                    EXPECT_LE(distanceToChain(back, pieceJet(original, j, i / 8.0).position), bound)
                        << ids[k] << " piece " << j;
        }
    }
    EXPECT_GT(exact, 8);
    EXPECT_EQ(flattened, 2);
}

}  // namespace
}  // namespace swept::test
