#include "swept/curve/continuity.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace swept {

namespace {

// The levels' names, indexed by ContinuityLevel's values (None < C0 < ... < C2).
constexpr std::array<std::string_view, 6> kContinuityLevelNames = {"none", "C0", "G1", "C1", "G2", "C2"};

/// The curvature vector k = (d2 - (d2·T) T)/|d1|^2, the component of the
/// acceleration normal to the tangent over the squared speed (d1 != 0).
Vec3 curvatureVector(const Vec3& d1, const Vec3& d2) {
    const double speed2 = lengthSquared(d1);
    const Vec3 tangentPart = (glm::dot(d2, d1) / speed2) * d1;
    return (d2 - tangentPart) / speed2;
}

}  // namespace

std::string_view nameOf(ContinuityLevel level) noexcept {
    return kContinuityLevelNames[static_cast<std::size_t>(level)];
}

JointContinuity classifyJoint(const Jet& left, const Jet& right, double tol, double lengthScale) {
    JointContinuity r;
    const double speedL = glm::length(left.d1), speedR = glm::length(right.d1);
    const double accelL = glm::length(left.d2), accelR = glm::length(right.d2);
    const double L = lengthScale > 0.0 ? lengthScale : std::max(speedL, speedR);

    // Measured quantities.
    r.gap = glm::length(right.position - left.position);
    r.speedRatio = speedL > 0.0 ? speedR / speedL : 0.0;
    r.secondDerivativeDifference = glm::length(right.d2 - left.d2);
    const double d1Difference = glm::length(right.d1 - left.d1);
    r.regular = speedL > tol * L && speedR > tol * L;
    if (r.regular) {
        // atan2(|a × b|, a·b) stays accurate for small and near-straight angles.
        r.tangentAngle = std::atan2(glm::length(glm::cross(left.d1, right.d1)), glm::dot(left.d1, right.d1));
        r.curvatureDifference = glm::length(curvatureVector(right.d1, right.d2) - curvatureVector(left.d1, left.d2));
    }

    // The tests, each against the scale its rounding error grows with.
    r.c0 = r.gap <= tol * L;
    r.c1 = r.c0 && d1Difference <= tol * std::max({speedL, speedR, L});
    r.c2 = r.c1 && r.secondDerivativeDifference <= tol * std::max({accelL, accelR, L});
    r.g1 = r.c0 && r.regular && r.tangentAngle <= tol;
    if (r.g1) {
        const double kScale = std::max({accelL / (speedL * speedL), accelR / (speedR * speedR), 1.0 / L});
        r.g2 = r.curvatureDifference <= tol * kScale;
    }

    r.level = r.c2   ? ContinuityLevel::C2
              : r.g2 ? ContinuityLevel::G2
              : r.c1 ? ContinuityLevel::C1
              : r.g1 ? ContinuityLevel::G1
              : r.c0 ? ContinuityLevel::C0
                     : ContinuityLevel::None;
    return r;
}

Jet jetOf(const CubicBezier<Point3>& piece, double t) noexcept {
    // The end jets straight from the control points, so that pieces sharing
    // an end point show a gap of exactly zero.
    const auto& b = piece.cp;
    if (t == 0.0) return {b[0], 3.0 * (b[1] - b[0]), 6.0 * (b[2] - 2.0 * b[1] + b[0])};
    if (t == 1.0) return {b[3], 3.0 * (b[3] - b[2]), 6.0 * (b[3] - 2.0 * b[2] + b[1])};
    const auto d = piece.derivative();
    return {piece.eval(t), d.eval(t), d.derivative().eval(t)};
}

std::vector<JointContinuity> analyzeContinuity(const PiecewiseCubic& curve, double tol) {
    std::vector<JointContinuity> joints;
    if (curve.pieces.empty()) return joints;

    // Length scale: the diagonal of the control points' bounding box.
    Point3 lo = curve.pieces.front().cp[0], hi = lo;
    for (const auto& piece : curve.pieces)
        for (const Point3& p : piece.cp) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    const double L = glm::length(hi - lo);

    const std::size_t n = curve.pieceCount();
    joints.reserve(n);
    for (std::size_t k = 1; k < n; ++k)
        joints.push_back(classifyJoint(jetOf(curve.pieces[k - 1], 1.0), jetOf(curve.pieces[k], 0.0), tol, L));
    const Point3 end = curve.pieces.back().cp[3], start = curve.pieces.front().cp[0];
    if (glm::length(end - start) <= tol * L && L > 0.0)
        joints.push_back(classifyJoint(jetOf(curve.pieces.back(), 1.0), jetOf(curve.pieces.front(), 0.0), tol, L));
    return joints;
}

}  // namespace swept
