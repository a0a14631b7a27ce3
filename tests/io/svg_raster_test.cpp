// swept's SVG reading against librsvg's picture of the same file: every file
// of tests/data/svg and tests/data/svg/filled drawn by rsvg-convert (black
// fill, no stroke: SVG's defaults) to a PNG, against the figures readSvg
// reads from it filled here (tests/support/coverage_raster.h: flattened
// within 0.01 px by the library's chain flattening, each figure by its own
// fill rule, open subpaths closed as SVG fills them, figures painted over
// one another), compared pixel by pixel in coverage (librsvg's alpha).
// Files without a page size (the path corpus) are framed first: a copy with
// width, height and a viewBox around swept's reading, which both then read.
//
// The thresholds. Away from edges both are exactly 0 or 1. A pixel an edge
// crosses differs by how the two antialias: this fill is exact along its
// 16 sub-rows (an error of at most the edge's length in the pixel / 16),
// cairo's rasterizer samples on a grid of its own and rounds to 8 bits; the
// edge pixels of these files differ by at most 0.124. So a pixel counts as
// wrong when the two differ by more than 0.25, twice that, and at most 1 in
// 10,000 may be wrong (1 pixel of the smallest picture); the mean difference
// over the picture may be at most 0.0025 (seen: up to 0.0011, the picture of
// thin shapes). A reading that is wrong fails it: with every fill rule
// flipped, 2 to 1656 pixels of the three files with such holes are wrong
// (to 8.6%); with one figure a pixel to the right, 0.02% to 1.4% of seven
// files' pixels; half a pixel, 0.02% to 0.75%; with each arc's middle weight
// 1 (a parabola, not the ellipse), 0.03% to 2.7% of seven files.
// Skipped without rsvg-convert or stb_image.h, which SWEPT_REQUIRE_ORACLES
// makes a configuration error.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "coverage_raster.h"
#include "swept/io/svg_read.h"
#include "test_support.h"

namespace swept::test {
namespace {

constexpr double kTolerance = 0.01;  // px: flattening, far below a pixel
constexpr int kSubrows = 16;
constexpr double kPixelThreshold = 0.25;
constexpr double kMaxFractionOver = 1e-4;
constexpr double kMaxMeanDiff = 2.5e-3;

/// The file with a page: as it is where it has width and height, else a
/// copy with width, height (the larger 240 px) and a viewBox around the
/// control points of swept's reading (y flipped back), 5% wider each way.
std::string framed(const std::string& text, const SvgRead& read) {
    if (read.width > 0.0 && read.height > 0.0) return text;
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (const Figure& f : read.figures)
        for (const FigurePath& p : f.paths)
            for (const BezierPiece& piece : p.chain.pieces)
                for (const Point3& q : piece.cp) {
                    x0 = std::min(x0, q.x);
                    x1 = std::max(x1, q.x);
                    y0 = std::min(y0, -q.y);
                    y1 = std::max(y1, -q.y);
                }
    const double pad = 0.05 * std::max(x1 - x0, y1 - y0);
    x0 -= pad, y0 -= pad, x1 += pad, y1 += pad;
    const double scale = 240.0 / std::max(x1 - x0, y1 - y0);
    const int width = static_cast<int>(std::ceil((x1 - x0) * scale)),
              height = static_cast<int>(std::ceil((y1 - y0) * scale));
    std::ostringstream page;
    page.precision(17);
    // The viewBox of the page's own aspect: meet then scales without a margin.
    page << "<svg width=\"" << width << "\" height=\"" << height << "\" viewBox=\"" << x0 << " " << y0 << " "
         << width / scale << " " << height / scale << "\"";
    std::string out = text;
    const std::size_t at = out.find("<svg");
    EXPECT_NE(at, std::string::npos);
    out.replace(at, 4, page.str());
    return out;
}

TEST(SvgReadRaster, FillsAsLibrsvgDrawsIt) {
    const std::string rsvg = SWEPT_RSVG_CONVERT;
    if (rsvg.empty())
        GTEST_SKIP() << "rsvg-convert (librsvg2-bin) or stb_image.h (libstb-dev) not found at configuration";
    const std::vector<std::string> names = svgCorpus(true);
    const std::vector<std::filesystem::path> files(names.begin(), names.end());
    ASSERT_GE(files.size(), 8u);
    const std::string dir = makeTempDir();
    double worstFraction = 0.0, worstMean = 0.0;
    for (const std::filesystem::path& file : files) {
        const std::string name = file.parent_path().filename().string() + "/" + file.filename().string();
        SCOPED_TRACE(name);
        const std::optional<std::string> text = readFile(file.string());
        ASSERT_TRUE(text);
        const SvgRead original = readSvg(*text, name);
        ASSERT_TRUE(original.errors.empty()) << formatDiagnostic(original.errors.front());
        // Both read the same page.
        const std::string page = writeFile(dir, file.stem().string() + ".svg", framed(*text, original));
        const std::string png = dir + "/" + file.stem().string() + ".png";
        ASSERT_TRUE(commandOutput("'" + rsvg + "' '" + page + "' -o '" + png + "' 2>&1")) << "rsvg-convert " << page;
        std::string error;
        const Coverage expected = readPngAlpha(png, error);
        ASSERT_GT(expected.width, 0) << error;
        const SvgRead read = readSvg(*readFile(page), name);
        ASSERT_TRUE(read.errors.empty()) << formatDiagnostic(read.errors.front());
        ASSERT_EQ(expected.width, static_cast<int>(std::ceil(read.width)));
        ASSERT_EQ(expected.height, static_cast<int>(std::ceil(read.height)));
        Coverage got{expected.width, expected.height, std::vector<double>(expected.alpha.size(), 0.0)};
        for (const Figure& f : read.figures)
            paintOver(got, fillFigure(f, expected.width, expected.height, kTolerance, kSubrows));
        const CoverageDiff d = compareCoverage(expected, got, kPixelThreshold);
        std::printf("%s: %dx%d px, %.1f%% covered, %.4f%% of pixels over %.2f, mean %.5f, max %.3f\n", name.c_str(),
                    expected.width, expected.height, 100.0 * d.covered, 100.0 * d.fractionOver, kPixelThreshold,
                    d.meanDiff, d.maxDiff);
        // Something is drawn, so agreement means something.
        EXPECT_GT(d.covered, 0.02);
        EXPECT_LE(d.fractionOver, kMaxFractionOver);
        EXPECT_LE(d.meanDiff, kMaxMeanDiff);
        worstFraction = std::max(worstFraction, d.fractionOver);
        worstMean = std::max(worstMean, d.meanDiff);
    }
    std::printf("librsvg: at most %.4f%% of pixels differ by more than %.2f, mean difference at most %.5f\n",
                100.0 * worstFraction, kPixelThreshold, worstMean);
}

}  // namespace
}  // namespace swept::test
