// A lathe: a vase profile (radius, height) revolved about y into a closed,
// watertight mesh, checked and written as OBJ. Prints the mesh's counts.
//
//   swept-example-lathe [vase.obj]
#include <fstream>
#include <iostream>
#include <optional>
#include <vector>

#include "swept/io.h"  // the core (swept/swept.h), and the OBJ writer

int main(int argc, char** argv) {
    using namespace swept;
    // The profile as a uniform cubic B-spline in the xy-plane, x the radius
    // and y the height. Its tripled end points lie on the axis: the curve
    // starts and ends there, so the surface closes with one vertex per pole.
    const std::vector<Point3> profile = {{0, 0, 0},     {0, 0, 0},     {0, 0, 0},     {0.9, 0, 0},
                                         {1.2, 0.8, 0}, {0.5, 1.8, 0}, {0.4, 2.4, 0}, {0.7, 3, 0},
                                         {0, 3, 0},     {0, 3, 0},     {0, 3, 0}};
    const std::optional<PiecewiseCubic> curve = uniformCubicBSpline(profile);  // nullopt below 4 points
    if (!curve) return 1;
    const std::vector<CurveSample> samples = sampleUniform(*curve, 8);  // 8 steps per piece

    RevolveParams params;  // about y, swept's convention: welded poles, outward normals
    params.steps = 48;     // rings per turn
    const SurfaceMesh<float> vase = revolveProfile<float>(samples, params);

    const MeshCheck check = checkMesh(vase.mesh);
    std::cout << samples.size() << " profile samples, " << vase.mesh.vertexCount() << " vertices, "
              << vase.mesh.triangleCount() << " triangles, " << (check.watertight() ? "watertight" : "open") << '\n';

    std::ofstream out(argc > 1 ? argv[1] : "vase.obj", std::ios::binary);
    ObjWriter writer(out, ObjFlavor::Swept);
    writer.write(vase.mesh, "vase");
    return writer.finish() && judge(check, vase.closed).ok ? 0 : 1;
}
