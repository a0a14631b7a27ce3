#include "swept/mesh/mesh_export.h"

#include <cmath>
#include <unordered_map>

#include <glm/geometric.hpp>

namespace swept {

void orientForExport(Mesh& mesh, UpAxis drawnUp, UpAxis targetUp, double scale) noexcept {
    const auto turn = [drawnUp, targetUp](const glm::vec3& v) { return turnForExport(v, drawnUp, targetUp); };
    const auto s = static_cast<float>(scale);
    for (glm::vec3& p : mesh.positions) p = turn(p) * s;
    for (glm::vec3& n : mesh.normals) n = turn(n);
}

glm::vec3 faceNormal(const Mesh& mesh, std::size_t f) noexcept {
    const glm::dvec3 a(mesh.positions[mesh.indices[3 * f]]), b(mesh.positions[mesh.indices[3 * f + 1]]),
        c(mesh.positions[mesh.indices[3 * f + 2]]);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double length = glm::length(n);
    return length > 0.0 && std::isfinite(length) ? glm::vec3(n / length) : glm::vec3(0.0f);
}

namespace {

bool unitAndFinite(const glm::vec3& n) {
    const float l2 = glm::dot(n, n);
    return std::isfinite(l2) && std::abs(l2 - 1.0f) < 1e-5f;
}

}  // namespace

bool attributesFollowPositions(const Mesh& mesh) noexcept {
    if (!mesh.normalIndices.empty() || !mesh.uvIndices.empty()) return false;
    if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size()) return false;
    return mesh.uvs.empty() || mesh.uvs.size() == mesh.positions.size();
}

bool unitLength(Span<const glm::vec3> normals) noexcept {
    // All of them at once, without a branch, so that the loop vectorises
    // (NaN and infinity fail the comparison too).
    bool unit = true;
    for (const glm::vec3& n : normals) unit &= std::abs(n.x * n.x + n.y * n.y + n.z * n.z - 1.0f) < 1e-5f;
    return unit;
}

bool hasPerVertexAttributes(const Mesh& mesh) noexcept {
    return attributesFollowPositions(mesh) && unitLength(mesh.normals);
}

PerVertexMesh perVertexAttributes(const Mesh& mesh) {
    PerVertexMesh out;
    Mesh& m = out.mesh;
    const std::size_t corners = mesh.indices.size();
    const bool normals = !mesh.normals.empty(), uvs = !mesh.uvs.empty();
    // The common case first: every attribute already per position.
    if (mesh.normalIndices.empty() && mesh.uvIndices.empty()) {
        m = mesh;
        out.source.resize(mesh.positions.size());
        for (std::size_t v = 0; v < out.source.size(); ++v) out.source[v] = static_cast<std::uint32_t>(v);
    } else {
        // Each position keeps its index for the first (normal, uv) a
        // corner gives it; only a corner with another pair (a crease, a
        // seam) makes a vertex more, found again through a hash of the
        // (position, normal, uv) triple. So the common corner costs two
        // array reads, and the hash holds only the few extra vertices.
        constexpr std::uint32_t kNone = 0xffffffffu;
        const std::size_t P = mesh.positions.size();
        m.positions = mesh.positions;
        if (normals) m.normals.assign(P, glm::vec3(0.0f));  // a position no corner uses: fixed below
        if (uvs) m.uvs.assign(P, glm::vec2(0.0f));
        out.source.resize(P);
        for (std::size_t v = 0; v < P; ++v) out.source[v] = static_cast<std::uint32_t>(v);
        std::vector<std::uint32_t> claimedNormal(P, kNone), claimedUv(P, kNone);
        struct Key {
            std::uint32_t p, n, t;
            bool operator==(const Key& o) const noexcept { return p == o.p && n == o.n && t == o.t; }
        };
        struct Hash {
            std::size_t operator()(const Key& k) const noexcept {
                std::uint64_t h = (std::uint64_t{k.p} << 32 | k.n) * 0x9E3779B97F4A7C15ull;
                return static_cast<std::size_t>((h ^ (h >> 29) ^ k.t) * 0xBF58476D1CE4E5B9ull >> 16);
            }
        };
        std::unordered_map<Key, std::uint32_t, Hash> extra;
        m.indices.resize(corners);
        for (std::size_t c = 0; c < corners; ++c) {
            const Key key{mesh.indices[c], normals ? mesh.normalIndex(c) : 0u, uvs ? mesh.uvIndex(c) : 0u};
            if (claimedNormal[key.p] == kNone) {
                claimedNormal[key.p] = key.n;
                claimedUv[key.p] = key.t;
                if (normals) m.normals[key.p] = mesh.normals[key.n];
                if (uvs) m.uvs[key.p] = mesh.uvs[key.t];
            }
            if (claimedNormal[key.p] == key.n && claimedUv[key.p] == key.t) {
                m.indices[c] = key.p;
                continue;
            }
            const auto [it, fresh] = extra.try_emplace(key, static_cast<std::uint32_t>(m.positions.size()));
            if (fresh) {
                m.positions.push_back(mesh.positions[key.p]);
                if (normals) m.normals.push_back(mesh.normals[key.n]);
                if (uvs) m.uvs.push_back(mesh.uvs[key.t]);
                out.source.push_back(key.p);
            }
            m.indices[c] = it->second;
        }
    }
    // Normals a reader takes as they are must be unit: a directionless
    // one gets its first triangle's.
    if (normals) {
        std::vector<std::uint8_t> fixed(m.normals.size(), 0);
        for (std::size_t c = 0; c < corners; ++c) {
            const std::uint32_t v = m.indices[c];
            if (fixed[v] || unitAndFinite(m.normals[v])) continue;
            fixed[v] = 1;
            const glm::vec3 face = faceNormal(m, c / 3);
            const glm::vec3 n = m.normals[v];
            const float l = glm::length(n);
            m.normals[v] = std::isfinite(l) && l > 0.0f ? n / l : face != glm::vec3(0.0f) ? face : glm::vec3(0, 0, 1);
        }
        for (std::size_t v = 0; v < m.normals.size(); ++v)
            if (!fixed[v] && !unitAndFinite(m.normals[v])) m.normals[v] = glm::vec3(0, 0, 1);  // used by no corner
    }
    return out;
}

}  // namespace swept
