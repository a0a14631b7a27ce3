// Surfaces traced by a profile's control points: a profile moved along a
// path by affine maps (a sweep's frames, a screw's turn and rise) traces
// the surface S(u, t) = sum_i R_i(u) Q_i(t), where R_i are the profile's
// rational basis functions and Q_i(t) the path its control point i follows
// (an affine map commutes with the affine combination). Fitting every path
// Q_i by a B-spline Q~_i on knots they share gives a NURBS surface, and
// because the R_i are non-negative and sum to one,
//   |S(u, t) - S~(u, t)| <= max_i |Q_i(t) - Q~_i(t)|
// at every (u, t): the surface is as close as its worst path.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "swept/curve/nurbs.h"
#include "swept/math/span.h"
#include "swept/math/vec.h"
#include "swept/surface/nurbs_surface.h"

namespace swept {

/// The paths of m control points sampled at increasing parameters t_j:
/// row j holds Q_0(t_j) .. Q_{m-1}(t_j). The samples are cut into pieces at
/// `breaks` (sample indices, the first 0 and the last t.size() - 1), where a
/// path may turn a corner; each piece's count of sample steps must be a
/// multiple of the fit's `every`.
struct PathSamples {
    std::size_t paths = 0;  ///< m
    std::vector<double> t;
    std::vector<Point3> points;  ///< t.size() rows of m
    std::vector<std::size_t> breaks;
};

/// The paths fitted: cubic B-splines on shared knots, clamped, each piece
/// of the samples its own stretch between knots of multiplicity 3 (C0 at the
/// breaks, C2 inside them). Control point k of path i is points[k m + i].
struct PathFit {
    std::vector<double> knots;
    std::vector<Point3> points;
    /// The largest distance |Q_i(t_j) - Q~_i(t_j)| over every sample: the
    /// fit interpolates every `every`-th one, the others check it.
    double deviation = 0.0;
};

/// Interpolates every path at every `every`-th sample of each piece (the
/// piece's ends included; every >= 1, at least 3 interpolation steps per
/// piece), by interpolateValues on averaged knots, and measures the fit at
/// all samples. nullopt if the samples are not as PathSamples says, a
/// number is not finite or an interpolation fails.
[[nodiscard]] std::optional<PathFit> fitPaths(const PathSamples& samples, std::size_t every);

/// The surface the fitted paths give a profile whose control points they
/// are: degree and knots in u from the profile, cubic in v on the fit's
/// knots: P_ij (i along u) is control point j of path i, and w_ij the
/// profile's w_i (no weights if the profile's are all equal). `fit` must hold profile.points.size() paths.
[[nodiscard]] NurbsSurface surfaceOfPaths(const Nurbs& profile, const PathFit& fit);

/// The ruled surface between two placements of a profile, `from` and `to`
/// (its control points moved, m each): degree 1 in v on [0, 1], the
/// profile's weights. Where a sweep turns a corner, the band its mesh
/// spans between the arriving and the leaving ring.
[[nodiscard]] NurbsSurface ruledBetween(const Nurbs& profile, Span<const Point3> from, Span<const Point3> to);

/// The profile run backwards: the same curve with its parameter reversed,
/// u -> a + b - u on its domain [a, b] (knots mirrored, points and weights
/// reversed), which turns the surfaces built from it inside out.
[[nodiscard]] Nurbs reversed(const Nurbs& curve);

}  // namespace swept
