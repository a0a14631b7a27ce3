#include "swept/surface/nurbs_revolution.h"

#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "swept/curve/circle_nurbs.h"
#include "swept/math/constants.h"
#include "swept/math/turn.h"

namespace swept {

namespace {

constexpr double kHalfPi = 1.5707963267948966192313216916398;
constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

bool finite(const Vec3& x) noexcept { return std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z); }

/// Where row k of 2n + 1 puts a point at distance ρ = 1 from the axis, in
/// the frame (X, Y) of its half-plane: (cos, sin) of k Δ/2 on the even rows,
/// that over cos(Δ/2) on the odd (middle) rows, where the end tangents of
/// the arc meet.
struct RingCoefficients {
    double x = 1.0, y = 0.0;
};

std::vector<RingCoefficients> ringCoefficients(int arcs, double angle) {
    const bool fullTurn = angle == kTwoPi;
    const double step = angle / arcs, middle = std::cos(0.5 * step);
    std::vector<RingCoefficients> rings;
    for (int k = 0; k <= 2 * arcs; ++k) {
        if (fullTurn) {
            // Exact eighths of a turn; a middle row is at (±1, ±1), as in nurbsCircle.
            const CosSin cs = cosSinTurn(k, 8);
            const bool corner = k % 2 == 1;
            rings.push_back(
                {corner ? std::copysign(1.0, cs.cos) : cs.cos, corner ? std::copysign(1.0, cs.sin) : cs.sin});
        } else {
            const double phi = 0.5 * step * k, scale = k % 2 == 1 ? 1.0 / middle : 1.0;
            rings.push_back({scale * std::cos(phi), scale * std::sin(phi)});
        }
    }
    return rings;
}

}  // namespace

std::optional<NurbsSurface> revolveNurbs(const Nurbs& profile, const Point3& axisPoint, const Vec3& axisDirection,
                                         double angle) {
    if (validate(profile) != NurbsError{}) return std::nullopt;
    if (!finite(axisPoint) || !finite(axisDirection) || !(glm::length(axisDirection) > 0.0)) return std::nullopt;
    if (!(angle > 0.0 && angle <= kTwoPi)) return std::nullopt;
    const Vec3 T = glm::normalize(axisDirection);
    // The NURBS Book, A8.1: as many arcs of at most 90 degrees as nurbsArc takes.
    const int arcs = angle <= kHalfPi ? 1 : angle <= 2.0 * kHalfPi ? 2 : angle <= 3.0 * kHalfPi ? 3 : 4;
    const std::vector<RingCoefficients> rings = ringCoefficients(arcs, angle);
    const bool fullTurn = angle == kTwoPi;
    // cos(Δ/2); for a full turn cos 45°, as nurbsCircle takes it.
    const double middleWeight = fullTurn ? cosSinTurn(1, 8).cos : std::cos(0.5 * angle / arcs);

    NurbsSurface s;
    s.degreeU = 2;
    s.degreeV = profile.degree;
    s.knotsU = quadraticArcKnots(arcs);
    s.knotsV = profile.knots;
    const std::size_t cols = profile.points.size();
    s.points.resize(rings.size() * cols);
    s.weights.resize(rings.size() * cols);
    for (std::size_t j = 0; j < cols; ++j) {
        // The profile point's foot on the axis and its radial frame.
        const Point3& P = profile.points[j];
        const Point3 O = axisPoint + glm::dot(P - axisPoint, T) * T;
        const Vec3 radial = P - O;
        const double rho = glm::length(radial);
        const bool onAxis = rho <= 8.0 * kEpsilon * (maxAbs(P) + maxAbs(axisPoint));
        const Vec3 X = onAxis ? Vec3(0.0) : radial / rho, Y = glm::cross(T, X);
        for (std::size_t k = 0; k < rings.size(); ++k) {
            const bool profileRow = k == 0 || (fullTurn && k + 1 == rings.size());
            Point3& Q = s.points[k * cols + j];
            Q = onAxis || profileRow ? P : O + rho * (rings[k].x * X + rings[k].y * Y);
            s.weights[k * cols + j] = profile.weights[j] * (k % 2 == 1 ? middleWeight : 1.0);
        }
    }
    assert(validate(s).ok());
    return s;
}

std::optional<NurbsSurface> revolveNurbs(const BSpline& profile, const Point3& axisPoint, const Vec3& axisDirection,
                                         double angle) {
    return revolveNurbs(toNurbs(profile), axisPoint, axisDirection, angle);
}

NurbsSurface nurbsSphere(const Point3& center, double radius) {
    assert(std::isfinite(radius) && radius > 0.0);
    const double w = cosSinTurn(1, 8).cos;  // √2/2
    const Vec3 x(radius, 0.0, 0.0), z(0.0, 0.0, radius);
    Nurbs half;
    half.degree = 2;
    half.knots = {0.0, 0.0, 0.0, 0.5, 0.5, 1.0, 1.0, 1.0};
    half.points = {center - z, center + x - z, center + x, center + x + z, center + z};
    half.weights = {1.0, w, 1.0, w, 1.0};
    return *revolveNurbs(half, center, Vec3(0.0, 0.0, 1.0), kTwoPi);
}

NurbsSurface nurbsTorus(const Point3& center, double majorRadius, double minorRadius) {
    assert(std::isfinite(majorRadius) && std::isfinite(minorRadius) && minorRadius > 0.0 && majorRadius > 0.0);
    // nurbsCircle's exact circle in the xy-plane, stood up into the xz-plane
    // about center + R x: (x, y) -> (R + x, 0, y).
    Nurbs tube = nurbsCircle(Point3(0.0), minorRadius);
    for (Point3& P : tube.points) P = center + Vec3(majorRadius + P.x, 0.0, P.y);
    return *revolveNurbs(tube, center, Vec3(0.0, 0.0, 1.0), kTwoPi);
}

}  // namespace swept
