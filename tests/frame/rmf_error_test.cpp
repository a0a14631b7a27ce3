// The bound on how far rotationMinimizingFrames strays from the exact
// rotation-minimizing frame (frame/rmf_error.h), against the exact frame
// taken as double reflection 256 times finer (its error falls as the
// fourth power of the step, so it is 4e9 times smaller): on random
// non-planar cubic chains, open and closed, the bound holds at every
// sample and falls with the step; on a planar curve it is 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "swept/curve/arc_length.h"
#include "swept/curve/derivative_bounds.h"
#include "swept/frame/rmf_error.h"
#include "swept/sampling/chain_sampling.h"
#include "test_support.h"

namespace swept::test {
namespace {

constexpr int kFiner = 256;

/// Equal local steps per piece.
std::vector<std::vector<double>> equalSteps(const BezierChain& chain, int steps) {
    std::vector<std::vector<double>> params(chain.pieceCount());
    for (auto& p : params)
        for (int i = 0; i < steps; ++i) p.push_back(double(i) / steps);
    return params;
}

struct Bounded {
    std::vector<CurveSample> samples;
    RmfFrames frames;
    RmfError error;
};

Bounded bounded(const BezierChain& chain, int steps, const std::optional<Vec3>& up, double fanBudget, bool planar,
                bool arcs = false) {
    Bounded b;
    b.samples = sampleChainAt(chain, equalSteps(chain, steps));
    RmfParams p;
    p.initialNormal = up;
    b.frames = rotationMinimizingFrames(b.samples, p);
    std::vector<StepBounds> bounds;
    for (std::size_t k = 0; k < chain.pieceCount(); ++k)
        for (int i = 0; i < steps; ++i) {
            const DerivativeBounds d = pieceDerivativeBounds(chain.pieces[k], double(i) / steps, double(i + 1) / steps);
            const double v = d.leastSpeed;
            EXPECT_GT(v, 0.0);
            bounds.push_back({1.0 / steps, d.at[2] / v, d.at[3] / v + 3.0 * d.at[2] * d.at[2] / (v * v), d.at[1]});
            if (arcs) {
                const double u0 = double(k) + double(i) / steps, u1 = double(k) + double(i + 1) / steps;
                const ArcLengthEstimate a = arcLengthEstimate(chain, u0, u1, 1e-13);
                EXPECT_TRUE(a.converged);
                bounds.back().arc = a.length;
                bounds.back().arcError = 1e-13;
            }
        }
    const auto tangentAt = [&](std::size_t i, double f) {
        const std::size_t k = i / std::size_t(steps);
        const Vec3 d = pieceJet(chain, k, (double(i % std::size_t(steps)) + f) / steps).d1;
        return d / glm::length(d);
    };
    b.error = rmfErrorBound(b.samples, b.frames, bounds, tangentAt, fanBudget, planar);
    return b;
}

/// The exact frames' normals at the samples of `steps` a piece.
std::vector<Vec3> exactNormals(const BezierChain& chain, int steps, const std::optional<Vec3>& up) {
    const std::vector<CurveSample> fine = sampleChainAt(chain, equalSteps(chain, steps * kFiner));
    RmfParams p;
    p.initialNormal = up;
    const RmfFrames f = rotationMinimizingFrames(fine, p);
    std::vector<Vec3> out;
    for (std::size_t i = 0; i < fine.size(); i += kFiner) out.push_back(f.frames[i].normal);
    return out;
}

/// A random space curve: cubic pieces joined with matching tangents, and
/// for a loop the last joined to the first the same way.
BezierChain randomChain(Rng& rng, int pieces, bool loop) {
    std::vector<Point3> knots;
    std::vector<Vec3> tangents;
    for (int k = 0; k <= pieces; ++k) {
        const double a = 2.0 * M_PI * k / pieces;
        knots.emplace_back(3.0 * std::cos(a) + rng.uniform(-0.5, 0.5), 3.0 * std::sin(a) + rng.uniform(-0.5, 0.5),
                           rng.uniform(-1.5, 1.5));
        tangents.emplace_back(-std::sin(a) * 2.0 + rng.uniform(-0.3, 0.3), std::cos(a) * 2.0 + rng.uniform(-0.3, 0.3),
                              rng.uniform(-1, 1));
    }
    if (loop) {
        knots.back() = knots.front();
        tangents.back() = tangents.front();
    }
    BezierChain c;
    for (int k = 0; k < pieces; ++k) {
        BezierPiece p;
        p.cp = {knots[k], knots[k] + tangents[k], knots[k + 1] - tangents[k + 1], knots[k + 1]};
        c.pieces.push_back(p);
        c.breaks.push_back(k);
    }
    c.breaks.push_back(pieces);
    return c;
}

TEST(RmfError, BoundsTheFramesOfRandomSpaceCurvesOpenAndClosed) {
    Rng rng(1225);
    for (int trial = 0; trial < 12; ++trial) {
        const bool loop = trial % 2 == 1;
        const BezierChain chain = randomChain(rng, 3 + trial % 3, loop);
        const std::optional<Vec3> up = Vec3(0, 0, 1);
        double previous = std::numeric_limits<double>::infinity();
        for (const int steps : {8, 16, 32}) {
            // Loops with their steps' arcs known, and without.
            const Bounded b = bounded(chain, steps, up, 1e-9, false, trial % 4 == 1);
            ASSERT_EQ(b.frames.closed, loop);
            const std::vector<Vec3> exact = exactNormals(chain, steps, up);
            ASSERT_EQ(exact.size(), b.samples.size());
            double worstBound = 0.0, worstError = 0.0;
            for (std::size_t i = 0; i < exact.size(); ++i) {
                const double error = std::abs(signedAngle(exact[i], b.frames.frames[i].normal, b.samples[i].tangent));
                EXPECT_LE(error, b.error.angle[i]) << "trial " << trial << " steps " << steps << " sample " << i;
                worstBound = std::max(worstBound, b.error.angle[i]);
                worstError = std::max(worstError, error);
            }
            // The bound falls at least as the square of the step.
            EXPECT_LE(worstBound, previous / 4.0) << trial;
            previous = worstBound;
            if (steps == 32) {
                EXPECT_LT(worstBound, 1e-3) << trial << " (error " << worstError << ")";
            }
        }
    }
}

TEST(RmfError, APlanarCurveHasExactFrames) {
    BezierChain c;
    BezierPiece p;
    p.cp = {Point3(0, 0, 1), Point3(2, 0, 1), Point3(2, 2, 1), Point3(-1, 3, 1)};
    c.pieces = {p};
    c.breaks = {0.0, 1.0};
    const Bounded b = bounded(c, 10, std::nullopt, 1e-9, true);
    for (std::size_t i = 0; i < b.samples.size(); ++i) {
        EXPECT_LT(b.error.angle[i], 1e-13);
        EXPECT_NEAR(std::abs(b.frames.frames[i].binormal.z), 1.0, 1e-13);
    }
}

TEST(RmfError, SphericalTrianglesHaveTheirAreas) {
    const Vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    EXPECT_NEAR(sphericalTriangleArea(x, y, z), M_PI / 2.0, 1e-15);  // an octant
    EXPECT_NEAR(sphericalTriangleArea(x, z, y), -M_PI / 2.0, 1e-15);
    EXPECT_EQ(sphericalTriangleArea(x, y, y), 0.0);
}

}  // namespace
}  // namespace swept::test
