// Flattening curves into polylines whose Hausdorff distance from the curve is
// at most a tolerance, guaranteed, with close to the fewest segments.
//
// Method (Levien, "Flattening quadratic Béziers", 2019, as in kurbo): a cubic
// is approximated by quadratics, each quadratic is mapped onto the parabola
// y = x^2, and the parabola is cut where an approximation of the integral
// of sqrt(curvature) takes equal steps, so every piece deviates from its
// chord by about the same amount. That estimate only places the vertices.
// The guarantee comes from a second step: every chord is checked against the
// exact arc of the curve it replaces and split where it is too far off.
//
// The guarantee. Let C be an arc on [t0, t1] with end points V0 = C(t0),
// V1 = C(t1), and let δ be the largest distance of a point of the arc from
// the segment V0V1. Then the Hausdorff distance between the arc and the
// segment is δ: every arc point is within δ by definition, and for a point X
// of the segment, the projection of the arc onto the line V0V1 is connected
// and contains V0 and V1, so some arc point Y projects onto X; the foot of Y
// lies in the segment, so |XY| = dist(Y, segment) <= δ. The curve is the
// union of its arcs and the polyline the union of their chords, so if every
// arc has δ <= tol, the whole polyline is within tol of the curve and the
// curve within tol of the polyline.
//
// Computing δ. Write the arc as a cubic Bézier R0..R3 on s in [0, 1]
// (R0 = C(t0), R1 = R0 + h C'(t0)/3, R2 = R3 - h C'(t1)/3, R3 = C(t1),
// h = t1 - t0; a quadratic arc is the same after degree elevation), and the
// chord as L(s) = R0 + s e, e = R3 - R0. Then
//   C(s) - L(s) = 3s(1-s)((1-s) a + s b),
//   a = R1 - (2 R0 + R3)/3,   b = R2 - (R0 + 2 R3)/3.
// The component along e of C(s) - R0 is a cubic with Bernstein coefficients
// 0, (R1 - R0)·e, (R2 - R0)·e, |e|^2; when the middle two lie in [0, |e|^2],
// it stays in [0, |e|^2] (convex hull property), every foot lies in the
// segment, and the distance to the segment is the distance to the line:
// in the plane exactly |g(s)| with g(s) = 3s(1-s)((1-s)α + sβ), α and β the
// signed components of a and b across e; in space at most
// 3s(1-s)((1-s)|a⊥| + s|b⊥|). Otherwise, or for e = 0, |C(s) - L(s)| itself
// is at most 3s(1-s)((1-s)|a| + s|b|). The maximum over s of any of these is
// found in closed form at a root of g' (bumpMaximum). So the plane check is
// the exact δ, and the space check is an upper bound of it.
//
// Rounding. Vertices are the curve evaluated at their parameters, so they lie
// on the curve to within the rounding of de Casteljau's algorithm; the check
// subtracts an allowance of 64 ε times the largest control point coordinate
// (a few times the rounding error of the whole computation) from the
// tolerance. A tolerance below 256 ε times that coordinate cannot be told
// apart from rounding and is raised to it.
//
// Termination. A rejected chord is split at its parameter midpoint. The
// arc's δ shrinks like h^2 |C''| (or h^2 on both sides of a cusp, where
// C' = 0 but the arc itself shrinks like h^2), so splitting ends; it also
// ends where the midpoint can no longer be told from the end parameters.
#pragma once

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "swept/curve/bezier.h"
#include "swept/curve/piecewise_cubic.h"
#include "swept/math/span.h"
#include "swept/math/vec.h"
#include "swept/sampling/detail/flatten.h"

