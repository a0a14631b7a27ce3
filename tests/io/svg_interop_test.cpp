// swept's SVG reading against svgpath's (npm svgpath 2.7.0, through node and
// tests/interop/svg_paths.mjs): for every file of tests/data/svg, every
// control point of every piece within 1e-9. Arcs are read as cubics within
// 3e-4 of the radius, which with 90° pieces is svgpath's own split (a2c:
// ceil(|Δθ| / 90°) pieces, handles 4/3 tan(δ/4)); read exactly, the same
// arcs must end their pieces at the same points. Skipped without node or
// the package, unless SWEPT_REQUIRE_INTEROP=1 asks for it: then a failure.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "swept/io/svg_read.h"
#include "test_support.h"

namespace swept::test {
namespace {

const std::string kInterop = std::string(SWEPT_SOURCE_DIR) + "/tests/interop";

/// svgpath's reading: per path, its subpaths of pieces (control points,
/// mapped to the model as readSvg maps them: y flipped).
struct OraclePath {
    std::string id;
    std::vector<std::vector<std::vector<Point3>>> subpaths;
    std::vector<bool> closed;
};

std::vector<OraclePath> oracle(const std::string& file) {
    std::istringstream lines(commandOutput("node " + kInterop + "/svg_paths.mjs " + file).value_or(""));
    std::vector<OraclePath> paths;
    std::string line;
    Point3 cur{}, start{};
    while (std::getline(lines, line)) {
        std::istringstream in(line);
        std::string op;
        in >> op;
        if (op == "path") {
            paths.emplace_back();
            in >> paths.back().id;
            if (paths.back().id == "-") paths.back().id.clear();
            continue;
        }
        EXPECT_NE(op, "error") << file << ": svgpath: " << line;
        if (paths.empty() || op == "error") continue;
        OraclePath& p = paths.back();
        std::vector<Point3> cp{cur};
        double x = 0, y = 0;
        while (in >> x >> y) cp.push_back({x, -y, 0.0});
        if (op == "M") {
            cur = start = cp.back();
            p.subpaths.emplace_back();
            p.closed.push_back(false);
        } else if (op == "Z") {
            // A closing line where the ends are apart; where they meet within
            // rounding swept may or may not add a zero-length one.
            if (glm::length(cur - start) > 1e-9) p.subpaths.back().push_back({cur, start});
            p.closed.back() = true;
            cur = start;
        } else {
            if (p.closed.back()) {  // after Z a new subpath starts at the old one's start
                p.subpaths.emplace_back();
                p.closed.push_back(false);
            }
            p.subpaths.back().push_back(cp);
            cur = cp.back();
        }
    }
    for (OraclePath& p : paths)
        for (std::size_t i = p.subpaths.size(); i-- > 0;)
            if (p.subpaths[i].empty()) {
                p.subpaths.erase(p.subpaths.begin() + static_cast<std::ptrdiff_t>(i));
                p.closed.erase(p.closed.begin() + static_cast<std::ptrdiff_t>(i));
            }
    return paths;
}

bool near(const Point3& a, const Point3& b) { return glm::length(a - b) <= 1e-9; }

/// The pieces of a path without the zero-length closing lines.
std::vector<BezierPiece> drawnPieces(const FigurePath& path) {
    std::vector<BezierPiece> pieces = path.chain.pieces;
    if (path.closed && !pieces.empty() && pieces.back().degree() == 1 && near(pieces.back().cp[0], pieces.back().cp[1]))
        pieces.pop_back();
    return pieces;
}

TEST(SvgReadInterop, EveryPointAsSvgpathReadsIt) {
    SWEPT_REQUIRE_NODE_PACKAGE("svgpath", "2.7.0");
    const std::vector<std::string> names = svgCorpus(false);
    const std::vector<std::filesystem::path> files(names.begin(), names.end());
    ASSERT_GE(files.size(), 4u);
    std::size_t compared = 0;
    for (const std::filesystem::path& file : files) {
        SCOPED_TRACE(file.filename().string());
        const std::optional<std::string> text = readFile(file.string());
        ASSERT_TRUE(text);
        SvgReadOptions asCubics;
        asCubics.arcsAsCubics = true;
        asCubics.arcTolerance = 3e-4;  // above a quarter's 2.7257e-4: 90° pieces, as svgpath's
        const SvgRead cubic = readSvg(*text, file.filename().string(), asCubics);
        const SvgRead exact = readSvg(*text, file.filename().string());
        ASSERT_TRUE(cubic.errors.empty()) << formatDiagnostic(cubic.errors.front());
        const std::vector<OraclePath> expected = oracle(file.string());
        ASSERT_EQ(cubic.figures.size(), expected.size());
        ASSERT_EQ(exact.figures.size(), expected.size());
        for (std::size_t f = 0; f < expected.size(); ++f) {
            const Figure& got = cubic.figures[f];
            const OraclePath& want = expected[f];
            SCOPED_TRACE(want.id);
            EXPECT_EQ(got.name, want.id);
            ASSERT_EQ(got.paths.size(), want.subpaths.size());
            for (std::size_t s = 0; s < want.subpaths.size(); ++s) {
                EXPECT_EQ(got.paths[s].closed, want.closed[s]) << "subpath " << s;
                const std::vector<BezierPiece> pieces = drawnPieces(got.paths[s]);
                const std::vector<BezierPiece> exactPieces = drawnPieces(exact.figures[f].paths[s]);
                ASSERT_EQ(pieces.size(), want.subpaths[s].size()) << "subpath " << s;
                ASSERT_EQ(exactPieces.size(), pieces.size()) << "subpath " << s;
                for (std::size_t k = 0; k < pieces.size(); ++k) {
                    ASSERT_EQ(pieces[k].cp.size(), want.subpaths[s][k].size()) << "piece " << k;
                    for (std::size_t i = 0; i < pieces[k].cp.size(); ++i)
                        EXPECT_TRUE(near(pieces[k].cp[i], want.subpaths[s][k][i]))
                            << "subpath " << s << " piece " << k << " point " << i << ": " << pieces[k].cp[i].x << " "
                            << pieces[k].cp[i].y << " against " << want.subpaths[s][k][i].x << " "
                            << want.subpaths[s][k][i].y;
                    EXPECT_TRUE(near(exactPieces[k].cp.front(), want.subpaths[s][k].front())) << "piece " << k;
                    EXPECT_TRUE(near(exactPieces[k].cp.back(), want.subpaths[s][k].back())) << "piece " << k;
                    ++compared;
                }
            }
        }
    }
    EXPECT_GT(compared, 100u);
}

}  // namespace
}  // namespace swept::test
