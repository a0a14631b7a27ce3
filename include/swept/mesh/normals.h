// Vertex normals for a mesh that has none (one made from bare triangles).
#pragma once

#include "swept/mesh/mesh.h"

namespace swept {

/// Sets one unit normal per position (normalIndices emptied): the sum of
/// the normals of the triangles around it, each weighted by its angle at
/// that corner (Thürmer and Wüthrich 1998, so that how a flat region is cut
/// into triangles does not tilt it), computed in double from the winding
/// (counter-clockwise seen from the side the normal points to). A position
/// that no triangle of non-zero area uses gets +z.
void setVertexNormals(Mesh& mesh);

}  // namespace swept
