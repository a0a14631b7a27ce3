// What the mesh writers must know of a mesh before its file starts, found
// in one pass over its arrays: whether its attributes are per vertex as they
// are (mesh/mesh_export.h), and the bounds of its positions. On a large
// mesh the pass is split between two threads: it reads memory at the rate
// one core can, and nothing else can happen while it runs (the file's
// header depends on it).
#pragma once

#include <glm/vec3.hpp>

#include "swept/mesh/mesh.h"

namespace swept::detail {

struct MeshScan {
    bool perVertex = false;  ///< hasPerVertexAttributes
    /// The smallest and largest of each coordinate over the positions
    /// (when asked for; max and lowest float for a mesh without positions).
    glm::vec3 lo{0.0f}, hi{0.0f};
};

/// Scans `mesh`: perVertex always, the bounds when `bounds`.
[[nodiscard]] MeshScan scanMesh(const Mesh& mesh, bool bounds);

}  // namespace swept::detail
