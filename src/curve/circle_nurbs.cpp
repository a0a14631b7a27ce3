#include "swept/curve/circle_nurbs.h"

#include <cmath>

#include "swept/math/constants.h"
#include "swept/math/turn.h"

namespace swept {

namespace {

constexpr double kHalfPi = 1.5707963267948966192313216916398;

}  // namespace

std::vector<double> quadraticArcKnots(int n) {
    std::vector<double> U = {0.0, 0.0, 0.0};
    for (int i = 1; i < n; ++i) {
        const double u = static_cast<double>(i) / static_cast<double>(n);
        U.insert(U.end(), {u, u});
    }
    U.insert(U.end(), {1.0, 1.0, 1.0});
    return U;
}

std::optional<Nurbs> nurbsArc(const Point3& center, double radius, double startAngle, double endAngle,
                              const Vec3& xAxis, const Vec3& yAxis) {
    const double sweep = endAngle - startAngle;
    if (!(std::isfinite(sweep) && std::isfinite(radius) && radius >= 0.0)) return std::nullopt;
    if (!(sweep > 0.0 && sweep <= kTwoPi)) return std::nullopt;
    if (!(std::isfinite(center.x) && std::isfinite(center.y) && std::isfinite(center.z))) return std::nullopt;
    // The NURBS Book, A7.1: the number of arcs of at most 90 degrees.
    const int arcs = sweep <= kHalfPi ? 1 : sweep <= 2.0 * kHalfPi ? 2 : sweep <= 3.0 * kHalfPi ? 3 : 4;
    const double step = sweep / arcs;
    const double w1 = std::cos(0.5 * step);
    auto onCircle = [&](double angle, double scale) {
        return center + scale * (std::cos(angle) * xAxis + std::sin(angle) * yAxis);
    };
    Nurbs c;
    c.degree = 2;
    c.knots = quadraticArcKnots(arcs);
    c.points.push_back(onCircle(startAngle, radius));
    c.weights.push_back(1.0);
    for (int i = 1; i <= arcs; ++i) {
        // The end tangents of an arc of angle `step` meet at distance
        // r / cos(step/2) from the center, on the bisector.
        const double end = startAngle + step * i;
        c.points.push_back(onCircle(end - 0.5 * step, radius / w1));
        c.weights.push_back(w1);
        c.points.push_back(onCircle(end, radius));
        c.weights.push_back(1.0);
    }
    if (sweep == kTwoPi) c.points.back() = c.points.front();
    return c;
}

Nurbs nurbsCircle(const Point3& center, double radius) {
    // Four quarter arcs with the angles taken exactly from eighths of a turn:
    // the quarter points are exact, the corners are center + r (±1, ±1) and
    // the middle weight is cos 45° = √2/2.
    Nurbs c;
    c.degree = 2;
    c.knots = quadraticArcKnots(4);
    const double w1 = cosSinTurn(1, 8).cos;
    for (std::int64_t k = 0; k <= 8; ++k) {
        const CosSin cs = cosSinTurn(k, 8);
        const bool corner = k % 2 == 1;
        // A corner is center + r (±1, ±1), where the end tangents of its quarter meet.
        const double x = corner ? std::copysign(1.0, cs.cos) : cs.cos;
        const double y = corner ? std::copysign(1.0, cs.sin) : cs.sin;
        c.points.push_back(center + Vec3(radius * x, radius * y, 0.0));
        c.weights.push_back(corner ? w1 : 1.0);
    }
    return c;
}

PiecewiseCubic bezierCircleApproximation(const Point3& center, double radius) {
    const double r = radius, h = kBezierCircleHandle * radius;
    PiecewiseCubic circle;
    // Quarter q is the first quarter turned by q·90° counter-clockwise.
    for (int q = 0; q < 4; ++q) {
        auto turn = [&](double x, double y) {
            for (int i = 0; i < q; ++i) {
                const double t = x;
                x = -y;
                y = t;
            }
            return center + Vec3(x, y, 0.0);
        };
        circle.pieces.push_back(CubicBezier<Point3>{{turn(r, 0.0), turn(r, h), turn(h, r), turn(0.0, r)}});
    }
    return circle;
}

}  // namespace swept
