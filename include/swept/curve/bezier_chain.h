// Any curve of the toolkit as a chain of (rational) Bézier pieces.
//
// Piecewise Béziers, B-splines (after Bézier decomposition), NURBS (with
// their weights) and the cubic interpolating splines all reduce to this one
// form, so sampling, flattening, continuity analysis, bounding boxes and SVG
// output are written once, and exactly: every piece is a polynomial or
// rational Bézier segment, evaluated by de Casteljau's algorithm.
#pragma once

#include <cstddef>
#include <vector>

#include "swept/curve/bezier_piece.h"
#include "swept/curve/piecewise_cubic.h"
#include "swept/math/jet.h"
#include "swept/math/vec.h"

namespace swept {

/// Pieces in order; piece k covers the curve parameter u in
/// [breaks[k], breaks[k + 1]], so breaks has pieces.size() + 1 increasing
/// values. Consecutive pieces are meant to meet; how well they do is what
/// continuity analysis reports.
struct BezierChain {
    std::vector<BezierPiece> pieces;
    std::vector<double> breaks;

    [[nodiscard]] std::size_t pieceCount() const noexcept { return pieces.size(); }
    [[nodiscard]] Interval domain() const noexcept { return {breaks.front(), breaks.back()}; }
    /// The curve protocol (curve/curve.h): the following piece at breaks, u
    /// clamped to the domain.
    [[nodiscard]] Point3 eval(double u) const noexcept;
    [[nodiscard]] Vec3 derivative(double u) const noexcept;
    [[nodiscard]] Vec3 secondDerivative(double u) const noexcept;
    /// Highest degree among the pieces.
    [[nodiscard]] int degree() const noexcept;
    [[nodiscard]] bool rational() const noexcept;
};

/// The jet of piece k at its local t in [0, 1] (derivatives by the chain
/// rule, with respect to the global u): exact hodographs for polynomial
/// pieces; for rational ones the derivatives of the homogeneous curve A(t),
/// w(t) and C = A / w by Leibniz's rule, C^(k) = (A^(k) - sum_{i>=1} C(k,i)
/// w^(i) C^(k-i)) / w (The NURBS Book, eq. 4.8).
[[nodiscard]] Jet3 pieceJet(const BezierChain& chain, std::size_t k, double t) noexcept;

/// The piece holding u and the local t there; at an interior break the
/// following piece (t = 0), at the end the last piece (t = 1). u outside
/// the domain is clamped to it.
struct ChainParam {
    std::size_t piece = 0;
    double t = 0.0;
};
[[nodiscard]] ChainParam locate(const BezierChain& chain, double u) noexcept;

/// A piecewise cubic as a chain, piece k on [k, k + 1].
[[nodiscard]] BezierChain chainOf(const PiecewiseCubic& curve);

/// Bézier pieces of one degree p through d·k + 1 control points, sharing end
/// points (piece j uses P[p j .. p j + p]), piece j on [j, j + 1]; empty if
/// the count is not of that form.
[[nodiscard]] BezierChain bezierChainThrough(Span<const Point3> cp, int p);

}  // namespace swept
