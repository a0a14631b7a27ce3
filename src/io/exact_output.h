// What the exact-geometry writers (step.cpp, iges.cpp) share: numbers that
// read back exactly, and the properties of a curve or surface that both
// formats state (closed, planar, polynomial).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "swept/curve/nurbs.h"
#include "swept/math/span.h"
#include "swept/math/vec.h"
#include "swept/surface/nurbs_surface.h"

namespace swept::detail {

/// Appends v (finite) as the shortest decimal that reads back as v, always
/// with a decimal point and with `exponentMark` before an exponent, as
/// ISO 10303-21 and IGES write reals: "1.", "0.25", "-0.", "1.E+100",
/// "5.E-324" (with 'E'), "1.5D-07" (with 'D').
void appendReal(std::string& out, double v, char exponentMark);

/// The distinct knots of U and their multiplicities (knotRuns: knots within
/// the knot tolerance count as one, written as the first of them).
struct KnotsWithMultiplicities {
    std::vector<double> knots;
    std::vector<std::size_t> multiplicities;
};
[[nodiscard]] KnotsWithMultiplicities knotsWithMultiplicities(Span<const double> U);

/// Whether a valid curve ends where it starts: C(a) and C(b) of its domain
/// within 1e-12 of the size of its control polygon.
[[nodiscard]] bool endsMeet(const Nurbs& curve);

/// Whether a valid surface closes in a direction: the boundary curves at
/// the two ends of that direction's domain agree within 1e-12 of the net's
/// size at the ends and the middle of every span of the other direction.
[[nodiscard]] bool closesIn(const NurbsSurface& surface, SurfaceDirection direction);

/// The unit normal of a plane that holds every point (within 1e-12 of their
/// extent), nullopt if none does. Points on one line lie in many planes:
/// one of them; a single point, in the plane z = const.
[[nodiscard]] std::optional<Vec3> planeOf(Span<const Point3> points);

/// A surface's weights, 1 each where it has none.
[[nodiscard]] std::vector<double> weightsOf(const NurbsSurface& surface);

}  // namespace swept::detail
