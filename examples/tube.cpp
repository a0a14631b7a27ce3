// The library example of README.md: a closed tube around a knot, checked and
// written as OBJ to standard output. Built and run by the tests.
#include <iostream>
#include <vector>

#include "swept/curve/piecewise_cubic.h"
#include "swept/frame/rotation_minimizing.h"
#include "swept/io/obj.h"
#include "swept/mesh/check.h"
#include "swept/sampling/uniform_sampling.h"
#include "swept/surface/sweep.h"

int main() {
    using namespace swept;
    // A closed uniform cubic B-spline: the last three points repeat the first three.
    const std::vector<Point3> controlPoints = {{2, 0, 0}, {0, 2, 1}, {-2, 0, 0}, {0, -2, -1},
                                               {2, 0, 0}, {0, 2, 1}, {-2, 0, 0}};
    const auto path = uniformCubicBSpline(controlPoints);          // std::optional<PiecewiseCubic>
    const auto samples = sampleUniform(*path, 32);                 // positions, derivatives, tangents
    const auto frames = rotationMinimizingFrames(samples).frames;  // origin, tangent, normal, binormal
    const auto ring = sampleCircle(Circle{{0, 0}, 0.1}, 24);
    const SurfaceMesh<float> tube = sweepAlong<float>(ring, frames, SweepParams{});

    const MeshCheck check = checkMesh(tube.mesh);
    std::cerr << tube.mesh.vertexCount() << " vertices, " << tube.mesh.triangleCount() << " triangles, "
              << (check.watertight() ? "watertight" : "open") << ", volume " << check.signedVolume << '\n';
    ObjWriter writer(std::cout, ObjFlavor::Swept);
    writer.write(tube.mesh, "tube");
    return writer.finish() && judge(check, tube.closed).ok ? 0 : 1;
}
