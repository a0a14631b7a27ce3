// Continuity of a curve where two pieces meet: parametric (C0, C1, C2) and
// geometric (G1, G2), measured from the one-sided jets at the joint.
//
// With left and right limits (p, d1, d2) of the position and of the first two
// derivatives in the curve's parameter u:
//   C0: p agree;  C1: C0 and d1 agree;  C2: C1 and d2 agree;
//   G1: C0 and the unit tangents T = d1/|d1| agree (both speeds nonzero);
//   G2: G1 and the curvature vectors k = (d2 - (d2·T) T)/|d1|^2 agree
// (Farin, Curves and Surfaces for CAGD, the chapter on geometric continuity;
// Barsky & DeRose, "Geometric continuity of parametric curves", 1989).
// For a regular joint (d1 != 0 on both sides) C1 implies G1 and C2 implies G2;
// where d1 vanishes a C1 (even C2) joint may still have a corner or a cusp, so
// G1 and G2 are reported only when both speeds are nonzero. G2 does not imply
// C1 (a reparameterization changes the speed, not the shape), and C1 does not
// imply G2.
#pragma once

#include <string_view>
#include <vector>

#include "swept/curve/piecewise_cubic.h"
#include "swept/math/jet.h"
#include "swept/math/vec.h"

namespace swept {

/// Continuity levels, ordered None < C0 < G1 < C1 < G2 < C2.
enum class ContinuityLevel { None, C0, G1, C1, G2, C2 };

/// "none", "C0", "G1", "C1", "G2" or "C2".
[[nodiscard]] std::string_view nameOf(ContinuityLevel level) noexcept;

/// Default relative tolerance of the continuity tests: loose enough for the
/// rounding of spline constructions (about 1e-15 relative), tight enough to
/// see any deliberate break.
inline constexpr double kDefaultContinuityTolerance = 1e-9;

/// What classifyJoint measured and concluded.
struct JointContinuity {
    /// The highest level whose test passed in the order None < C0 < G1 < C1 <
    /// G2 < C2; the lower tests need not all pass (a G2 joint with unequal
    /// speeds is G2 but not C1; a C1 joint with d1 = 0 is not G1). The flags
    /// below give each test separately.
    ContinuityLevel level = ContinuityLevel::None;
    bool c0 = false, g1 = false, c1 = false, g2 = false, c2 = false;
    /// Both speeds |d1| exceed tol·L, so tangent and curvature are defined.
    bool regular = false;

    double gap = 0.0;                         ///< |p_R - p_L|
    double tangentAngle = 0.0;                ///< angle between d1_L and d1_R in radians, 0 if not regular
    double speedRatio = 0.0;                  ///< |d1_R|/|d1_L|, 0 if d1_L = 0
    double curvatureDifference = 0.0;         ///< |k_R - k_L|, 0 if not regular
    double secondDerivativeDifference = 0.0;  ///< |d2_R - d2_L|
};

/// Classifies the joint between a left jet (the limit from below) and a right
/// jet (from above). tol is relative and L is the curve's length scale
/// (lengthScale, e.g. the size of its control polygon; if lengthScale <= 0,
/// the larger of |d1_L| and |d1_R|, which for pieces on unit parameter
/// intervals is about the piece size). The tests are:
///   C0: gap <= tol·L
///   C1: C0 and |d1_R - d1_L| <= tol·max(|d1_L|, |d1_R|, L)
///   C2: C1 and |d2_R - d2_L| <= tol·max(|d2_L|, |d2_R|, L)
///   regular: |d1_L| > tol·L and |d1_R| > tol·L
///   G1: C0, regular and tangentAngle <= tol
///   G2: G1 and |k_R - k_L| <= tol·max(|d2_L|/|d1_L|^2, |d2_R|/|d1_R|^2, 1/L)
/// The scales are those the rounding errors of each quantity grow with, so a
/// joint that holds exactly passes after construction in floating point,
/// and the L terms keep vanishing quantities (a straight line's d2) from
/// turning rounding noise into a relative failure.
[[nodiscard]] JointContinuity classifyJoint(const Jet& left, const Jet& right, double tol = kDefaultContinuityTolerance,
                                            double lengthScale = 0.0);

/// The jet (B(t), B'(t), B''(t)) of a cubic Bézier piece at t in [0, 1];
/// at t = 0 and t = 1 straight from the control points, e.g.
/// (b3, 3(b3 - b2), 6(b3 - 2 b2 + b1)) at t = 1.
[[nodiscard]] Jet jetOf(const CubicBezier<Point3>& piece, double t) noexcept;

/// Continuity at every interior joint u = 1, ..., n - 1 of a PiecewiseCubic
/// of n pieces (element k - 1 for u = k, from the end of piece k - 1 and the
/// start of piece k), with L the diagonal of the bounding box of all control
/// points. If the curve is closed, the end of the last piece within tol·L of
/// the start of the first, one more element follows for the closing joint
/// u = n ≡ 0. Empty for an empty curve; a single open piece has no joint.
[[nodiscard]] std::vector<JointContinuity> analyzeContinuity(const PiecewiseCubic& curve,
                                                             double tol = kDefaultContinuityTolerance);

}  // namespace swept
