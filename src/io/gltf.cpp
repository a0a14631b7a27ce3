#include "swept/io/gltf.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/common.hpp>
#include <nlohmann/json.hpp>

#include "block_writer.h"
#include "mesh_scan.h"
#include "swept/io/printable.h"
#include "swept/mesh/mesh_export.h"
#include "swept/version.h"

// The JSON is made with nlohmann::json and the binary container written
// here, straight from the meshes' arrays: tinygltf (which the tests read
// the files back with) copies the whole buffer twice on the way out, and
// at 8 M triangles those copies, not the disk, bound the rate.

namespace swept {

namespace {

using nlohmann::json;

constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;
constexpr int kFloat = 5126;
constexpr int kUnsignedInt = 5125;
constexpr int kTriangles = 4;
constexpr std::uint32_t kGlbMagic = 0x46546C67;   // "glTF"
constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kBinChunk = 0x004E4942;   // "BIN\0"

/// The surfaces' colours, one after another (the renderer's light grey
/// first), opaque.
constexpr std::array<std::array<double, 4>, 6> kColours{{
    {0.80, 0.80, 0.78, 1.0},
    {0.85, 0.55, 0.30, 1.0},
    {0.35, 0.55, 0.80, 1.0},
    {0.45, 0.70, 0.40, 1.0},
    {0.75, 0.40, 0.55, 1.0},
    {0.80, 0.72, 0.35, 1.0},
}};

/// One mesh as the buffer holds it: its arrays' places.
struct Placed {
    const Mesh* mesh = nullptr;
    std::uint64_t positions = 0, normals = 0, uvs = 0, indices = 0;  // byte offsets in the buffer
    bool hasNormals = false, hasUvs = false;
};

/// Base64 (RFC 4648) of a byte stream given in pieces, into a BlockWriter.
class Base64 {
public:
    explicit Base64(detail::BlockWriter& w) : w_(w) {}
    void bytes(const void* data, std::size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t k = 0; k < n; ++k) {
            carry_[held_++] = p[k];
            if (held_ == 3) emit(3);
        }
    }
    void finish() {
        if (held_ > 0) emit(held_);
    }

private:
    void emit(int n) {
        static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        const std::uint32_t v = std::uint32_t(carry_[0]) << 16 | std::uint32_t(n > 1 ? carry_[1] : 0) << 8 |
                                std::uint32_t(n > 2 ? carry_[2] : 0);
        w_.reserve();
        w_.put(kDigits[(v >> 18) & 63]);
        w_.put(kDigits[(v >> 12) & 63]);
        w_.put(n > 1 ? kDigits[(v >> 6) & 63] : '=');
        w_.put(n > 2 ? kDigits[v & 63] : '=');
        held_ = 0;
    }
    detail::BlockWriter& w_;
    unsigned char carry_[3] = {};
    int held_ = 0;
};

/// The buffer's bytes in order, as runs of records given to
/// `records(count, size, fill)` (BlockWriter::records): each mesh's
/// positions, normals, uvs (v flipped: glTF's v runs down the image) and
/// indices.
template <class Records>
void bufferRecords(const std::vector<Placed>& placed, Records&& records) {
    for (const Placed& p : placed) {
        const Mesh& m = *p.mesh;
        records(m.positions.size(), 12, [&](std::uint64_t first, std::uint64_t last, char* c) {
            detail::putLittle(c, &m.positions[first].x, 3 * (last - first));
        });
        if (p.hasNormals)
            records(m.normals.size(), 12, [&](std::uint64_t first, std::uint64_t last, char* c) {
                detail::putLittle(c, &m.normals[first].x, 3 * (last - first));
            });
        if (p.hasUvs)
            records(m.uvs.size(), 8, [&](std::uint64_t first, std::uint64_t last, char* c) {
                for (std::uint64_t v = first; v < last; ++v) {
                    const float uv[2] = {m.uvs[v].x, 1.0f - m.uvs[v].y};
                    c = detail::putLittle(c, uv, 2);
                }
            });
        records(m.indices.size(), 4, [&](std::uint64_t first, std::uint64_t last, char* c) {
            detail::putLittle(c, &m.indices[first], last - first);
        });
    }
}

/// The file laid out: the JSON (its buffer's uri `uri`, or none for GLB)
/// and where each mesh's arrays go in the buffer.
struct Layout {
    std::vector<PerVertexMesh> copies;  ///< of the meshes that index normals or uvs apart
    std::vector<Placed> placed;
    std::uint64_t length = 0;  ///< bytes of the buffer
    std::string json;
};

std::optional<Layout> layOut(Span<const NamedMesh> meshes, const MeshFileOptions& options,
                             std::optional<std::string_view> uri, std::string& error) {
    // glTF indexes only vertices: a copy only of a mesh that indexes its
    // normals or uvs apart.
    Layout out;
    std::vector<PerVertexMesh>& copies = out.copies;
    copies.reserve(meshes.size());
    std::vector<Placed>& placed = out.placed;
    json accessors = json::array(), views = json::array(), jsonMeshes = json::array(), materials = json::array(),
         nodes = json::array(), sceneNodes = json::array();
    std::uint64_t& length = out.length;
    const auto view = [&](std::uint64_t bytes, int target) {
        views.push_back({{"buffer", 0}, {"byteOffset", length}, {"byteLength", bytes}, {"target", target}});
        length += bytes;  // every array's size is a multiple of 4: views stay aligned
        return views.size() - 1;
    };
    const auto accessor = [&](std::size_t v, int componentType, std::size_t count, const char* type) {
        accessors.push_back({{"bufferView", v}, {"componentType", componentType}, {"count", count}, {"type", type}});
        return accessors.size() - 1;
    };
    for (std::size_t k = 0; k < meshes.size(); ++k) {
        const Mesh* m = meshes[k].mesh;
        // The positions' bounds and the normals' check in one pass (a copy
        // with attributes per vertex repeats positions, it adds none).
        const detail::MeshScan scan = detail::scanMesh(*m, true);
        const glm::vec3 lo = scan.lo, hi = scan.hi;
        if (!scan.perVertex) {
            copies.push_back(perVertexAttributes(*m));
            m = &copies.back().mesh;
        }
        const std::string name = printableText(meshes[k].name);
        json node = {{"name", name}};
        if (m->triangleCount() > 0) {
            Placed p;
            p.mesh = m;
            p.hasNormals = m->normals.size() == m->positions.size();
            p.hasUvs = m->uvs.size() == m->positions.size();
            json attributes;
            // POSITION with its bounds, as the specification asks.
            p.positions = length;
            const std::size_t position = accessor(view(m->positions.size() * sizeof(glm::vec3), kArrayBuffer), kFloat,
                                                  m->positions.size(), "VEC3");
            accessors[position]["min"] = {lo.x, lo.y, lo.z};
            accessors[position]["max"] = {hi.x, hi.y, hi.z};
            attributes["POSITION"] = position;
            if (p.hasNormals) {
                p.normals = length;
                attributes["NORMAL"] = accessor(view(m->normals.size() * sizeof(glm::vec3), kArrayBuffer), kFloat,
                                                m->normals.size(), "VEC3");
            }
            if (p.hasUvs) {
                p.uvs = length;
                attributes["TEXCOORD_0"] =
                    accessor(view(m->uvs.size() * sizeof(glm::vec2), kArrayBuffer), kFloat, m->uvs.size(), "VEC2");
            }
            p.indices = length;
            const std::size_t indices = accessor(view(m->indices.size() * sizeof(std::uint32_t), kElementArrayBuffer),
                                                 kUnsignedInt, m->indices.size(), "SCALAR");
            // A default material of its own: an open surface shows both sides.
            const std::array<double, 4>& colour = kColours[k % kColours.size()];
            materials.push_back({{"name", name},
                                 {"pbrMetallicRoughness",
                                  {{"baseColorFactor", colour}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.6}}},
                                 {"doubleSided", !meshes[k].closed}});
            jsonMeshes.push_back({{"name", name},
                                  {"primitives",
                                   {{{"attributes", attributes},
                                     {"indices", indices},
                                     {"material", materials.size() - 1},
                                     {"mode", kTriangles}}}}});
            node["mesh"] = jsonMeshes.size() - 1;
            placed.push_back(p);
        }
        nodes.push_back(node);
        sceneNodes.push_back(nodes.size() - 1);
    }
    if (length > std::numeric_limits<std::uint32_t>::max() - 1024) {
        error = "the meshes need more than the 4 GiB a glTF binary buffer can hold";
        return std::nullopt;
    }

