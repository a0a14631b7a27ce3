// PLY output: one vertex element (x y z, nx ny nz, s t where the meshes have them) and one face
// element (vertex_indices as a list of uchar count and uint indices), binary_little_endian 1.0 or
// ascii 1.0. PLY has no objects: the meshes share one vertex and one face list, their names and face
// ranges in comments.
#pragma once

#include <ostream>
#include <string>

#include "swept/io/mesh_file.h"

namespace swept {

/// Writes `meshes` to `out`; false, with `error` a sentence, when they do
/// not fit the format or the stream fails.
bool writePly(std::ostream& out, Span<const NamedMesh> meshes, const MeshFileOptions& options, std::string& error);

}  // namespace swept
