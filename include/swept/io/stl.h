// STL output: binary (an 80-byte header, a little-endian triangle count, per triangle its normal from
// the winding, its three corners and a zero attribute word) or ASCII (a solid per mesh, named).
#pragma once

#include <ostream>
#include <string>

#include "swept/io/mesh_file.h"

namespace swept {

/// Writes `meshes` to `out`; false, with `error` a sentence, when they do
/// not fit the format or the stream fails.
bool writeStl(std::ostream& out, Span<const NamedMesh> meshes, const MeshFileOptions& options, std::string& error);

}  // namespace swept
