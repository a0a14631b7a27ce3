// Helpers shared by the surface tests: profiles, closed forms for meshes of
// revolution, and mesh queries.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iomanip>
#include <ostream>
#include <vector>

#include <gtest/gtest.h>

#include "swept/curve/piecewise_cubic.h"
#include "swept/frame/rotation_minimizing.h"
#include "swept/mesh/check.h"
#include "swept/sampling/uniform_sampling.h"
#include "swept/surface/revolve.h"
#include "swept/surface/sweep.h"
#include "test_support.h"

namespace swept::test {

/// The samples of a curve run backwards: positions reversed, and each
/// sample leaves the way it used to arrive.
inline std::vector<CurveSample> reversed(const std::vector<CurveSample>& s) {
    std::vector<CurveSample> r(s.rbegin(), s.rend());
    for (CurveSample& c : r) {
        const Vec3 t = c.tangent;
        c.tangent = -c.tangentIn;
        c.tangentIn = -t;
        c.d1 = -c.d1;
    }
    return r;
}

/// The samples mirrored in the plane x = 0 (which reverses the sense of turning).
inline std::vector<CurveSample> mirroredX(const std::vector<CurveSample>& s) {
    std::vector<CurveSample> r = s;
    for (CurveSample& c : r) {
        c.position.x = -c.position.x;
        c.tangent.x = -c.tangent.x;
        c.tangentIn.x = -c.tangentIn.x;
        c.d1.x = -c.d1.x;
        c.d2.x = -c.d2.x;
    }
    return r;
}

/// A profile polygon in (ρ, h) coordinates.
struct Polygon2 {
    std::vector<Point2> points;
};

/// Exact volume and area of the polyhedron swept by revolving a profile
/// polygon in `rings` discrete steps (each band between rings is a planar
/// isosceles trapezoid). A slice at height h of the solid is a set of
/// nested regular rings-gons of circumradius ρ(h), of area
/// (m/2) sin(2π/m) ρ^2 against π ρ^2 for the smooth solid, so by Pappus
///   V = m sin(2π/m) · |∫∫ ρ dA|,
/// with the first moment ∫∫ ρ dA = (1/6) Σ (ρ_i + ρ_{i+1})(ρ_i h_{i+1} - ρ_{i+1} h_i)
/// over the closed polygon (the closing edge along the axis adds nothing).
/// Each trapezoid has parallel sides 2ρ sin(π/m) and height
/// sqrt((Δρ cos(π/m))^2 + Δh^2), so
///   A = m Σ_bands (ρ_a + ρ_b) sin(π/m) sqrt((Δρ cos(π/m))^2 + Δh^2).
struct RevolvedMeasures {
    double volume = 0.0;
    double area = 0.0;
};
inline RevolvedMeasures revolvedPolygon(const std::vector<Point2>& rh, bool closed, std::uint32_t rings) {
    const double m = static_cast<double>(rings);
    double moment = 0.0, area = 0.0;
    const std::size_t n = rh.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Point2& a = rh[i];
        const Point2& b = rh[(i + 1) % n];
        moment += (a.x + b.x) * (a.x * b.y - b.x * a.y) / 6.0;
        if (i + 1 < n || closed) {
            const double dr = (b.x - a.x) * std::cos(M_PI / m), dh = b.y - a.y;
            area += (std::abs(a.x) + std::abs(b.x)) * std::sin(M_PI / m) * std::sqrt(dr * dr + dh * dh);
        }
    }
    return {m * std::sin(2.0 * M_PI / m) * std::abs(moment), m * area};
}

/// (ρ, h) of profile samples read as (x, y), |x| as the radius.
inline std::vector<Point2> radiusHeight(const std::vector<CurveSample>& s, bool dropLast) {
    std::vector<Point2> out;
    for (std::size_t i = 0; i + (dropLast ? 1 : 0) < s.size(); ++i)
        out.push_back({std::abs(s[i].position.x), s[i].position.y});
    return out;
}

/// Counts of a mesh check that a watertight, consistently outward surface has at 0.
template <class Real>
void expectWatertightOutward(const BasicMesh<Real>& mesh, const char* what) {
    const MeshCheck c = checkMesh(mesh);
    EXPECT_GT(c.triangles, 0u) << what;
    EXPECT_EQ(c.nonFinite, 0u) << what;
    EXPECT_EQ(c.badIndices, 0u) << what;
    EXPECT_EQ(c.nonUnitNormals, 0u) << what;
    EXPECT_EQ(c.degenerate, 0u) << what;
    EXPECT_EQ(c.slivers, 0u) << what;
    EXPECT_EQ(c.nonManifoldEdges, 0u) << what;
    EXPECT_EQ(c.misorientedEdges, 0u) << what;
    EXPECT_EQ(c.boundaryEdges, 0u) << what;
    EXPECT_EQ(c.invertedFaces, 0u) << what;
    EXPECT_GT(c.signedVolume, 0.0) << what;
    const MeshVerdict v = judge(c, true);
    EXPECT_TRUE(v.ok) << what << ": " << (v.failures.empty() ? std::string() : v.failures.front());
    EXPECT_TRUE(v.warnings.empty()) << what << ": " << (v.warnings.empty() ? std::string() : v.warnings.front());
}

/// Torus of tube radius r around a centre circle of radius R, by revolving
/// the circle profile centred at (-R, 0) about y.
template <class Real>
SurfaceMesh<Real> revolvedTorus(double R, double r, std::uint32_t profileSteps, std::uint32_t rings) {
    const auto profile = sampleCircle(Circle{{-R, 0.0}, r}, profileSteps);
    RevolveParams p;
    p.steps = rings;
    return revolveProfile<Real>(profile, p);
}

