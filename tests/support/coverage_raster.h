// Filling planar figures into a grid of pixel coverages, for comparing
// swept's reading of a drawing with another renderer's picture of it.
#pragma once

#include <string>
#include <vector>

#include "swept/math/vec.h"
#include "swept/surface/cap.h"
#include "swept/surface/figure.h"

namespace swept::test {

/// Coverage in [0, 1] of each pixel of a width × height grid, rows top to
/// bottom: pixel (x, y) is the square [x, x + 1] × [y, y + 1].
struct Coverage {
    int width = 0;
    int height = 0;
    std::vector<double> alpha;  ///< width · height values

    [[nodiscard]] double at(int x, int y) const { return alpha[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

/// The area of each pixel inside closed polygons (each implicitly closed
/// from its last point to its first; coordinates in pixels, y down) by the
/// fill rule: the winding number of a point counts the edges crossing the
/// horizontal through it, +1 going down, -1 going up; nonzero fills where
/// it is not 0, evenodd where it is odd. Each pixel row is cut into
/// `subrows` rows, sampled at their middles (an edge counts for y in
/// [y0, y1)); along each the covered length of every pixel is exact, so a
/// pixel's error is at most the area of a band of height 1/subrows along
/// the edges inside it: about |edge length in the pixel| / subrows.
[[nodiscard]] Coverage fillPolygons(const std::vector<std::vector<Point2>>& polygons, FillRule rule, int width,
                                    int height, int subrows);

/// A figure in the picture: its paths flattened within `tolerance` (model
/// units) by the library's chain flattening (flattenParams, sampleChainAt),
/// each an implicitly closed polygon as SVG fills open subpaths, the model
/// point (X, Y) at pixel (X, -Y), then filled by the figure's rule.
[[nodiscard]] Coverage fillFigure(const Figure& figure, int width, int height, double tolerance, int subrows);

/// Opaque paint of coverage a over what is below, 1 - Π(1 - a_i): how
/// figures of one colour pile up in SVG's painter's model.
void paintOver(Coverage& below, const Coverage& above);

/// The alpha channel of a PNG file scaled to [0, 1]; empty (width 0) with
/// `error` set when it cannot be read, or when the tests were built without
/// stb_image.h.
[[nodiscard]] Coverage readPngAlpha(const std::string& path, std::string& error);

/// How two coverages differ, per pixel |a - b|.
struct CoverageDiff {
    double maxDiff = 0.0;
    double meanDiff = 0.0;
    double fractionOver = 0.0;  ///< of all pixels, those differing by more than the threshold
    double covered = 0.0;       ///< of all pixels, those either coverage puts above 1/2
};

[[nodiscard]] CoverageDiff compareCoverage(const Coverage& a, const Coverage& b, double threshold);

}  // namespace swept::test
