// Meshes put together: the parts of one object (a text's glyphs swept or
// revolved one by one) as one mesh, and a part turned inside out.
#pragma once

#include "swept/mesh/mesh.h"

namespace swept {

/// Appends `part` to `into`: its positions, normals and uvs after those of
/// `into`, its triangles with their indices moved along. Where the two index
/// their normals (or uvs) differently (one per position, or apart), both
/// end up indexed apart; uvs are kept only when both have them (or `into`
/// is empty). Into an empty mesh the part is moved, not copied.
template <class Real>
void appendMesh(BasicMesh<Real>& into, BasicMesh<Real>&& part);

/// Turns every triangle of the mesh the other way round (its corners 1 and
/// 2 swapped in every index array) and negates every normal.
template <class Real>
void flipOrientation(BasicMesh<Real>& mesh);

}  // namespace swept
