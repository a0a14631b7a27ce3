#include "swept/io/stl.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include <glm/geometric.hpp>
#include "block_writer.h"
#include "swept/io/printable.h"

namespace swept {

namespace {

/// An ASCII STL solid's name: one word of printable text (STL readers take
/// the rest of the line, or its first word), "surface" when empty.
std::string solidName(std::string_view name) {
    std::string s = printableText(name);
    for (char& c : s)
        if (c == ' ' || c == '\t') c = '_';
    return s.empty() ? "surface" : s;
}

void vec3Text(detail::BlockWriter& w, const glm::vec3& v) {
    w.decimal(v.x);
    w.put(' ');
    w.decimal(v.y);
    w.put(' ');
    w.decimal(v.z);
}

/// A facet's normal from its winding, in floats, scaled by the reciprocal
/// of its length: exact enough for a normal that readers mostly recompute,
/// and at the writer's rate; zero for a triangle of no area.
inline glm::vec3 facetNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float length = std::sqrt(glm::dot(n, n));
    return n * (length > 0.0f && length <= std::numeric_limits<float>::max() ? 1.0f / length : 0.0f);
}

}  // namespace

bool writeStl(std::ostream& out, Span<const NamedMesh> meshes, const MeshFileOptions& options, std::string& error) {
    detail::BlockWriter w(out);
    if (options.ascii) {
        for (const NamedMesh& m : meshes) {
            const std::string name = solidName(m.name);
            w.text("solid ");
            w.text(name);
            w.text("\n");
            const Mesh& mesh = *m.mesh;
            for (std::size_t f = 0; f < mesh.triangleCount(); ++f) {
                w.reserve();
                w.text("facet normal ");
                const std::uint32_t* index = &mesh.indices[3 * f];
                vec3Text(w, facetNormal(mesh.positions[index[0]], mesh.positions[index[1]], mesh.positions[index[2]]));
                w.text("\nouter loop\n");
                for (std::size_t k = 0; k < 3; ++k) {
                    w.reserve();
                    w.text("vertex ");
                    vec3Text(w, mesh.positions[mesh.indices[3 * f + k]]);
                    w.put('\n');
                }
                w.text("endloop\nendfacet\n");
            }
            w.text("endsolid ");
            w.text(name);
            w.text("\n");
        }
        if (!w.finish()) return (error = "the stream failed", false);
        return true;
    }

    std::uint64_t triangles = 0;
    for (const NamedMesh& m : meshes) triangles += m.mesh->triangleCount();
    if (triangles > std::numeric_limits<std::uint32_t>::max()) {
        error = std::to_string(triangles) + " triangles are more than a binary STL file can count (4294967295)";
        return false;
    }
    // The header must not begin with "solid": readers take such a file for ASCII.
    char header[80] = {};
    const std::string text = "binary STL" + (options.description.empty() ? std::string(" from swept")
                                                                         : ", " + printableText(options.description));
    std::copy_n(text.begin(), std::min<std::size_t>(text.size(), sizeof header), header);
    w.text(std::string_view(header, sizeof header));
    w.reserve();
    w.u32(static_cast<std::uint32_t>(triangles));
    for (const NamedMesh& m : meshes) {
        const std::uint32_t* index = m.mesh->indices.data();
        const glm::vec3* p = m.mesh->positions.data();
        // Records of 50 bytes: the facet normal, the corners, a zero
        // attribute word.
        w.records(m.mesh->triangleCount(), 50, [&](std::uint64_t first, std::uint64_t last, char* c) {
            for (std::uint64_t f = first; f < last; ++f, c += 50) {
                const std::uint32_t* t = index + 3 * f;
                const glm::vec3 a = p[t[0]], b = p[t[1]], d = p[t[2]];
                const glm::vec3 n = facetNormal(a, b, d);
                const float record[12] = {n.x, n.y, n.z, a.x, a.y, a.z, b.x, b.y, b.z, d.x, d.y, d.z};
                detail::putLittle(c, record, 12);
                c[48] = c[49] = 0;
            }
        });
    }
    if (!w.finish()) return (error = "the stream failed", false);
    return true;
}

}  // namespace swept
