// From SWP text to a mesh: a model parsed from a string, its errors (if
// any) printed as file:line:column, and one of its surfaces built by name.
// Prints the surface's counts, and the parser's message for a broken model.
#include <iostream>

#include "swept/io.h"

int main() {
    using namespace swept;
    const char* text =
        "# a torus: a circle of radius 0.5 swept along a circle of radius 2\n"
        "circ profile 16 0.5\n"
        "circ path 32 2\n"
        "gcyl torus profile path\n";

    const ParseResult parsed = parseSwp(text, "torus.swp");
    for (const Diagnostic& d : parsed.errors) std::cerr << formatDiagnostic(d) << '\n';
    if (!parsed.model) return 1;  // set exactly when there are no errors
    const SwpModel& model = *parsed.model;

    const std::optional<std::size_t> torus = model.find("torus");
    if (!torus) return 1;
    const SurfaceMesh<float> mesh = buildSurface<float>(model, *torus, BuildOptions{});
    const MeshCheck check = checkMesh(mesh.mesh);
    std::cout << "torus: " << mesh.mesh.vertexCount() << " vertices, " << mesh.mesh.triangleCount() << " triangles, "
              << (check.watertight() ? "watertight" : "open") << '\n';

    // A broken model is not an exception: no model, and located errors.
    const ParseResult broken = parseSwp("circ profile 16\n", "broken.swp");
    for (const Diagnostic& d : broken.errors) std::cout << formatDiagnostic(d) << '\n';
    return !broken.model && !broken.errors.empty() && judge(check, mesh.closed).ok ? 0 : 1;
}
