// 3MF output through lib3mf (the consortium's library): one mesh object per mesh, its name kept, of
// type model where it encloses a volume and surface otherwise, each placed once in the build, in the
// unit given.
#pragma once

#include <ostream>
#include <string>

#include "swept/io/mesh_file.h"

namespace swept {

/// Writes `meshes` to `out`; false, with `error` a sentence, when they do
/// not fit the format or the stream fails.
bool writeThreeMf(std::ostream& out, Span<const NamedMesh> meshes, const MeshFileOptions& options, std::string& error);

}  // namespace swept
