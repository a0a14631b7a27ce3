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
/// diagonal of the mesh's box) of the plane through the loop's centroid
/// with the loop's Newell normal. Its region (fillContours, non-zero) is
/// triangulated on the loop's own vertices, winding each boundary edge the
/// other way from its triangle, so that the mesh stays consistently
/// oriented and the cap faces out of the side the surface bounds; one
/// normal per cap (±the plane's), and when the mesh has uvs, the loop's
/// coordinates in the plane. A vertex met twice on a loop, a loop the fill
/// fails on, or one that is not flat stays open. The mesh must index its
/// normals separately (normalIndices), as patch meshes do.
template <class Real>
BoundaryCaps capPlanarBoundaries(BasicMesh<Real>& mesh, double flatness = 1e-9);

}  // namespace swept
