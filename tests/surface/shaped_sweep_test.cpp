// Sweeps whose profile is scaled and twisted along the path
// (SweepParams::shape): the normals are those of the true surface (checked
// against central differences of the surface written out in closed form,
// along a straight line and around a circle, whose rotation-minimizing
// frames are exact), a twisted prism keeps its volume whatever the twist
// (Cavalieri), a uniformly scaled one has s² of it, and capped shaped tubes
// stay closed and outward.
#include <cmath>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "surface_test_helpers.h"
#include "swept/frame/rotation_minimizing.h"

namespace swept::test {
namespace {

/// A shape law: scale and twist as functions of arc length σ, with their
/// derivatives.
struct Law {
    std::function<double(double)> scale, scaleRate, twist, twistRate;
    [[nodiscard]] SweepShape at(double sigma) const {
        return {scale(sigma), scaleRate(sigma), twist(sigma), twistRate(sigma)};
    }
};

Law wobble() {
    // s = 1 + 0.3 sin(2σ), φ = 0.8 σ + 0.2 σ²: both rates nonzero and varying.
    return {[](double t) { return 1.0 + 0.3 * std::sin(2.0 * t); }, [](double t) { return 0.6 * std::cos(2.0 * t); },
            [](double t) { return 0.8 * t + 0.2 * t * t; }, [](double t) { return 0.8 + 0.4 * t; }};
}

/// An ellipse profile of semi-axes (0.4, 0.25) centred at (0.1, 0.05), n samples.
std::vector<CurveSample> ellipseProfile(std::uint32_t n) {
    std::vector<CurveSample> s;
    for (std::uint32_t i = 0; i <= n; ++i) {
        const double a = 2.0 * M_PI * (i % n) / n;
        CurveSample c;
        c.position = {0.1 + 0.4 * std::cos(a), 0.05 + 0.25 * std::sin(a), 0.0};
        c.d1 = {-0.4 * std::sin(a), 0.25 * std::cos(a), 0.0};
        c.tangent = c.tangentIn = glm::normalize(c.d1);
        s.push_back(c);
    }
    return s;
}

/// Compares every vertex normal of a shaped sweep with the normal of the
/// surface X(a, σ) (a the ellipse's angle) from central differences, signed
/// away from the path (the ellipse holds the path's point inside).
void expectExactNormals(const std::vector<Frame>& frames, const std::vector<double>& sigma,
                        const std::vector<Vec3>& curvature, const std::function<Frame(double)>& frameAt, const Law& law,
                        const char* what) {
    const std::uint32_t n = 24;
    std::vector<SweepShape> shape;
    for (const double t : sigma) shape.push_back(law.at(t));
    SweepParams params;
    params.shape = shape;
    params.curvature = curvature;
    const auto s = sweepAlong<double>(ellipseProfile(n), frames, params);
    auto X = [&](double a, double t) {
        const Frame f = frameAt(t);
        const Point2 p = shapePoint({0.1 + 0.4 * std::cos(a), 0.05 + 0.25 * std::sin(a)}, law.at(t));
        return placeInFrame(Point3(p, 0.0), f);
    };
    ASSERT_EQ(s.mesh.positions.size(), frames.size() * n) << what;
    double worst = 0.0;
    for (std::size_t j = 0; j < frames.size(); ++j)
        for (std::uint32_t i = 0; i < n; ++i) {
            const double a = 2.0 * M_PI * i / n, t = sigma[j];
            const std::uint32_t v = static_cast<std::uint32_t>(j * n + i);
            EXPECT_LT(glm::length(Vec3(s.mesh.positions[v]) - X(a, t)), 1e-12) << what;
            const double d = 1e-5;
            const Vec3 xa = (X(a + d, t) - X(a - d, t)) / (2 * d);
            const Vec3 xt = (X(a, t + d) - X(a, t - d)) / (2 * d);
            Vec3 expected = glm::normalize(glm::cross(xa, xt));
            if (glm::dot(expected, X(a, t) - frameAt(t).origin) < 0) expected = -expected;
            const glm::dvec3 normal = s.mesh.normals[v];  // no creases: one normal per vertex
            worst = std::max(worst, glm::length(normal - expected));
        }
    EXPECT_LT(worst, 1e-8) << what;
    // Without the tilt the normals would be off by the slope of the scale
    // and the twist: the test can tell.
    SweepParams flat;
    const auto untilted = sweepAlong<double>(ellipseProfile(n), frames, flat);
    double off = 0.0;
    for (std::size_t v = 0; v < untilted.mesh.normals.size(); ++v)
        off = std::max(off, glm::length(glm::dvec3(untilted.mesh.normals[v]) - glm::dvec3(s.mesh.normals[v])));
    EXPECT_GT(off, 0.05) << what;
}

TEST(ShapedSweep, NormalsAlongALineAreExact) {
    const Law law = wobble();
    auto frameAt = [](double t) {
        Frame f;
        f.origin = {0.0, 0.0, t};
        return f;
    };
    std::vector<Frame> frames;
    std::vector<double> sigma;
    for (int j = 0; j <= 20; ++j) {
        sigma.push_back(0.15 * j);
        frames.push_back(frameAt(sigma.back()));
    }
    expectExactNormals(frames, sigma, {}, frameAt, law, "line");
}

TEST(ShapedSweep, NormalsAroundACircleAreExact) {
    // The circle of radius 3 in the xy-plane, run counter-clockwise: its
    // rotation-minimizing frame is T = (-sin, cos, 0), B = (0, 0, 1) fixed,
    // N = B × T = (-cos, -sin, 0) towards the centre, and dT/dσ = N / 3.
    const double R = 3.0;
    const Law law = wobble();
    auto frameAt = [&](double t) {
        const double a = t / R;
        Frame f;
        f.origin = {R * std::cos(a), R * std::sin(a), 0.0};
        f.tangent = {-std::sin(a), std::cos(a), 0.0};
        f.binormal = {0, 0, 1};
        f.normal = glm::cross(f.binormal, f.tangent);
        return f;
    };
    std::vector<Frame> frames;
    std::vector<double> sigma;
    std::vector<Vec3> curvature;
    for (int j = 0; j <= 30; ++j) {
        sigma.push_back(0.1 * j);
        frames.push_back(frameAt(sigma.back()));
        curvature.push_back(frames.back().normal / R);
    }
    expectExactNormals(frames, sigma, curvature, frameAt, law, "circle");
}

/// A square of side 1 centred on the path, counter-clockwise, with its
/// corners as creases.
std::vector<CurveSample> squareProfile() {
    const std::vector<Point3> corners = {
        {-0.5, -0.5, 0}, {0.5, -0.5, 0}, {0.5, 0.5, 0}, {-0.5, 0.5, 0}, {-0.5, -0.5, 0}};
    return sampleUniform(*piecewiseBezier(piecewiseLinePoints(corners)), 1);
}

std::vector<Frame> straight(double h, int rings) {
    std::vector<Frame> f(static_cast<std::size_t>(rings));
    for (int j = 0; j < rings; ++j) f[static_cast<std::size_t>(j)].origin = {0.0, 0.0, h * j / (rings - 1)};
    return f;
}

TEST(ShapedSweep, ATwistedPrismKeepsItsVolume) {
    // Every slice is the same square turned: by Cavalieri the volume is the
    // square's area times the height, whatever the twist. The polyhedron
    // approaches it at first order: each side quad is twisted and split
    // along the same diagonal, which cuts off a tetrahedron of O(1/n²) per
    // band, of one sign.
    const double h = 2.0;
    for (const double twist : {M_PI / 2, -M_PI, 2 * M_PI}) {
        double previous = 0.0;
        for (const int rings : {17, 33, 65, 129}) {
            std::vector<SweepShape> shape;
            for (int j = 0; j < rings; ++j) {
                const double f = static_cast<double>(j) / (rings - 1);
                shape.push_back({1.0, 0.0, twist * f, twist / h});
            }
            SweepParams params;
            params.caps = true;
            params.shape = shape;
            const auto s = sweepAlong<double>(squareProfile(), straight(h, rings), params);
            EXPECT_TRUE(s.closed);
            expectWatertightOutward(s.mesh, "twisted prism");
            const double error = std::abs(checkMesh(s.mesh).signedVolume - h);
            if (previous > 0.0) {
                EXPECT_NEAR(previous / error, 2.0, 0.3) << twist << " " << rings;
            }
            previous = error;
        }
        EXPECT_LT(previous, 2e-2 * h);
    }
}

TEST(ShapedSweep, AScaledPrismHasTheScaleSquaredOfTheVolume) {
    for (const double scale : {0.5, 1.7}) {
        std::vector<SweepShape> shape(5, SweepShape{scale, 0.0, 0.0, 0.0});
        SweepParams params;
        params.caps = true;
        params.shape = shape;
        const auto s = sweepAlong<double>(squareProfile(), straight(3.0, 5), params);
        expectWatertightOutward(s.mesh, "scaled prism");
        EXPECT_NEAR(checkMesh(s.mesh).signedVolume, scale * scale * 3.0, 1e-12);
    }
}

TEST(ShapedSweep, ATaperedTwistedTubeAlongACurveIsClosedAndOutward) {
    Rng rng(2207);
    for (int trial = 0; trial < 20; ++trial) {
        std::vector<Point3> cp;
        for (int i = 0; i < 6; ++i)
            cp.push_back({static_cast<double>(i), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)});
        const auto path = sampleUniform(*uniformCubicBSpline(cp), 12);
        const RmfFrames frames = rotationMinimizingFrames(path);
        const double twist = rng.uniform(-3.0, 3.0), end = rng.uniform(0.2, 2.0);
        std::vector<SweepShape> shape;
        for (std::size_t j = 0; j < path.size(); ++j) {
            const double f = static_cast<double>(j) / static_cast<double>(path.size() - 1);
            shape.push_back({1.0 + (end - 1.0) * f, 0.0, twist * f, 0.0});
        }
        SweepParams params;
        params.caps = true;
        params.shape = shape;
        auto profile = squareProfile();
        for (CurveSample& c : profile) c.position *= 0.2;
        const auto s = sweepAlong<double>(rng.integer(0, 1) ? reversed(profile) : profile, frames.frames, params);
        EXPECT_TRUE(s.closed);
        expectWatertightOutward(s.mesh, "tapered twisted tube");
    }
}

TEST(ShapedSweep, AClosedSweepWrapsOnlyWhereTheShapesMeet) {
    // Around a closed circle a whole turn of twist joins up; half a turn
    // leaves a seam, so the last ring stays and, capped, closes the tube.
    const auto path = sampleCircle(Circle{{0.0, 0.0}, 3.0}, 32);
    const RmfFrames frames = rotationMinimizingFrames(path);
    for (const double twist : {2 * M_PI, M_PI}) {
        std::vector<SweepShape> shape;
        for (std::size_t j = 0; j < path.size(); ++j)
            shape.push_back({1.0, 0.0, twist * static_cast<double>(j) / 32.0, 0.0});
        SweepParams params;
        params.caps = true;
        params.shape = shape;
        auto profile = squareProfile();
        for (CurveSample& c : profile) c.position *= 0.5;
        const auto s = sweepAlong<double>(profile, frames.frames, params);
        EXPECT_TRUE(s.closed);
        EXPECT_EQ(s.mesh.positions.size(), (twist == M_PI ? 33u : 32u) * 4u);
        EXPECT_EQ(checkMesh(s.mesh).boundaryEdges, 0u);
    }
}

}  // namespace
}  // namespace swept::test
