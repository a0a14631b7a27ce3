#include "swept/io/ply.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

#include "block_writer.h"
#include "mesh_scan.h"
#include "swept/io/printable.h"
#include "swept/mesh/mesh_export.h"

namespace swept {

bool writePly(std::ostream& out, Span<const NamedMesh> meshes, const MeshFileOptions& options, std::string& error) {
    // PLY indexes only vertices: each mesh with its attributes per vertex
    // (a copy only of those that index them apart).
    std::vector<PerVertexMesh> copies;
    copies.reserve(meshes.size());
    std::vector<const Mesh*> split;
    std::uint64_t vertices = 0, faces = 0;
    bool normals = !meshes.empty(), uvs = !meshes.empty();
    for (const NamedMesh& m : meshes) {
        if (detail::scanMesh(*m.mesh, false).perVertex) {
            split.push_back(m.mesh);
        } else {
            copies.push_back(perVertexAttributes(*m.mesh));
            split.push_back(&copies.back().mesh);
        }
        const Mesh& s = *split.back();
        vertices += s.positions.size();
        faces += s.triangleCount();
        normals = normals && s.normals.size() == s.positions.size();
        uvs = uvs && s.uvs.size() == s.positions.size();
    }
    if (vertices > std::numeric_limits<std::uint32_t>::max()) {
        error = std::to_string(vertices) + " vertices are more than uint indices can number";
        return false;
    }

    detail::BlockWriter w(out);
    w.text("ply\n");
    w.text(options.ascii ? "format ascii 1.0\n" : "format binary_little_endian 1.0\n");
    if (!options.description.empty()) {
        w.text("comment ");
        w.text(printableText(options.description));
        w.text("\n");
    }
    std::uint64_t firstFace = 0;
    for (std::size_t k = 0; k < meshes.size(); ++k) {
        const std::uint64_t count = split[k]->triangleCount();
        w.text("comment surface ");
        w.text(printableText(meshes[k].name));
        w.text(": faces ");
        w.reserve();
        w.whole(firstFace);
        w.text(" to ");
        w.whole(firstFace + count);
        w.text("\n");
        firstFace += count;
    }
    w.text("element vertex ");
    w.reserve();
    w.whole(vertices);
    w.text("\nproperty float x\nproperty float y\nproperty float z\n");
    if (normals) w.text("property float nx\nproperty float ny\nproperty float nz\n");
    if (uvs) w.text("property float s\nproperty float t\n");
    w.text("element face ");
    w.reserve();
    w.whole(faces);
    w.text("\nproperty list uchar uint vertex_indices\nend_header\n");

    const auto number = [&](float v) {
        if (options.ascii)
            w.decimal(v);
        else
            w.f32(v);
    };
    const auto separator = [&](char c) {
        if (options.ascii) w.put(c);
    };
    for (const Mesh* s : split) {
        const Mesh& m = *s;
        if (!options.ascii) {
            // A vertex's floats as one record, its layout fixed per loop.
            const auto records = [&](auto withNormals, auto withUvs) {
                constexpr bool N = decltype(withNormals)::value, T = decltype(withUvs)::value;
                constexpr std::size_t bytes = 4 * (3 + (N ? 3 : 0) + (T ? 2 : 0));
                w.records(m.positions.size(), bytes, [&](std::uint64_t first, std::uint64_t last, char* c) {
                    for (std::uint64_t v = first; v < last; ++v) {
                        c = detail::putLittle(c, &m.positions[v].x, 3);
                        if constexpr (N) c = detail::putLittle(c, &m.normals[v].x, 3);
                        if constexpr (T) c = detail::putLittle(c, &m.uvs[v].x, 2);
                    }
                });
            };
            using Yes = std::true_type;
            using No = std::false_type;
            if (normals && uvs)
                records(Yes{}, Yes{});
            else if (normals)
                records(Yes{}, No{});
            else if (uvs)
                records(No{}, Yes{});
            else
                records(No{}, No{});
            continue;
        }
        for (std::size_t v = 0; v < m.positions.size(); ++v) {
            w.reserve();
            number(m.positions[v].x), separator(' '), number(m.positions[v].y), separator(' ');
            number(m.positions[v].z);
            if (normals) {
                separator(' '), number(m.normals[v].x), separator(' '), number(m.normals[v].y), separator(' ');
                number(m.normals[v].z);
            }
            if (uvs) separator(' '), number(m.uvs[v].x), separator(' '), number(m.uvs[v].y);
            separator('\n');
        }
    }
    std::uint32_t base = 0;
    for (const Mesh* s : split) {
        const Mesh& m = *s;
        if (!options.ascii) {
            // 13-byte records: the count, then the vertices.
            const std::uint32_t* index = m.indices.data();
            w.records(m.triangleCount(), 13, [&](std::uint64_t first, std::uint64_t last, char* c) {
                for (std::uint64_t f = first; f < last; ++f, c += 13) {
                    const std::uint32_t face[3] = {base + index[3 * f], base + index[3 * f + 1],
                                                   base + index[3 * f + 2]};
                    c[0] = 3;
                    detail::putLittle(c + 1, face, 3);
                }
            });
            base += static_cast<std::uint32_t>(m.positions.size());
            continue;
        }
        for (std::size_t c = 0; c < m.indices.size(); c += 3) {
            w.reserve();
            w.text("3");
            for (std::size_t k = 0; k < 3; ++k) w.put(' '), w.whole(base + m.indices[c + k]);
            w.put('\n');
        }
        base += static_cast<std::uint32_t>(m.positions.size());
    }
    if (!w.finish()) return (error = "the stream failed", false);
    return true;
}

}  // namespace swept
