// Private to the library: evalGridInto's positions and normals of a patch
// or surface written straight into arrays the caller owns (meshPatches and
// meshSurface evaluate into their own sample arrays this way), without the
// partials.
#pragma once

#include <cstddef>
#include <memory>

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

/// A NURBS surface's grid u × v a band of rows at a time, as
/// evalGridPoints gives it, the basis functions computed once. The surface
/// (valid) and the parameters must outlive it.
class SurfaceGridRows {
public:
    SurfaceGridRows(const NurbsSurface& surface, Span<const double> u, Span<const double> v);
    ~SurfaceGridRows();
    SurfaceGridRows(const SurfaceGridRows&) = delete;
    SurfaceGridRows& operator=(const SurfaceGridRows&) = delete;

    /// Rows i0 .. i1 - 1: point (i, j) into positions[(i - i0)·v.size() + j]
    /// and its normal into normals[(i - i0)·v.size() + j].
    void rows(std::size_t i0, std::size_t i1, Point3* positions, Vec3* normals) const;

private:
    struct Tables;
    std::unique_ptr<Tables> tables_;
    const NurbsSurface* surface_;
    Span<const double> u_, v_;
};

}  // namespace swept::detail
