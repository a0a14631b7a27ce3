// Properties of the frame utilities (frame/frame.h).
#include <gtest/gtest.h>

#include "frame_test_helpers.h"
#include "swept/frame/frame.h"
#include "swept/frame/rotation_minimizing.h"

namespace swept::test {
namespace {

/// A random right-handed orthonormal frame.
Frame randomFrame(Rng& rng) {
    const Vec3 t = rng.unitVector();
    const Vec3 n = unit(glm::cross(t, rng.unitVector()));
    return frameFromNormal(rng.point(-5, 5), t, n);
}

TEST(Frame, FrameFromNormalIsRightHanded) {
    Rng rng(601);
    for (int trial = 0; trial < 2000; ++trial) {
        const Frame f = randomFrame(rng);
        expectOrthonormalRightHanded(f, 1e-14, "frameFromNormal", 0);
        EXPECT_LE(maxAbs(f.tangent - glm::cross(f.normal, f.binormal)), 1e-14);
    }
}

TEST(Frame, RotateAboutTangentFollowsTheFormula) {
    Rng rng(602);
    for (int trial = 0; trial < 2000; ++trial) {
        const Frame f = randomFrame(rng);
        const double theta = rng.uniform(-10.0, 10.0);
        const Frame r = rotateAboutTangent(f, theta);
        EXPECT_EQ(r.tangent, f.tangent);
        EXPECT_EQ(r.origin, f.origin);
        EXPECT_LE(maxAbs(r.normal - (std::cos(theta) * f.normal + std::sin(theta) * f.binormal)), 1e-15);
        EXPECT_LE(maxAbs(r.binormal - (-std::sin(theta) * f.normal + std::cos(theta) * f.binormal)), 1e-15);
        expectOrthonormalRightHanded(r, 1e-14, "rotated", 0);
        // The same as turning the normal by Rodrigues' formula about T.
        const RigidMotion about{f.tangent, theta, Vec3{0.0}};
        EXPECT_LE(maxAbs(r.normal - about.rotate(f.normal)), 1e-14);
        // Turning back undoes it.
        const Frame back = rotateAboutTangent(r, -theta);
        EXPECT_LE(maxAbs(back.normal - f.normal), 1e-14);
        EXPECT_LE(maxAbs(back.binormal - f.binormal), 1e-14);
    }
}

TEST(Frame, SignedAngleInvertsRotation) {
    Rng rng(603);
    for (int trial = 0; trial < 5000; ++trial) {
        const Frame f = randomFrame(rng);
        const double theta = rng.uniform(-M_PI, M_PI);
        const Vec3 to = rotateAboutTangent(f, theta).normal;
        EXPECT_NEAR(signedAngle(f.normal, to, f.tangent), theta, 1e-13);
        EXPECT_NEAR(signedAngle(to, f.normal, f.tangent), -theta, 1e-13);
    }
    // A half turn lies in (-π, π].
    EXPECT_EQ(signedAngle(Vec3{1, 0, 0}, Vec3{-1, 0, 0}, Vec3{0, 0, 1}), M_PI);
    EXPECT_NEAR(signedAngle(Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}), M_PI / 2, 1e-16);
}

TEST(Frame, PerpendicularUnitRemovesTheTangentPart) {
    Rng rng(604);
    for (int trial = 0; trial < 5000; ++trial) {
        const Vec3 t = rng.unitVector();
        const Vec3 v = rng.point(-3, 3);
        const auto p = perpendicularUnit(v, t);
        ASSERT_TRUE(p);
        EXPECT_NEAR(glm::length(*p), 1.0, 1e-15);
        // One projection leaves a residual of a few ulps of |v|, relative to
        // the length of the perpendicular part.
        const double perp = glm::length(v - glm::dot(v, t) * t);
        EXPECT_NEAR(glm::dot(*p, t), 0.0, 8e-16 * glm::length(v) / perp);
        // normalize(v - (v·t) t), written out.
        EXPECT_LE(maxAbs(*p - unit(v - glm::dot(v, t) * t)), 1e-14);
    }
    const Vec3 t = unit(Vec3{1, 2, 3});
    EXPECT_FALSE(perpendicularUnit(3.0 * t, t));
    EXPECT_FALSE(perpendicularUnit(-t, t));
    EXPECT_FALSE(perpendicularUnit(Vec3{0.0}, t));
    // The threshold is 1e-9 rad of |v|.
    const Vec3 n = unit(glm::cross(t, Vec3{0, 0, 1}));
    EXPECT_FALSE(perpendicularUnit(t + 1e-10 * n, t));
    ASSERT_TRUE(perpendicularUnit(t + 1e-8 * n, t));
    EXPECT_LE(maxAbs(*perpendicularUnit(t + 1e-8 * n, t) - n), 1e-7);
}

TEST(Frame, AxisPerpendicularUsesTheSmallestComponent) {
    Rng rng(605);
    for (int trial = 0; trial < 5000; ++trial) {
        const Vec3 t = rng.unitVector();
        const Vec3 p = axisPerpendicular(t);
        EXPECT_NEAR(glm::length(p), 1.0, 1e-15);
        EXPECT_NEAR(glm::dot(p, t), 0.0, 1e-15);
        // Built from the axis e of the smallest |t_k|: p ∝ e - (e·t) t, so p
        // lies in the plane of e and t with a positive e-component.
        const Vec3 a = glm::abs(t);
        const int k = (a.x <= a.y && a.x <= a.z) ? 0 : (a.y <= a.z ? 1 : 2);
        Vec3 e{0.0};
        e[k] = 1.0;
        EXPECT_LE(maxAbs(p - unit(e - glm::dot(e, t) * t)), 1e-14) << "t = " << t.x << " " << t.y << " " << t.z;
        // It depends on t only: a second call agrees bitwise.
        EXPECT_EQ(axisPerpendicular(t), p);
    }
    EXPECT_EQ(axisPerpendicular(Vec3{0, 0, 1}), (Vec3{1, 0, 0}));
    EXPECT_EQ(axisPerpendicular(Vec3{1, 0, 0}), (Vec3{0, 1, 0}));
}

CurveSample sampleAt(const Point3& p, const Vec3& t) {
    CurveSample s;
    s.position = p;
    s.tangent = s.tangentIn = t;
    return s;
}

TEST(Frame, ClosesSmoothlyComparesFirstLeavingAndLastArriving) {
    std::vector<CurveSample> s = {sampleAt({0, 0, 0}, {1, 0, 0}), sampleAt({1, 0, 0}, {0, 1, 0}),
                                  sampleAt({0, 1, 0}, {-1, 0, 0}), sampleAt({0, 0, 0}, {1, 0, 0})};
    EXPECT_TRUE(closesSmoothly(s, {0.0, 0.0}));
    s.back().position.x = 1e-6;
    EXPECT_FALSE(closesSmoothly(s, {1e-7, 1.0}));
    EXPECT_TRUE(closesSmoothly(s, {1e-6, 0.0}));
    // A corner at the seam: the last sample arrives another way.
    s.back().position.x = 0.0;
    s.back().tangentIn = unit(Vec3{1, -1, 0});
    EXPECT_FALSE(closesSmoothly(s, {0.0, 0.1}));
    EXPECT_TRUE(closesSmoothly(s, {0.0, 1.0}));
    // The last sample's leaving tangent does not matter.
    s.back().tangentIn = {1, 0, 0};
    s.back().tangent = {0, 0, 1};
    EXPECT_TRUE(closesSmoothly(s, {0.0, 0.0}));
    // Fewer than three samples never close.
    const std::vector<CurveSample> two = {s[0], s[0]};
    EXPECT_FALSE(closesSmoothly(two, {1.0, 1.0}));
}

TEST(Frame, SampleExtentIsTheInfinityNormAboutTheFirstSample) {
    EXPECT_EQ(sampleExtent(std::vector<CurveSample>{}), 0.0);
    EXPECT_EQ(sampleExtent(std::vector<CurveSample>{sampleAt({5, 5, 5}, {1, 0, 0})}), 0.0);
    const std::vector<CurveSample> s = {sampleAt({1, 1, 1}, {1, 0, 0}), sampleAt({2, -3, 1}, {1, 0, 0}),
                                        sampleAt({1, 1, 2.5}, {1, 0, 0})};
    EXPECT_EQ(sampleExtent(s), 4.0);
}

TEST(DoubleReflect, KeepsPlanarNormalsInThePlane) {
    // For a curve in z = 0 both reflection planes contain the z axis, so the
    // composition is a rotation about z: N = z × T exactly (up to rounding).
    Rng rng(606);
    for (int trial = 0; trial < 5000; ++trial) {
        const Point3 xa{rng.uniform(-1, 1), rng.uniform(-1, 1), 0.0};
        const Point3 xb{rng.uniform(-1, 1), rng.uniform(-1, 1), 0.0};
        const double a = rng.uniform(-M_PI, M_PI), b = rng.uniform(-M_PI, M_PI);
        const Vec3 ta{std::cos(a), std::sin(a), 0.0}, tb{std::cos(b), std::sin(b), 0.0};
        const Vec3 r = glm::cross(Vec3{0, 0, 1}, ta);
        const Vec3 next = doubleReflect(r, xa, ta, xb, tb);
        EXPECT_LE(maxAbs(next - glm::cross(Vec3{0, 0, 1}, tb)), 1e-12);
    }
}

TEST(DoubleReflect, ResultIsAUnitNormalOfTheNextTangent) {
    Rng rng(607);
    for (int trial = 0; trial < 5000; ++trial) {
        const Point3 xa = rng.point(-1, 1), xb = xa + 0.1 * rng.point(-1, 1);
        const Vec3 ta = rng.unitVector(), tb = unit(ta + 0.3 * rng.point(-1, 1));
        const Vec3 r = unit(glm::cross(ta, rng.unitVector()));
        const Vec3 next = doubleReflect(r, xa, ta, xb, tb);
        EXPECT_NEAR(glm::length(next), 1.0, 1e-14);
        EXPECT_NEAR(glm::dot(next, tb), 0.0, 1e-14);
        // Two reflections make a rotation: the handedness of (t, r, t × r) is kept,
        // so the image of t × r is tb × next.
        const Vec3 v1 = xb - xa;
        const Vec3 sL = glm::cross(ta, r) - 2.0 / glm::dot(v1, v1) * glm::dot(v1, glm::cross(ta, r)) * v1;
        const Vec3 tL = ta - 2.0 / glm::dot(v1, v1) * glm::dot(v1, ta) * v1;
        const Vec3 v2 = tb - tL;
        const Vec3 sNext = sL - 2.0 / glm::dot(v2, v2) * glm::dot(v2, sL) * v2;
        EXPECT_LE(maxAbs(sNext - glm::cross(tb, next)), 1e-10);
    }
}

}  // namespace
}  // namespace swept::test
