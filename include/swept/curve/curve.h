// The generic curve protocol, provided once for every curve type through its
// member functions.
//
// Generic algorithms (arc length, nearest point, curvature, flattening,
// sampling, continuity) work on any curve type C through four free functions
// in namespace swept, found by argument-dependent lookup:
//
//     Interval domainOf(const C& c) noexcept;              // parameter interval [lo, hi]
//     P evalAt(const C& c, double t) noexcept;             // C(t), P = Point2 or Point3
//     V derivativeAt(const C& c, double t) noexcept;       // C'(t), exact
//     V secondDerivativeAt(const C& c, double t) noexcept; // C''(t), exact
//
// - The derivatives are exact (from the curve's own derivative, e.g. the
//   hodograph of a Bézier segment), never finite differences.
// - Parameters outside the domain are clamped to it (NaN to its start), so a
//   generic algorithm may evaluate at lo and hi without care for rounding
//   just past them.
// - V is the vector type of P (Point2 and Vec2 are one type, as are Point3
//   and Vec3).
// - At an interior joint of a piecewise curve the derivatives are those of
//   the following piece (the convention of PiecewiseCubic::locate).
//
// A curve type gets the protocol from the templates below by its members:
//
//     Interval domain() const;        // optional: without it the domain is [0, 1]
//     P eval(double t) const;         // C(t) for t in the domain
//     and either
//       V derivative(double t) const;       // C'(t)
//       V secondDerivative(double t) const; // C''(t)
//     or, for a Bézier segment, its hodograph as a curve one degree lower
//       D derivative() const;         // C' as a curve (or, for a line, its constant vector)
//
// Every curve header includes this one: the Bézier segments (bezier.h),
// BezierCurve of any degree (bezier_curve.h), PiecewiseCubic, BSpline, Nurbs,
// the Hermite segments and splines, and BezierChain all provide the protocol
// this way; Catmull-Rom and natural splines are PiecewiseCubic curves.
#pragma once

#include <type_traits>
#include <utility>

#include "swept/math/interval.h"
#include "swept/math/vec.h"

namespace swept {

// ---- Which members a curve type has (the detection idiom of C++17) ----

template <class C>
using MemberDomain = decltype(std::declval<const C&>().domain());
template <class C>
using MemberEval = decltype(std::declval<const C&>().eval(0.0));
template <class C>
using MemberDerivativeAt = decltype(std::declval<const C&>().derivative(0.0));
template <class C>
using MemberSecondDerivativeAt = decltype(std::declval<const C&>().secondDerivative(0.0));
template <class C>
using MemberHodograph = decltype(std::declval<const C&>().derivative());

template <template <class> class Member, class C, class = void>
struct HasMember : std::false_type {};
template <template <class> class Member, class C>
struct HasMember<Member, C, std::void_t<Member<C>>> : std::true_type {};
/// Whether C has the member that Member names (one of the aliases above).
template <template <class> class Member, class C>
inline constexpr bool hasMember = HasMember<Member, C>::value;

/// Whether C follows the protocol through its members: eval(t) and a
/// derivative, as a function of t or as a curve.
template <class C>
inline constexpr bool isMemberCurve = hasMember<MemberEval, C> &&
                                      (hasMember<MemberDerivativeAt, C> || hasMember<MemberHodograph, C>);

// ---- The protocol ----

/// The member domain(), or [0, 1] for a segment without one.
template <class C, std::enable_if_t<isMemberCurve<C>, int> = 0>
[[nodiscard]] constexpr Interval domainOf(const C& c) noexcept {
    if constexpr (hasMember<MemberDomain, C>)
        return c.domain();
    else
        return {0.0, 1.0};
}

/// t clamped to the domain d; NaN maps to d.lo.
[[nodiscard]] constexpr double clampTo(const Interval& d, double t) noexcept {
    return t > d.lo ? (t < d.hi ? t : d.hi) : d.lo;
}

/// C(t), t clamped to the domain.
template <class C, std::enable_if_t<isMemberCurve<C>, int> = 0>
[[nodiscard]] constexpr auto evalAt(const C& c, double t) noexcept {
    return c.eval(clampTo(domainOf(c), t));
}

/// C'(t): the member derivative(t), or the hodograph evaluated at t.
template <class C, std::enable_if_t<isMemberCurve<C>, int> = 0>
[[nodiscard]] constexpr auto derivativeAt(const C& c, double t) noexcept {
    if constexpr (hasMember<MemberDerivativeAt, C>) {
        return c.derivative(clampTo(domainOf(c), t));
    } else {
        using D = MemberHodograph<C>;
        if constexpr (isMemberCurve<D>)
            return evalAt(c.derivative(), t);
        else
            return c.derivative();  // a line: the constant direction
    }
}

/// C''(t): the member secondDerivative(t), or the derivative of the
/// hodograph at t (zero for a line).
template <class C, std::enable_if_t<isMemberCurve<C>, int> = 0>
[[nodiscard]] constexpr auto secondDerivativeAt(const C& c, double t) noexcept {
    if constexpr (hasMember<MemberSecondDerivativeAt, C>) {
        return c.secondDerivative(clampTo(domainOf(c), t));
    } else {
        using D = MemberHodograph<C>;
        if constexpr (isMemberCurve<D>)
            return derivativeAt(c.derivative(), t);
        else
            return D(0.0);
    }
}

/// The point type of a curve type C under the protocol (Point2 or Point3).
template <class C>
using PointOf = decltype(evalAt(std::declval<const C&>(), 0.0));

}  // namespace swept
