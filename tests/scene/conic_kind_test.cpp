// conic2: a quadratic rational Bézier (three points, the middle one's
// weight w), read, built, formatted and revolved like the other 2D kinds.
#include <gtest/gtest.h>

#include <cmath>

#include "swept/scene/build.h"
#include "swept/scene/object_kinds.h"
#include "swp_test_helpers.h"

namespace swept::test {
namespace {

constexpr const char* kQuarter = "conic2 q 64 [1 0] [1 1] [0 1] w=0.7071067811865476";

TEST(ConicKind, QuarterCircleLiesOnTheUnitCircle) {
    // w = cos 45°: the exact quarter of the unit circle from (1, 0) to (0, 1).
    const SwpModel m = parseOk(kQuarter);
    const SwpObject& q = m.objects[0];
    EXPECT_EQ(q.kind, ObjectKind::Conic2);
    EXPECT_EQ(q.weights, (std::vector<double>{1.0, std::sqrt(0.5), 1.0}));
    const std::vector<CurveSample> s = sampleObject(q);
    ASSERT_EQ(s.size(), 65u);
    for (const CurveSample& c : s) {
        EXPECT_NEAR(glm::length(c.position), 1.0, 1e-14) << c.position.x << " " << c.position.y;
        EXPECT_EQ(c.position.z, 0.0);
        // The tangent is perpendicular to the radius.
        EXPECT_NEAR(glm::dot(c.position, c.tangent), 0.0, 1e-14);
    }
    EXPECT_EQ(s.front().position, Point3(1, 0, 0));
    EXPECT_EQ(s.back().position, Point3(0, 1, 0));
    // Sampled within a tolerance, the same holds at the added parameters.
    BuildOptions fine;
    fine.tolerance = 1e-9;
    const std::vector<CurveSample> dense = sampleObject(q, fine);
    EXPECT_GT(dense.size(), 100u);
    for (const CurveSample& c : dense) EXPECT_NEAR(glm::length(c.position), 1.0, 1e-14);
}

TEST(ConicKind, TheWeightPlacesTheApex) {
    // Which conic each weight gives is in ObjectKinds.DescribeKindSaysWhatACurveIs.
    for (const char* option : {"", " w=1", " w=0.5", " w=2"}) {
        const std::string text = std::string("conic2 c 16 [-1 0] [0 2] [1 0]") + option;
        SCOPED_TRACE(text);
        const SwpObject o = parseOk(text).objects[0];
        // The apex: at t = 1/2, C = (P0 + 2w P1 + P2) / (2 + 2w), so y = 2w / (1 + w).
        const double w = o.weights.empty() ? 1.0 : o.weights[1];
        const std::vector<CurveSample> s = sampleObject(o);
        EXPECT_NEAR(s[8].position.x, 0.0, 1e-15);
        EXPECT_NEAR(s[8].position.y, 2 * w / (1 + w), 1e-15);
    }
}

TEST(ConicKind, ABadWeightIsALocatedError) {
    for (const char* w : {"0", "-1", "abc", "1,2", "1e999"}) {
        const std::string text = std::string("conic2 c 16 [0 0] [1 1] [2 0] w=") + w;
        SCOPED_TRACE(text);
        const std::string found = std::string("found '") + w + "'";
        expectOnlyError(
            parseSwp(text, "conic.swp"),
            {1, 33, "w= of conic2 'c' must be one positive number (the weight of the middle point), " + found});
    }
    const ParseResult wrong = parseSwp("circ c 4 1 w=1", "conic.swp");
    ASSERT_EQ(wrong.errors.size(), 1u) << describe(wrong.errors);
    EXPECT_EQ(wrong.errors[0].message, "w= applies only to conic2; circ 'c' takes frames=, up=, center= or tolerance=");
    const ParseResult unknown = parseSwp("conic2 c 16 [0 0] [1 1] [2 0] weights=1,2,1", "conic.swp");
    ASSERT_EQ(unknown.errors.size(), 1u) << describe(unknown.errors);
    EXPECT_EQ(unknown.errors[0].message,
              "weights= applies only to nurbs, patch and nsurf; conic2 'c' takes frames=, up=, tolerance= or w=");
}

TEST(ConicKind, FormatsAndReadsBack) {
    const SwpModel m = parseOk(std::string(kQuarter) + "\nconic2 p 4 [0 0] [1 1] [2 0]\nsrev s 16 q axis=x");
    const std::string text = formatSwp(m);
    EXPECT_NE(text.find("conic2 q 64\n[1 0]\n[1 1]\n[0 1] w=0.7071067811865476\n"), std::string::npos) << text;
    EXPECT_NE(text.find("conic2 p 4\n[0 0]\n[1 1]\n[2 0]\n"), std::string::npos) << text;
    std::string why;
    EXPECT_TRUE(sameModel(parseOk(text), m, &why)) << why;
}

TEST(ConicKind, RevolvedQuarterCircleIsAHemisphere) {
    // The quarter circle about the y-axis: every vertex on the unit sphere.
    const SwpModel m = parseOk(std::string(kQuarter) + "\nsrev s 32 q");
    const SurfaceMesh<double> s = buildSurface<double>(m, 1, BuildOptions{});
    ASSERT_GT(s.mesh.positions.size(), 64u);
    for (const Vec3& p : s.mesh.positions) EXPECT_NEAR(glm::length(p), 1.0, 1e-14);
}

}  // namespace
}  // namespace swept::test
