// What the surface generators share: the convention they follow and their result.
#pragma once

#include "swept/mesh/mesh.h"

namespace swept {

/// Which set of rules a generator follows.
enum class Convention {
    /// swept's own: a closed surface shares its seam vertices (watertight),
    /// profile points on the axis of a revolution are welded into one pole
    /// vertex (no zero-area triangles), repeated samples are dropped, a corner
    /// of the profile keeps two normals (a crease), normals point out of the
    /// enclosed volume whichever way the profile runs, and uvs are arc length.
    Swept,
    /// The MIT 6.837 reference solution, vertex for vertex (reference README
    /// §8.6–8.8): a copy of every sample on every ring, normals the negated
    /// curve normals (outward only for the course's profile orientation), no
    /// welding, no uvs.
    Mit6837,
};

/// What a surface's texture coordinates measure (swept's convention only).
enum class UvMode {
    /// u along the profile and v along the sweep, both in model units, so a
    /// texture keeps its aspect however long the surface is: u is the
    /// profile's arc length; v the sweep's arc length for a generalized
    /// cylinder, and for a revolution the angle times the profile's largest
    /// distance from the axis (true lengths on the widest ring).
    ArcLength,
    /// u and v in [0, 1]: the fractions of those lengths (of the turn for a
    /// revolution).
    Unit,
};

/// A generated surface and whether it is meant to be closed (watertight).
template <class Real>
struct SurfaceMesh {
    BasicMesh<Real> mesh;
    bool closed = false;  ///< encloses a volume: no boundary edges expected
};

}  // namespace swept
