// The exact circle: a degree-2 NURBS curve of 9 control points (The NURBS
// Book, A7.1) lies on the circle to rounding, where the classic four cubic
// Bézier quarters are off by 2.7e-4 of the radius. Prints both errors, and the
// arc length of the NURBS circle, computed through the generic curve protocol.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "swept/swept.h"

int main() {
    using namespace swept;
    constexpr double kPi = 3.14159265358979323846;
    const Point3 center{1.0, 2.0, 0.0};
    const double radius = 3.0;
    const Nurbs circle = nurbsCircle(center, radius);  // knots 0,0,0, 1/4,1/4, ..., 1,1,1
    const PiecewiseCubic cubic = bezierCircleApproximation(center, radius);

    // The largest relative radial error over a dense sampling of each curve's
    // domain, evaluated through the curve protocol (evalAt, domainOf).
    auto radialError = [&](const auto& curve) {
        const auto d = domainOf(curve);  // [lo, hi]
        double worst = 0.0;
        for (int i = 0; i <= 100000; ++i) {
            const Point3 p = evalAt(curve, d.lo + (d.hi - d.lo) * i / 100000.0);
            worst = std::max(worst, std::abs(glm::length(p - center) / radius - 1.0));
        }
        return worst;
    };
    const double exact = radialError(circle), approximate = radialError(cubic);
    std::printf("NURBS circle: %zu control points, max radius error %.2e\n", circle.points.size(), exact);
    std::printf("cubic Bezier quarters: max radius error %.2e\n", approximate);

    // Generic algorithms take any curve of the protocol: the arc length
    // (adaptive Gauss-Legendre within the tolerance) is the circumference.
    const double length = arcLength(circle, 1e-12);
    const double lengthError = std::abs(length / (2.0 * kPi * radius) - 1.0);
    std::printf("NURBS circle: arc length %.12f, relative error %.1e\n", length, lengthError);
    return exact < 1e-14 && lengthError < 1e-12 ? 0 : 1;
}
