// Private to the library: evalGridInto's positions and normals of a patch
// or surface written straight into arrays the caller owns (meshPatches and
// meshSurface evaluate into their own sample arrays this way), without the
// partials.
#pragma once

#include "swept/math/span.h"
#include "swept/math/vec.h"
#include "swept/surface/bezier_patch.h"
#include "swept/surface/nurbs_surface.h"

namespace swept::detail {

/// The patch on the grid u × v as evalGridInto evaluates it: point (i, j)
/// into positions[i·v.size() + j] and its unit normal (normalAt's limit where
/// S_u × S_v nearly vanishes) into normals[i·v.size() + j]; both arrays hold
/// u.size()·v.size() elements. Returns false, writing nothing, if the patch is
/// invalid (validate).
bool evalGridPoints(const BezierPatch& patch, Span<const double> u, Span<const double> v, Point3* positions,
                    Vec3* normals);

/// The same for a NURBS surface (parameters clamped to its domain; at an
/// interior knot the span to its right, as evalGridInto).
bool evalGridPoints(const NurbsSurface& surface, Span<const double> u, Span<const double> v, Point3* positions,
                    Vec3* normals);

}  // namespace swept::detail
