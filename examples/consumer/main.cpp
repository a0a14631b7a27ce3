// A program that uses an installed swept: it parses a small SWP model from a
// string, builds its one surface, checks the mesh and says what it built.
// Built against the package by CMakeLists.txt beside it (find_package), or by
//   c++ -std=c++17 main.cpp $(pkg-config --cflags --libs swept)
#include <cstddef>
#include <iostream>

#include "swept/mesh/check.h"
#include "swept/scene/build.h"
#include "swept/scene/swp_parse.h"
#include "swept/version.h"

int main() {
    // A torus: a circle of radius 0.5 in 16 samples, swept along a circle of
    // radius 2 in 32.
    const char* text =
        "circ profile 16 0.5\n"
        "circ path 32 2\n"
        "gcyl torus profile path\n";
    const swept::ParseResult parsed = swept::parseSwp(text, "torus.swp");
    if (!parsed.model) {
        for (const swept::Diagnostic& error : parsed.errors) std::cerr << swept::formatDiagnostic(error) << '\n';
        return 1;
    }
    const swept::SwpModel& model = *parsed.model;
    const std::size_t torus = *model.find("torus");
    const swept::SurfaceMesh<float> surface = swept::buildSurface<float>(model, torus, swept::BuildOptions{});
    const swept::MeshCheck check = swept::checkMesh(surface.mesh);

    std::cout << "swept " << swept::kVersionString << '\n'
              << "torus: " << surface.mesh.vertexCount() << " vertices, " << surface.mesh.triangleCount()
              << " triangles, " << (check.watertight() ? "watertight" : "open") << '\n';
    return check.watertight() ? 0 : 1;
}
