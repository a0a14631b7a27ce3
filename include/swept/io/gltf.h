// glTF 2.0 output: one buffer, per mesh a node and a mesh of one triangle primitive
// (POSITION with its bounds, NORMAL, TEXCOORD_0 where the mesh has uvs, UNSIGNED_INT indices) and a
// default metallic-roughness material. GLB holds the buffer in its binary chunk; .gltf text embeds it
// as a data: URI, or names a .bin file beside it.
#pragma once

#include <ostream>
#include <string>
#include <string_view>

#include "swept/io/mesh_file.h"

namespace swept {

/// Where a .gltf's buffer goes when it is not embedded: the URI its JSON
/// names it by, relative to the .gltf ("model.bin", percent-encoded), and
/// written by writeGltfBuffer.
struct GltfBuffer {
    std::string_view uri;  ///< empty: embedded as a data: URI
};

/// Writes `meshes` to `out` (GLB when `binary`, else .gltf JSON with its
/// buffer embedded, or naming `beside.uri`); false, with `error` a
/// sentence, when they do not fit the format or a stream fails.
bool writeGltf(std::ostream& out, Span<const NamedMesh> meshes, bool binary, const MeshFileOptions& options,
               std::string& error, const GltfBuffer& beside = {});

/// The buffer of writeGltf's .gltf for the same meshes, for the file its
/// `beside.uri` names.
bool writeGltfBuffer(std::ostream& out, Span<const NamedMesh> meshes, std::string& error);

}  // namespace swept
