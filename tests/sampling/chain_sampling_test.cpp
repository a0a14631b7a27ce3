// sampleChain: the course's sampling conventions on chains of any degree.
#include "swept/sampling/chain_sampling.h"

#include <gtest/gtest.h>

#include "swept/sampling/uniform_sampling.h"
#include "test_support.h"

namespace swept {
namespace {

using test::Rng;

TEST(ChainSampling, EqualsSampleUniformOnPiecewiseCubics) {
    Rng rng(201);
    for (int i = 0; i < 200; ++i) {
        std::vector<Point3> cp = test::randomPiecewisePoints(rng, 5, -2, 2);
        if (i % 4 == 0) cp[1] = cp[0];  // a vanishing first derivative
        if (i % 5 == 0 && cp.size() > 4) cp[4] = cp[3] + (cp[3] - cp[2]) * 0.0 + Vec3{0, 1, 0};  // a corner
        const PiecewiseCubic curve = *piecewiseBezier(cp);
        const auto steps = static_cast<std::uint32_t>(rng.integer(1, 9));
        const auto a = sampleUniform(curve, steps);
        const auto b = sampleChain(chainOf(curve), steps);
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t s = 0; s < a.size(); ++s) {
            EXPECT_DOUBLE_EQ(a[s].u, b[s].u);
            EXPECT_LE(maxAbs(a[s].position - b[s].position), 1e-14);
            EXPECT_LE(maxAbs(a[s].tangent - b[s].tangent), 1e-12) << s;
            EXPECT_LE(maxAbs(a[s].tangentIn - b[s].tangentIn), 1e-12) << s;
        }
    }
}

TEST(ChainSampling, AtGivenParametersSamplesEachJointOnce) {
    const BezierChain c =
        bezierChainThrough(std::vector<Point3>{{0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {3, -1, 0}, {4, 0, 0}}, 2);
    const auto s = sampleChainAt(c, {{0.0, 0.5}, {0.0, 0.25, 0.75}});
    ASSERT_EQ(s.size(), 6u);
    EXPECT_EQ(s[2].u, 1.0);
    EXPECT_EQ(s[2].position, (Point3{2, 0, 0}));
    EXPECT_EQ(s[5].u, 2.0);
    EXPECT_EQ(s[5].position, (Point3{4, 0, 0}));
    for (const auto& x : s) EXPECT_NEAR(glm::length(x.tangent), 1.0, 1e-15);
}

}  // namespace
}  // namespace swept
