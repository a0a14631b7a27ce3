// glTF 2.0 output: one buffer, per mesh a node and a mesh of one triangle primitive
// (POSITION with its bounds, NORMAL, TEXCOORD_0 where the mesh has uvs, UNSIGNED_INT indices) and a
// default metallic-roughness material. GLB holds the buffer in its binary chunk; .gltf text embeds it
// as a data: URI.
#pragma once

#include <ostream>
#include <string>

#include "swept/io/mesh_file.h"

namespace swept {

/// Writes `meshes` to `out`; false, with `error` a sentence, when they do
/// not fit the format or the stream fails.
bool writeGltf(std::ostream& out, Span<const NamedMesh> meshes, bool binary, const MeshFileOptions& options,
               std::string& error);

}  // namespace swept