namespace swept {

/// Flattens a quadratic Bézier (t in [0, 1]) into a polyline within `tol`
/// (model units) of it in Hausdorff distance: calls sink(t, B(t)) for each
/// vertex in order, t strictly increasing from 0 to 1, B(t) = q.eval(t).
/// Vertices are placed by Levien's parabola estimate and every chord is
/// checked exactly (see the top of this file). P is Point2 or Point3;
/// tol > 0 and finite control points.
template <class P, class Sink>
void flattenQuadratic(const QuadraticBezier<P>& q, double tol, Sink&& sink) {
    assert(tol > 0.0);
    const LinearBezier<P> hodograph = q.derivative();
    const auto vertexAt = [&](double t) { return detail::FlattenVertex<P>{t, q.eval(t), hodograph.eval(t)}; };
    const detail::FlattenVertex<P> start = vertexAt(0.0), end = vertexAt(1.0);
    sink(0.0, start.point);
    double largest = 0.0;
    bool finite = true;
    for (const P& p : q.cp) {
        largest = std::max(largest, detail::largestCoordinate(p));
        finite = finite && detail::isFinite(p);
    }
    if (!finite) {
        sink(1.0, end.point);
        return;
    }
    const double allowance = detail::roundingAllowance(largest);
    const double limit = std::max(tol, 4.0 * allowance) - allowance;
    const detail::ParabolaSpan span =
        detail::parabolaSpan(q.cp[0], q.cp[1], q.cp[2], std::sqrt(kFlattenTargetShare * limit));
    const std::size_t n = static_cast<std::size_t>(std::clamp(std::ceil(span.count), 1.0, 1e9));
    detail::FlattenVertex<P> previous = start;
    for (std::size_t i = 1; i < n; ++i) {
        const detail::FlattenVertex<P> next =
            vertexAt(span.parameterAt(static_cast<double>(i) / static_cast<double>(n)));
        if (!(next.t > previous.t && next.t < 1.0)) continue;
        detail::emitCheckedChord(vertexAt, previous, next, limit, 0.0, sink);
        previous = next;
    }
    detail::emitCheckedChord(vertexAt, previous, end, limit, 0.0, sink);
}

/// Flattens a cubic Bézier (t in [0, 1]) into a polyline within `tol`
/// (model units) of it in Hausdorff distance: calls sink(t, B(t)) for each
/// vertex in order, t strictly increasing from 0 to 1, B(t) = c.eval(t).
///
/// The cubic is approximated by quadratics on equal parameter steps, enough
/// that sqrt(3)/36 |d| / nq^3 (the exact largest deviation, see below) is
/// at most kFlattenQuadraticShare·tol; Levien's estimate over all of them
/// gives the number of segments and their parameters, at which the cubic
/// itself is evaluated; every chord is then checked against the cubic's
/// arc and split until it holds (see the top of this file). Cusps (C' = 0),
/// inflections, loops, collinear and coincident control points need no
/// special case: the check covers them. The segment count is close to the
/// ideal n* = ∫ sqrt(|κ| / (8 tol)) ds (flattenedSegmentEstimate) and grows
/// like tol^(-1/2). P is Point2 or Point3; tol > 0 and finite control points.
template <class P, class Sink>
void flattenCubic(const CubicBezier<P>& c, double tol, Sink&& sink) {
    detail::flattenCubicFrom(c, tol, 0.0, sink);
}

/// Flattens a piecewise cubic (global parameter u in [0, pieceCount()])
/// into a polyline within `tol` (model units) of it in Hausdorff distance:
/// calls sink(u, curve.eval(u)) for each vertex in order, u strictly
/// increasing from 0 to pieceCount(); each joint u = k is sent once, with
/// the point of the piece that starts there. The chord that ends at a joint
/// is checked against the tolerance less the gap between the two pieces
/// there, so the guarantee holds for pieces that join within tol/2; a wider
/// gap appears in the polyline as the segment that bridges it.
template <class Sink>
void flatten(const PiecewiseCubic& curve, double tol, Sink&& sink) {
    const std::size_t n = curve.pieceCount();
    for (std::size_t k = 0; k < n; ++k) {
        const CubicBezier<Point3>& piece = curve.pieces[k];
        const bool last = k + 1 == n;
        const double gap = last ? 0.0 : glm::length(piece.eval(1.0) - curve.pieces[k + 1].cp[0]);
        const double pieceTol = gap < 0.5 * tol ? tol - gap : tol;
        const double offset = static_cast<double>(k);
        const double end = offset + 1.0;
        auto forward = [&](double u, const Point3& p) {
            if (u == offset && k > 0) return;  // the previous piece sent the joint
            if (u == end && !last) {
                sink(u, curve.pieces[k + 1].cp[0]);
                return;
            }
            sink(u, p);
        };
        detail::flattenCubicFrom(piece, pieceTol, offset, forward);
    }
}

/// Flattens a Bézier curve of any degree, polynomial or rational, by de
/// Casteljau subdivision until the control polygon of every piece lies
/// within `tol` of the piece's chord: the piece lies in the convex hull of
/// its control points (positive weights), which lies inside the set of
/// points within tol of the chord (a convex set), so the arc is within tol
/// of its chord, and by the projection argument at the top of this file the
/// chord is within tol of the arc. The fallback for any degree and for NURBS
/// pieces; it uses more segments than flattenCubic.
///
/// cp: the n >= 1 control points P_0..P_{n-1} (degree n - 1); weights:
/// empty (polynomial) or n positive weights w_i, the curve being
/// sum B_i(t) w_i P_i / sum B_i(t) w_i (Farin, Curves and Surfaces for CAGD,
/// ch. 13). Subdivision works on the homogeneous points (w_i P_i, w_i).
/// Calls sink(t, C(t)) for each vertex, t strictly increasing from 0 to 1,
/// C(t) evaluated by de Casteljau's algorithm on the homogeneous points of
/// cp (so with weights 1 it is the polynomial curve's de Casteljau point).
/// The rounding allowance is 16 (n + 1) ε times the largest coordinate
/// times the ratio of the largest to the smallest weight.
template <class P, class Sink>
void flattenByHull(Span<const P> cp, Span<const double> weights, double tol, Sink&& sink) {
    assert(!cp.empty() && tol > 0.0);
    assert(weights.empty() || weights.size() == cp.size());
    struct Homogeneous {
        P wp;
        double w;
    };
    const std::size_t n = cp.size();
    std::vector<Homogeneous> original(n);
    double largest = 0.0, wMin = 1.0, wMax = 1.0;
    bool finite = true;
    for (std::size_t i = 0; i < n; ++i) {
        const double w = weights.empty() ? 1.0 : weights[i];
        assert(w > 0.0);
        original[i] = {w * cp[i], w};
        largest = std::max(largest, detail::largestCoordinate(cp[i]));
        wMin = i == 0 ? w : std::min(wMin, w);
        wMax = i == 0 ? w : std::max(wMax, w);
        finite = finite && detail::isFinite(cp[i]) && std::isfinite(w);
    }
    std::vector<Homogeneous> work(n);
    // De Casteljau's algorithm on homogeneous points, left in work[0] (the
    // point) while work keeps the right half's control points when asked.
    const auto evalAt = [&](double t) {
        for (std::size_t i = 0; i < n; ++i) work[i] = original[i];
        for (std::size_t r = 1; r < n; ++r)
            for (std::size_t i = 0; i + r < n; ++i)
                work[i] = {work[i].wp + t * (work[i + 1].wp - work[i].wp), work[i].w + t * (work[i + 1].w - work[i].w)};
        return P(work[0].wp / work[0].w);
    };
    const P start = evalAt(0.0), end = evalAt(1.0);
    sink(0.0, start);
    if (!finite || n == 1) {
        if (n > 1) sink(1.0, end);
        return;
    }
    const double allowance =
        16.0 * static_cast<double>(n + 1) * std::numeric_limits<double>::epsilon() * largest * (wMax / wMin);
    const double limit = std::max(tol, 4.0 * allowance) - allowance;

    // Depth-first over pieces: a stack of (t0, t1, its n homogeneous
    // control points), the left piece on top so that vertices come in order.
    struct Piece {
        double t0, t1;
        P v1;  // the vertex at t1
    };
    std::vector<Piece> pieces{{0.0, 1.0, end}};
    std::vector<Homogeneous> stack(original);
    std::vector<Homogeneous> split(n), left(n), right(n);
    P v0 = start;
    while (!pieces.empty()) {
        const Piece piece = pieces.back();
        pieces.pop_back();
        const Homogeneous* h = stack.data() + stack.size() - n;
        // Largest distance of a control point from the chord v0 v1.
        const P e = piece.v1 - v0;
        const double ee = glm::dot(e, e);
        double worst = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const P x = P(h[i].wp / h[i].w) - v0;
            const double s = ee > 0.0 ? std::clamp(glm::dot(x, e) / ee, 0.0, 1.0) : 0.0;
            worst = std::max(worst, glm::length(x - s * e));
        }
        const double tm = piece.t0 + 0.5 * (piece.t1 - piece.t0);
        // Depth is bounded by the resolution of t: a piece narrower than
        // 2^-50 of the curve's parameter range is not split again.
        constexpr double kNarrowest = 0x1p-50;
        if (worst <= limit || !(tm > piece.t0 && tm < piece.t1) || piece.t1 - piece.t0 <= kNarrowest) {
            sink(piece.t1, piece.v1);
            v0 = piece.v1;
            stack.resize(stack.size() - n);
            continue;
        }
        // Split at the middle: the left edge of de Casteljau's triangle holds
        // the left half's control points, the right edge the right half's.
        for (std::size_t i = 0; i < n; ++i) split[i] = h[i];
        for (std::size_t r = 0; r < n; ++r) {
            left[r] = split[0];
            right[n - 1 - r] = split[n - 1 - r];
            for (std::size_t i = 0; i + 1 < n - r; ++i)
                split[i] = {0.5 * (split[i].wp + split[i + 1].wp), 0.5 * (split[i].w + split[i + 1].w)};
        }
        stack.resize(stack.size() - n);
        stack.insert(stack.end(), right.begin(), right.end());
        stack.insert(stack.end(), left.begin(), left.end());
        const P vm = evalAt(tm);
        pieces.push_back({tm, piece.t1, piece.v1});
        pieces.push_back({piece.t0, tm, vm});
    }
}

/// The asymptotically smallest number of segments of a polyline within tol
/// of the cubic c: n* = ∫ sqrt(|κ| / (8 tol)) ds
///   = (8 tol)^(-1/2) ∫_0^1 sqrt(|C' × C''| / |C'|) dt,
/// since κ = |C' × C''| / |C'|^3 and ds = |C'| dt (a chord of length ℓ on
/// an arc of curvature κ deviates by κ ℓ^2 / 8). The integrand vanishes at a
/// cusp like sqrt|t - t0|. Integrated by adaptive Simpson's rule to about
/// 1e-9 of the integrand's largest value, or 1e-6 sqrt(extent of the
/// control polygon) where that is larger (rounding noise on straight curves).
[[nodiscard]] double flattenedSegmentEstimate(const CubicBezier<Point2>& c, double tol);
[[nodiscard]] double flattenedSegmentEstimate(const CubicBezier<Point3>& c, double tol);

}  // namespace swept