    json asset = {{"version", "2.0"}, {"generator", std::string("swept ") + kVersionString}};
    if (!options.description.empty()) asset["extras"] = {{"source", printableText(options.description)}};
    json gltf = {{"asset", asset}, {"scene", 0}, {"scenes", {{{"nodes", sceneNodes}}}}, {"nodes", nodes}};
    if (!jsonMeshes.empty()) {
        gltf["meshes"] = jsonMeshes;
        gltf["materials"] = materials;
        gltf["accessors"] = accessors;
        gltf["bufferViews"] = views;
    }
    if (length > 0) {
        json buffer = {{"byteLength", length}};
        if (uri) buffer["uri"] = std::string(*uri);
        gltf["buffers"] = {buffer};
    }
    out.json = gltf.dump();
    return out;
}

/// The uri of a .gltf's embedded buffer until it is written: replaced by
/// the data: URI, its base64 streamed into place.
constexpr std::string_view kPlaceholder = "swept-buffer-data";

}  // namespace

bool writeGltf(std::ostream& out, Span<const NamedMesh> meshes, bool binary, const MeshFileOptions& options,
               std::string& error, const GltfBuffer& beside) {
    std::optional<Layout> layout = layOut(
        meshes, options,
        binary ? std::nullopt : std::optional<std::string_view>(beside.uri.empty() ? kPlaceholder : beside.uri), error);
    if (!layout) return false;
    const std::uint64_t length = layout->length;
    const std::vector<Placed>& placed = layout->placed;
    std::string& text = layout->json;

    detail::BlockWriter w(out);
    if (binary) {
        // GLB: a 12-byte header, the JSON chunk padded with spaces, the BIN
        // chunk padded with zeros, every chunk 4-byte aligned.
        text.append((4 - text.size() % 4) % 4, ' ');
        const std::uint64_t bin = length > 0 ? 8 + length : 0;
        w.reserve();
        w.u32(kGlbMagic);
        w.u32(2);
        w.u32(static_cast<std::uint32_t>(12 + 8 + text.size() + bin));
        w.u32(static_cast<std::uint32_t>(text.size()));
        w.u32(kJsonChunk);
        w.text(text);
        if (length > 0) {
            w.reserve();
            w.u32(static_cast<std::uint32_t>(length));
            w.u32(kBinChunk);
            bufferRecords(placed, [&](auto... run) { w.records(run...); });
        }
    } else if (!beside.uri.empty()) {
        w.text(text);  // the buffer goes beside: writeGltfBuffer
    } else {
        const std::size_t at = length > 0 ? text.find(kPlaceholder) : std::string::npos;
        if (at == std::string::npos) {
            w.text(text);
        } else {
            w.text(std::string_view(text).substr(0, at));
            w.text("data:application/octet-stream;base64,");
            Base64 base64(w);
            bufferRecords(placed, [&](std::uint64_t count, std::size_t size, const auto& fill) {
                std::array<char, detail::BlockWriter::kClaim> run;
                const std::uint64_t perRun = run.size() / size;
                for (std::uint64_t first = 0; first < count; first += perRun) {
                    const std::uint64_t last = std::min(count, first + perRun);
                    fill(first, last, run.data());
                    base64.bytes(run.data(), static_cast<std::size_t>(last - first) * size);
                }
            });
            base64.finish();
            w.text(std::string_view(text).substr(at + kPlaceholder.size()));
        }
    }
    if (!w.finish()) return (error = "the stream failed", false);
    return true;
}

bool writeGltfBuffer(std::ostream& out, Span<const NamedMesh> meshes, std::string& error) {
    const std::optional<Layout> layout = layOut(meshes, {}, std::nullopt, error);
    if (!layout) return false;
    detail::BlockWriter w(out);
    bufferRecords(layout->placed, [&](auto... run) { w.records(run...); });
    if (!w.finish()) return (error = "the stream failed", false);
    return true;
}

}  // namespace swept
