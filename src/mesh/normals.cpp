#include "swept/mesh/normals.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace swept {

void setVertexNormals(Mesh& mesh) {
    std::vector<glm::dvec3> sum(mesh.positions.size(), glm::dvec3(0.0));
    for (std::size_t f = 0; f < mesh.triangleCount(); ++f) {
        const std::uint32_t* c = &mesh.indices[3 * f];
        const glm::dvec3 p[3] = {glm::dvec3(mesh.positions[c[0]]), glm::dvec3(mesh.positions[c[1]]),
                                 glm::dvec3(mesh.positions[c[2]])};
        const glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
        const double length = glm::length(n);
        if (!(length > 0.0)) continue;
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
            const double la = glm::length(a), lb = glm::length(b);
            if (!(la > 0.0 && lb > 0.0)) continue;
            const double angle = std::acos(std::fmax(-1.0, std::fmin(1.0, glm::dot(a, b) / (la * lb))));
            sum[c[k]] += angle * (n / length);
        }
    }
    mesh.normals.resize(mesh.positions.size());
    mesh.normalIndices.clear();
    for (std::size_t v = 0; v < sum.size(); ++v) {
        const double length = glm::length(sum[v]);
        mesh.normals[v] = length > 0.0 ? glm::vec3(sum[v] / length) : glm::vec3(0.0f, 0.0f, 1.0f);
    }
}

}  // namespace swept
