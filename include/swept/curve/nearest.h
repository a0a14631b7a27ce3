// The point of a curve nearest to a given point, for any curve of the
// protocol (curve/curve.h).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "swept/curve/curve.h"

namespace swept {

/// Default tolerance of nearestPoint, in model units.
inline constexpr double kDefaultNearestTolerance = 1e-9;

/// A nearest point: its parameter and squared distance |C(t) - q|^2.
struct Nearest {
    double t = 0.0;
    double distanceSquared = 0.0;
};

/// The point of c nearest to q: argmin over the domain of |C(t) - q|^2.
///
/// Global search: |C(t) - q|^2 is sampled at 32 evenly spaced parameters per
/// unit of the domain (at least 32, at most 8192, end points included);
/// every sample that is a discrete local minimum is refined on the bracket
/// of its two neighbours (detail::refineNearest: Newton on
/// (C(t) - q)·C'(t) = 0 with a bisection safeguard, or golden section where
/// the minimum sits on a corner or an end), and the best of all candidates,
/// end points included, is returned.
///
/// Accuracy: the returned point is a local minimum of the distance, moved
/// to within tol (model units, along the curve) of it, so its distance
/// exceeds that local minimum by at most about tol (far less at a smooth
/// minimum). It is the global minimum unless two basins of the distance
/// meet between two samples, which needs curve features finer than the
/// sample spacing (a loop smaller than 1/32 of the parameter range).
template <class C>
[[nodiscard]] Nearest nearestPoint(const C& c, const PointOf<C>& q, double tol = kDefaultNearestTolerance);

}  // namespace swept

// The definitions, private to this header.
#include "swept/curve/detail/nearest.h"