/// The same torus as a sweep of a circle of radius r along the circle of
/// radius R in the xy-plane with rotation-minimizing frames.
template <class Real>
SurfaceMesh<Real> sweptTorus(double R, double r, std::uint32_t profileSteps, std::uint32_t rings) {
    const auto profile = sampleCircle(Circle{{0.0, 0.0}, r}, profileSteps);
    const auto path = sampleCircle(Circle{{0.0, 0.0}, R}, rings);
    const RmfFrames frames = rotationMinimizingFrames(path);
    return sweepAlong<Real>(profile, frames.frames, SweepParams{});
}

/// The torus of tube radius r = 0.5 about a centre circle of radius R = 2,
/// built by `torus(Real{}, R, r, n)` with n = 16, 32, 64 steps both ways in
/// double and in float: closed and watertight with outward normals, of the
/// volume and area of the inscribed polyhedron `exact(R, r, n)` (to 1e-12
/// in double, 2e-6 in float), a little less than those of the smooth torus
/// of Pappus (area 4π²Rr, volume 2π²Rr²), the error shrinking like 1/n² so
/// that doubling n divides it by about 4.
template <class Build, class Exact>
void expectTorusConverges(const char* what, const Build& torus, const Exact& exact) {
    const double R = 2.0, r = 0.5;
    const double twoPiSq = 2.0 * M_PI * M_PI;
    const double area = 2.0 * twoPiSq * R * r, volume = twoPiSq * R * r * r;
    double previousArea = 0.0, previousVolume = 0.0, previousAreaF = 0.0, previousVolumeF = 0.0;
    for (std::uint32_t n : {16u, 32u, 64u}) {
        SCOPED_TRACE(::testing::Message() << what << ", n = " << n);
        const SurfaceMesh<double> t = torus(double{}, R, r, n);
        const SurfaceMesh<float> tf = torus(float{}, R, r, n);
        EXPECT_TRUE(t.closed);
        EXPECT_TRUE(tf.closed);
        expectWatertightOutward(t.mesh, "double");
        expectWatertightOutward(tf.mesh, "float");
        const MeshCheck c = checkMesh(t.mesh), cf = checkMesh(tf.mesh);
        const RevolvedMeasures m = exact(R, r, n);
        EXPECT_NEAR(c.signedVolume, m.volume, 1e-12 * volume);
        EXPECT_NEAR(c.area, m.area, 1e-12 * area);
        EXPECT_NEAR(cf.signedVolume, m.volume, 2e-6 * volume);
        EXPECT_NEAR(cf.area, m.area, 2e-6 * area);
        // Inscribed: a little less than the smooth torus.
        const double errArea = area - c.area, errVolume = volume - c.signedVolume;
        const double errAreaF = area - cf.area, errVolumeF = volume - cf.signedVolume;
        EXPECT_GT(errArea, 0.0);
        EXPECT_GT(errVolume, 0.0);
        EXPECT_LT(errVolume / volume, 30.0 / (n * n));  // (2π²/3)(1/n² + 1/n²) ≈ 13/n²
        if (previousArea > 0.0) {
            EXPECT_NEAR(previousArea / errArea, 4.0, 0.5);
            EXPECT_NEAR(previousVolume / errVolume, 4.0, 0.5);
            EXPECT_NEAR(previousAreaF / errAreaF, 4.0, 0.5) << "(float)";
            EXPECT_NEAR(previousVolumeF / errVolumeF, 4.0, 0.5) << "(float)";
        }
        previousArea = errArea;
        previousVolume = errVolume;
        previousAreaF = errAreaF;
        previousVolumeF = errVolumeF;
    }
}

inline std::vector<Point3> piecewiseLinePoints(const std::vector<Point3>& corners) {
    // Cubic pieces with control points at thirds of each edge: straight pieces.
    std::vector<Point3> cp = {corners.front()};
    for (std::size_t i = 0; i + 1 < corners.size(); ++i) {
        const Point3 a = corners[i], b = corners[i + 1];
        cp.push_back(a + (b - a) / 3.0);
        cp.push_back(a + 2.0 * (b - a) / 3.0);
        cp.push_back(b);
    }
    return cp;
}

/// The course's triangles of a grid of `rings` rings of P points each (point
/// i of ring j is vertex j P + i), every ring joined to the next and, with
/// wrapRings, the last to the first: band i of ring j is (a, a + 1, b),
/// (a + 1, b + 1, b) with a = j P + i and b the same point on the next ring.
inline void expectCourseGridTriangles(const MeshArray<std::uint32_t>& indices, std::size_t P, std::size_t rings,
                                      bool wrapRings) {
    const std::size_t bands = wrapRings ? rings : rings - 1;
    std::size_t f = 0;
    for (std::size_t j = 0; j < bands; ++j)
        for (std::size_t i = 0; i + 1 < P; ++i, f += 2) {
            const std::uint32_t a = static_cast<std::uint32_t>(j * P + i);
            const std::uint32_t b = static_cast<std::uint32_t>(((j + 1) % rings) * P + i);
            const std::vector<std::uint32_t> expected = {a, a + 1, b, a + 1, b + 1, b};
            const std::vector<std::uint32_t> got(indices.begin() + static_cast<std::ptrdiff_t>(3 * f),
                                                 indices.begin() + static_cast<std::ptrdiff_t>(3 * f + 6));
            EXPECT_EQ(got, expected) << "ring " << j << ", band " << i;
        }
}

}  // namespace swept::test
