#include "coverage_raster.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "swept/sampling/chain_sampling.h"

#if SWEPT_TEST_HAVE_STB_IMAGE
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#include <stb_image.h>
#endif

namespace swept::test {

namespace {

/// Adds the covered length of [x0, x1] (clipped to the row) to each pixel
/// of one row, times `weight`.
void addSpan(std::vector<double>& row, double x0, double x1, double weight) {
    const double width = static_cast<double>(row.size());
    x0 = std::clamp(x0, 0.0, width);
    x1 = std::clamp(x1, 0.0, width);
    if (!(x1 > x0)) return;
    const int first = static_cast<int>(std::floor(x0));
    const int last = std::min(static_cast<int>(std::ceil(x1)) - 1, static_cast<int>(row.size()) - 1);
    for (int i = first; i <= last; ++i) {
        const double covered = std::min(x1, i + 1.0) - std::max(x0, static_cast<double>(i));
        if (covered > 0.0) row[std::size_t(i)] += weight * covered;
    }
}

}  // namespace

Coverage fillPolygons(const std::vector<std::vector<Point2>>& polygons, FillRule rule, int width, int height,
                      int subrows) {
    Coverage out{width, height, std::vector<double>(std::size_t(width) * std::size_t(height), 0.0)};
    struct Edge {
        Point2 a, b;  ///< a.y < b.y
        int winding;  ///< +1 where the polygon goes down (y growing), -1 up
    };
    std::vector<Edge> edges;
    for (const std::vector<Point2>& polygon : polygons)
        for (std::size_t i = 0; i < polygon.size(); ++i) {
            const Point2 p = polygon[i], q = polygon[(i + 1) % polygon.size()];
            if (p.y == q.y) continue;  // a horizontal edge crosses no sample row
            edges.push_back(p.y < q.y ? Edge{p, q, 1} : Edge{q, p, -1});
        }
    std::vector<std::pair<double, int>> crossings;
    std::vector<double> row(std::size_t(width), 0.0);
    const double weight = 1.0 / subrows;
    for (int y = 0; y < height; ++y) {
        std::fill(row.begin(), row.end(), 0.0);
        for (int s = 0; s < subrows; ++s) {
            // The sample row, and where each edge crosses it.
            const double sy = y + (s + 0.5) / subrows;
            crossings.clear();
            for (const Edge& e : edges)
                if (e.a.y <= sy && sy < e.b.y)
                    crossings.push_back({e.a.x + (sy - e.a.y) / (e.b.y - e.a.y) * (e.b.x - e.a.x), e.winding});
            std::sort(crossings.begin(), crossings.end());
            // The spans between crossings that the rule fills.
            int winding = 0;
            for (std::size_t i = 0; i + 1 < crossings.size(); ++i) {
                winding += crossings[i].second;
                const bool inside = rule == FillRule::NonZero ? winding != 0 : (winding % 2) != 0;
                if (inside) addSpan(row, crossings[i].first, crossings[i + 1].first, weight);
            }
        }
        for (int x = 0; x < width; ++x)
            out.alpha[std::size_t(y) * std::size_t(width) + std::size_t(x)] = std::min(1.0, row[std::size_t(x)]);
    }
    return out;
}

Coverage fillFigure(const Figure& figure, int width, int height, double tolerance, int subrows) {
    std::vector<std::vector<Point2>> polygons;
    for (const FigurePath& path : figure.paths) {
        std::vector<Point2> polygon;
        for (const CurveSample& s : sampleChainAt(path.chain, flattenParams(path.chain, 1, tolerance)))
            polygon.push_back({s.position.x, -s.position.y});
        if (polygon.size() >= 2) polygons.push_back(std::move(polygon));
    }
    return fillPolygons(polygons, figure.rule, width, height, subrows);
}

void paintOver(Coverage& below, const Coverage& above) {
    for (std::size_t i = 0; i < below.alpha.size(); ++i)
        below.alpha[i] = 1.0 - (1.0 - below.alpha[i]) * (1.0 - above.alpha[i]);
}

Coverage readPngAlpha(const std::string& path, std::string& error) {
    Coverage out;
#if SWEPT_TEST_HAVE_STB_IMAGE
    int channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &out.width, &out.height, &channels, 4);
    if (data == nullptr) {
        error = "cannot read '" + path + "': " + stbi_failure_reason();
        return {};
    }
    out.alpha.resize(std::size_t(out.width) * std::size_t(out.height));
    for (std::size_t i = 0; i < out.alpha.size(); ++i) out.alpha[i] = data[4 * i + 3] / 255.0;
    stbi_image_free(data);
#else
    error = "the tests were built without stb_image.h (libstb-dev), cannot read '" + path + "'";
#endif
    return out;
}

CoverageDiff compareCoverage(const Coverage& a, const Coverage& b, double threshold) {
    CoverageDiff d;
    if (a.alpha.empty() || a.alpha.size() != b.alpha.size()) return {INFINITY, INFINITY, 1.0, 0.0};
    std::size_t over = 0, covered = 0;
    for (std::size_t i = 0; i < a.alpha.size(); ++i) {
        const double diff = std::abs(a.alpha[i] - b.alpha[i]);
        d.maxDiff = std::max(d.maxDiff, diff);
        d.meanDiff += diff;
        over += diff > threshold ? 1 : 0;
        covered += a.alpha[i] > 0.5 || b.alpha[i] > 0.5 ? 1 : 0;
    }
    const double n = static_cast<double>(a.alpha.size());
    d.meanDiff /= n;
    d.fractionOver = static_cast<double>(over) / n;
    d.covered = static_cast<double>(covered) / n;
    return d;
}

}  // namespace swept::test
