// Helpers shared by the tests of sweeps and screws approximated by NURBS
// surfaces (tests/scene, tests/oracle): models, and the parameters at which
// their meshes place vertices, to compare the approximations against.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "swept/io.h"
#include "test_support.h"

namespace swept::test {

inline constexpr const char* kSweeps = R"(circ section 24 0.1
bsp3 path 200 7 [2 0 0] [0 2 1] [-2 0 0] [0 -2 -1] [2 0 0] [0 2 1] [-2 0 0]
gcyl knot section path
circ outer 32 0.5
circ window 32 0.2 center=0.1,0
bez3 bent 150 7 [0 0 0] [1 0 0] [2 0 0] [3 0 0] [3 1 0.5] [3 2 1] [3 3 1]
gcyl pipe outer bent holes=window scale=1,1.5,0.8 twist=90 caps=no
bez2 blade 64 4 [0.2 0] [0.6 0.1] [0.9 0.2] [1 0.4]
circ loop 400 2
gcyl ring window loop twist=180 along=parameter scale=1,2
srev screw 256 blade turns=2.5 pitch=0.7
srev leftScrew 256 blade axis=1,1,0 turns=-1.5 pitch=-0.4 caps=no
)";

/// The parameters at which the exact curve passes through the samples'
/// points (a circle is sampled by angle, its exact form is rational).
inline std::vector<double> parametersOf(const Nurbs& curve, const std::vector<CurveSample>& samples) {
    const Interval d = curve.domain();
    std::vector<double> out;
    for (const CurveSample& c : samples) {
        const auto gap = [&](double u) { return glm::length(curve.eval(u) - c.position); };
        double best = d.lo;
        for (int k = 0; k <= 4096; ++k) {
            const double u = d.lo + (d.hi - d.lo) * k / 4096.0;
            if (gap(u) < gap(best)) best = u;
        }
        double lo = std::max(d.lo, best - (d.hi - d.lo) / 4096.0), hi = std::min(d.hi, best + (d.hi - d.lo) / 4096.0);
        for (int k = 0; k < 100; ++k) {
            const double a = lo + (hi - lo) / 3.0, b = hi - (hi - lo) / 3.0;
            (gap(a) < gap(b) ? hi : lo) = gap(a) < gap(b) ? b : a;
        }
        out.push_back(0.5 * (lo + hi));
        EXPECT_LE(gap(out.back()), 1e-12);
    }
    return out;
}

/// The (u, v) at which the mesh of a gcyl or a screw puts its vertices: u
/// on the profile's exact curve (and the holes'), v on the sweep curve's
/// parameter or the screw's angle, as exactFormOf's approximations take them.
struct MeshParameters {
    std::vector<double> u, v;
};

inline MeshParameters meshParameters(const SwpModel& model, std::size_t k) {
    const SwpObject& o = model.objects[k];
    const SwpObject& profile = model.objects[o.profile.object];
    MeshParameters out;
    out.u = parametersOf(exactCurveOf(profile), sampleObject(profile));
    for (const NameRef& hole : o.holes) {
        const std::vector<double> more =
            parametersOf(exactCurveOf(model.objects[hole.object]), sampleObject(model.objects[hole.object]));
        out.u.insert(out.u.end(), more.begin(), more.end());
    }
    if (o.kind == ObjectKind::Gcyl) {
        for (const CurveSample& c : sampleObject(model.objects[o.sweep.object])) out.v.push_back(c.u);
    } else {
        const std::uint64_t rings = revolutionRings(revolveParamsOf(model, k, {}));
        for (std::uint64_t j = 0; j < rings; ++j)
            out.v.push_back(6.283185307179586 * std::abs(o.turns) * double(j) / double(rings - 1));
    }
    return out;
}

/// The largest distance from a vertex of the mesh to the nearest of
/// `points`: each mesh vertex should have one at its own parameters.
inline double farthestVertex(const BasicMesh<double>& mesh, std::vector<Point3> points) {
    std::sort(points.begin(), points.end(), [](const Point3& a, const Point3& b) { return a.x < b.x; });
    double worst = 0.0;
    for (const auto& position : mesh.positions) {
        const Point3 p(position);
        double nearest = 1e300;
        // Grow the window in x until it holds a point nearer than its width.
        for (double window = 1e-6; nearest > window && window < 1e3; window *= 4) {
            auto lo = std::lower_bound(points.begin(), points.end(), p.x - window,
                                       [](const Point3& a, double x) { return a.x < x; });
            for (auto it = lo; it != points.end() && it->x <= p.x + window; ++it)
                nearest = std::min(nearest, glm::length(*it - p));
        }
        worst = std::max(worst, nearest);
    }
    return worst;
}

}  // namespace swept::test
