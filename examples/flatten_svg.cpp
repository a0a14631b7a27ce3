// Flattening: a cubic Bézier becomes a polyline within a tolerance of it,
// guaranteed (Levien's method, checked chord by chord), written as an SVG
// path to standard output. The distance is measured again here, densely,
// and reported on standard error with the segment count.
#include <algorithm>
#include <cstdio>
#include <vector>

#include "swept/swept.h"

int main() {
    using namespace swept;
    // An S-shaped cubic in the plane, 100 units across.
    const CubicBezier<Point2> curve{{Point2{0, 0}, Point2{120, 90}, Point2{-20, 90}, Point2{100, 0}}};
    const double tolerance = 0.1;

    // The polyline's vertices arrive in order through the sink: t, B(t).
    std::vector<Point2> polyline;
    flattenCubic(curve, tolerance, [&](double, const Point2& p) { polyline.push_back(p); });

    // The distance of each of many curve points from the polyline.
    double worst = 0.0;
    for (int i = 0; i <= 20000; ++i) {
        const Point2 x = evalAt(curve, i / 20000.0);
        double nearest = glm::length(x - polyline.front());
        for (std::size_t k = 0; k + 1 < polyline.size(); ++k) {
            const Vec2 e = polyline[k + 1] - polyline[k];
            const double s = std::clamp(glm::dot(x - polyline[k], e) / glm::dot(e, e), 0.0, 1.0);
            nearest = std::min(nearest, glm::length(x - (polyline[k] + s * e)));
        }
        worst = std::max(worst, nearest);
    }

    // SVG's y axis points down: flip y so the drawing stands as in the model
    // (adding 0.0 turns the -0 of a flipped 0 into 0).
    std::printf("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"-10 -100 120 110\">\n<path d=\"");
    for (std::size_t k = 0; k < polyline.size(); ++k)
        std::printf("%s%.4f %.4f", k == 0 ? "M" : " L", polyline[k].x, -polyline[k].y + 0.0);
    std::printf("\" fill=\"none\" stroke=\"black\" stroke-width=\"0.5\"/>\n</svg>\n");
    std::fprintf(stderr, "%zu segments, max distance %.4f within tolerance %.1f\n", polyline.size() - 1, worst,
                 tolerance);
    return worst <= tolerance ? 0 : 1;
}
