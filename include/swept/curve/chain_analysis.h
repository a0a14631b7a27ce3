// What `swept info` reports about a curve, for any chain of Bézier pieces:
// continuity at every joint, arc length, tight bounding box, and where the
// curvature peaks.
#pragma once

#include <vector>

#include "swept/curve/arc_length.h"
#include "swept/curve/bezier_chain.h"
#include "swept/curve/continuity.h"
#include "swept/math/box.h"

namespace swept {

/// The one-sided jets (position, d1, d2 in the chain's parameter) that
/// meet at the joint before piece k (k >= 1), or at the closing joint
/// (k = pieceCount(): the end against the start).
struct JointJets {
    Jet left;
    Jet right;
};
[[nodiscard]] JointJets jointJets(const BezierChain& chain, std::size_t k) noexcept;

/// One joint's continuity, and where it is.
struct ChainJoint {
    double u = 0.0;        ///< the break (for the closing joint, the end of the domain)
    bool closing = false;  ///< the end meets the start
    JointContinuity continuity;
};

/// Every interior joint, and the closing one when the chain ends where it
/// starts (within tol of its size); tolerances as in classifyJoint, with the
/// diagonal of the control points' box as the length scale.
[[nodiscard]] std::vector<ChainJoint> analyzeJoints(const BezierChain& chain, double tol = kDefaultContinuityTolerance);

/// Arc length: the sum over pieces of adaptive Gauss–Legendre quadrature
/// (curve/arc_length.h), each piece integrated on its own so that the kinks
/// of |C'| at joints never fall inside an interval; tol bounds the total.
/// A piece of degree 2 or more (rational with weights within 1e30 of each
/// other and degree at most 5, or polynomial) is cut at the exact
/// stationary points of its speed (the roots of a Bernstein polynomial)
/// instead of sampled ones, and its speed is read from its hodograph: the
/// same guarantee, at a fraction of the work.
[[nodiscard]] double chainArcLength(const BezierChain& chain, double tol = 1e-9);

/// chainArcLength, saying whether every piece met its share of tol within
/// the work bound of arcLength (curve/arc_length.h). After the first piece
/// that does not, the others are estimated by one 8-point rule each, so the
/// work stays bounded for the whole chain, not per piece.
[[nodiscard]] ArcLengthEstimate chainArcLengthEstimate(const BezierChain& chain, double tol = 1e-9);

/// The tight axis-aligned box: per piece and coordinate, the end points and
/// the curve at every root in (0, 1) of the coordinate's derivative. For a
/// polynomial piece that derivative is its hodograph; for a rational piece
/// x = X / W it is the numerator X'W - XW', a Bernstein polynomial of degree
/// 2n - 1 formed exactly by the product rule of Bernstein bases.
[[nodiscard]] Box3 chainBoundingBox(const BezierChain& chain);

/// The largest curvature, where it is first reached (to a relative 1e-12:
/// a circle's is at its start) and its value. Each piece is searched
/// on its own, so a corner at a joint is no curvature. A polynomial piece of
/// degree 2 or more is solved exactly: κ^2 = |B' × B''|^2 / |B'|^6 is
/// stationary at the roots of a Bernstein polynomial of degree 6n - 9
/// (N'P - 3NP', with N and P the numerator and |B'|^2), so no peak, however
/// narrow, is missed; a rational piece likewise (degree 13n - 9, from
/// C' = A / w^2, A = H'w - Hw') where its weights are within 1e30 of each
/// other and its degree at most 5. Other pieces are sampled and refined
/// (curve/differential.h maxCurvature). A cusp (speed within 1e-6 of the
/// piece's size inside it) has unbounded curvature: it is reported with its
/// position and a value that is only large, and `cusp` set.
struct ChainCurvatureMax {
    double u = 0.0;
    Point3 position{0.0};
    double curvature = 0.0;
    bool cusp = false;
};
[[nodiscard]] ChainCurvatureMax chainMaxCurvature(const BezierChain& chain);

}  // namespace swept
