// Planar caps on a mesh's open boundaries: the ends of a loft through
// closed sections, or any surface whose holes are flat.
#pragma once

#include <cstddef>

#include "swept/mesh/mesh.h"

namespace swept {

/// What capPlanarBoundaries did.
struct BoundaryCaps {
    std::size_t loops = 0;   ///< boundary loops found
    std::size_t capped = 0;  ///< of them, flat enough to cap and capped
};

/// Closes every boundary loop of the mesh that lies in a plane: a loop is a
/// cycle of boundary edges (each used by one triangle), followed vertex to
/// vertex; it is flat when every vertex lies within `flatness` × (the
/// diagonal of the mesh's box; at least 8 units of Real's epsilon, what
/// rounding a turned plane's points to Real leaves) of the plane through
/// the loop's centroid with the loop's Newell normal. The flat loops of one plane are one cap:
/// an outline with the holes inside it (their loops run the other way
/// about the plane's normal, as a consistently wound mesh has them), filled
/// together (fillContours, non-zero) on the loops' own vertices, winding
/// each boundary edge the other way from its triangle, so that the mesh
/// stays consistently oriented and the cap faces out of the side the
/// surface bounds; one normal per side of a cap (±the plane's), and when
/// the mesh has uvs, the loops' coordinates in the plane. A vertex met
/// twice on a loop, loops the fill fails on or that cross, and loops that
/// are not flat stay open. The mesh must have a normal at every corner
/// (per position, or indexed); the caps' corners index their own.
template <class Real>
BoundaryCaps capPlanarBoundaries(BasicMesh<Real>& mesh, double flatness = 1e-9);

}  // namespace swept
