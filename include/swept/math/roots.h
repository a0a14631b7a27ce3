// Real roots of polynomials.
#pragma once

#include <vector>

#include "swept/math/span.h"

namespace swept {

/// Roots in the open interval (0, 1) of the polynomial with Bernstein
/// coefficients b_0..b_m (degree m = b.size() - 1), sorted ascending.
///
/// Isolation by Bernstein subdivision at midpoints: by the variation
/// diminishing property an interval whose coefficients have no sign change
/// holds no root, and one with exactly one change and opposite end values
/// holds exactly one, which is then polished by Newton's method safeguarded
/// by bisection to about one ulp. Intervals that keep two or more changes
/// down to width 2^-26 hold a multiple root or a cluster (a tangency, e.g. a
/// double root of the derivative): their midpoint is reported once, which
/// locates a double root to about sqrt(eps) ~ 1.5e-8, the limit set by
/// rounding. Distinct roots closer than that are reported as one. The
/// identically zero polynomial reports no roots.
[[nodiscard]] std::vector<double> bernsteinRoots(Span<const double> b);

}  // namespace swept
