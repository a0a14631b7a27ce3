// Joint continuity (curve/continuity.h) on joints built to have each level:
// B-splines and natural splines (C2), Catmull–Rom (C1 uniform, G1 in u but C1
// in its own parameter when centripetal), Bézier chains with collinear
// handles (G1), reparameterized pieces (G2), and perturbations of C2 joints
// that must lower the level by exactly what they break.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>
#include <vector>

#include <gtest/gtest.h>

#include "swept/curve/catmull_rom.h"
#include "swept/curve/continuity.h"
#include "swept/curve/natural_spline.h"
#include "swept/curve/piecewise_cubic.h"
#include "test_support.h"

namespace swept::test {
namespace {

std::vector<Point3> randomPoints(Rng& rng, std::size_t n, double lo = -5.0, double hi = 5.0) {
    std::vector<Point3> p(n);
    for (Point3& q : p) q = rng.point(lo, hi);
    return p;
}

/// A unit vector perpendicular to v (v != 0).
Vec3 perpendicular(Rng& rng, const Vec3& v) {
    for (;;) {
        const Vec3 w = glm::cross(v, rng.unitVector());
        if (glm::length(w) > 0.1 * glm::length(v)) return glm::normalize(w);
    }
}

/// Left and right jets of a random C2 joint (the middle joint of a random
/// uniform cubic B-spline on five control points).
std::pair<Jet, Jet> randomC2Joint(Rng& rng) {
    const auto c = *uniformCubicBSpline(randomPoints(rng, 5));
    return {jetOf(c.pieces[0], 1.0), jetOf(c.pieces[1], 0.0)};
}

TEST(Continuity, NamesOfLevels) {
    EXPECT_EQ(nameOf(ContinuityLevel::None), "none");
    EXPECT_EQ(nameOf(ContinuityLevel::C0), "C0");
    EXPECT_EQ(nameOf(ContinuityLevel::G1), "G1");
    EXPECT_EQ(nameOf(ContinuityLevel::C1), "C1");
    EXPECT_EQ(nameOf(ContinuityLevel::G2), "G2");
    EXPECT_EQ(nameOf(ContinuityLevel::C2), "C2");
}

TEST(Continuity, UniformBSplineAndNaturalSplinesAreC2) {
    Rng rng(1401);
    for (int trial = 0; trial < 300; ++trial) {
        const std::size_t n = static_cast<std::size_t>(rng.integer(5, 12));
        // Far from the origin, to check that the tolerances are relative to
        // the curve's size and not to its coordinates.
        const Vec3 offset = trial % 3 == 0 ? rng.point(-1e4, 1e4) : Vec3(0.0);
        auto p = randomPoints(rng, n);
        for (Point3& q : p) q += offset;
        const auto bspline = *uniformCubicBSpline(p);
        const auto natural = *naturalCubicSpline(p);
        for (const PiecewiseCubic* c : {&bspline, &natural}) {
            const auto joints = analyzeContinuity(*c);
            ASSERT_EQ(joints.size(), c->pieceCount() - 1);
            for (const JointContinuity& j : joints) {
                EXPECT_EQ(j.level, ContinuityLevel::C2) << nameOf(j.level);
                EXPECT_TRUE(j.c0 && j.g1 && j.c1 && j.g2 && j.c2 && j.regular);
                EXPECT_NEAR(j.speedRatio, 1.0, 1e-9);
            }
        }
        // Closed curves report the closing joint too.
        std::vector<Point3> loop = p;
        loop.insert(loop.end(), p.begin(), p.begin() + 3);
        const auto closedBSpline = *uniformCubicBSpline(loop);
        const auto periodic = *periodicCubicSpline(p);
        for (const PiecewiseCubic* c : {&closedBSpline, &periodic}) {
            const auto joints = analyzeContinuity(*c);
            ASSERT_EQ(joints.size(), c->pieceCount());
            for (const JointContinuity& j : joints) EXPECT_EQ(j.level, ContinuityLevel::C2) << nameOf(j.level);
        }
    }
}

TEST(Continuity, CatmullRomIsC1NotC2AndCentripetalIsC1OnlyInItsOwnParameter) {
    Rng rng(1402);
    int uniformC1 = 0, centripetalG1 = 0, centripetalOwnC1 = 0, joints = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const auto p = randomPoints(rng, static_cast<std::size_t>(rng.integer(4, 9)));
        const auto uniform = *catmullRomSpline(p, CatmullRomParam::Uniform);
        const auto centripetal = *catmullRomSpline(p, CatmullRomParam::Centripetal);
        const auto t = catmullRomKnots(p, CatmullRomParam::Centripetal);
        const auto ju = analyzeContinuity(uniform);
        const auto jc = analyzeContinuity(centripetal);
        ASSERT_EQ(ju.size(), p.size() - 2);
        ASSERT_EQ(jc.size(), p.size() - 2);
        for (std::size_t k = 0; k < ju.size(); ++k) {
            ++joints;
            // Random data: second derivatives jump, and so do curvatures.
            if (ju[k].level == ContinuityLevel::C1 && ju[k].g1 && !ju[k].c2) ++uniformC1;
            if (jc[k].level == ContinuityLevel::G1 && !jc[k].c1) ++centripetalG1;
            // Speeds in u in the ratio of the knot intervals.
            const double ratio = (t[k + 2] - t[k + 1]) / (t[k + 1] - t[k]);
            EXPECT_NEAR(jc[k].speedRatio, ratio, 1e-12 * ratio);
            // In t: divide d1 by Δ and d2 by Δ² on each side.
            const double hl = t[k + 1] - t[k], hr = t[k + 2] - t[k + 1];
            Jet left = jetOf(centripetal.pieces[k], 1.0), right = jetOf(centripetal.pieces[k + 1], 0.0);
            left.d1 /= hl, left.d2 /= hl * hl;
            right.d1 /= hr, right.d2 /= hr * hr;
            const auto own = classifyJoint(left, right, kDefaultContinuityTolerance, 10.0);
            if (own.c1 && own.g1 && !own.c2) ++centripetalOwnC1;
        }
    }
    EXPECT_EQ(uniformC1, joints);
    EXPECT_EQ(centripetalG1, joints);
    EXPECT_EQ(centripetalOwnC1, joints);
}

TEST(Continuity, CollinearUnequalHandlesAreG1NotC1) {
    Rng rng(1403);
    for (int trial = 0; trial < 500; ++trial) {
        // Left piece a0..a3, right piece starting at a3 with its first handle
        // on the line through a2 and a3: b1 = a3 + lambda (a3 - a2).
        const auto a = randomPoints(rng, 4);
        const double lambda = rng.uniform(0.2, 3.0);
        const auto rest = randomPoints(rng, 2);
        PiecewiseCubic c;
        c.pieces.push_back({{a[0], a[1], a[2], a[3]}});
        c.pieces.push_back({{a[3], a[3] + lambda * (a[3] - a[2]), rest[0], rest[1]}});
        const auto j = analyzeContinuity(c);
        ASSERT_EQ(j.size(), 1u);
        const bool equal = std::abs(lambda - 1.0) < 1e-6;
        if (equal) continue;
        EXPECT_EQ(j[0].level, ContinuityLevel::G1) << nameOf(j[0].level) << " lambda " << lambda;
        EXPECT_TRUE(j[0].g1);
        EXPECT_FALSE(j[0].c1);
        EXPECT_NEAR(j[0].speedRatio, lambda, 1e-12 * lambda);
        EXPECT_LE(j[0].tangentAngle, 1e-12);
        EXPECT_EQ(j[0].gap, 0.0);
        // Equal handles: C1.
        c.pieces[1].cp[1] = a[3] + (a[3] - a[2]);
        EXPECT_EQ(analyzeContinuity(c)[0].level, ContinuityLevel::C1);
    }
}

TEST(Continuity, ReparameterizedPieceIsG2NotC2) {
    Rng rng(1404);
    for (int trial = 0; trial < 500; ++trial) {
        // A C2 B-spline joint whose right piece is replaced by its first part
        // B(lambda s): same shape, d1 scaled by lambda, d2 by lambda^2.
        auto c = *uniformCubicBSpline(randomPoints(rng, 5));
        const double lambda = rng.uniform(0.3, 0.9);
        c.pieces[1] = c.pieces[1].splitAt(lambda).first;
        const auto j = analyzeContinuity(c);
        ASSERT_EQ(j.size(), 1u);
        EXPECT_EQ(j[0].level, ContinuityLevel::G2) << nameOf(j[0].level);
        EXPECT_TRUE(j[0].g1 && j[0].g2);
        EXPECT_FALSE(j[0].c1 || j[0].c2);
        EXPECT_NEAR(j[0].speedRatio, lambda, 1e-12);

        // A quadratic reparameterization s + mu s^2/2 keeps d1 and adds
        // mu d1 to d2: C1 and G2, still not C2.
        auto [left, right] = randomC2Joint(rng);
        const double mu = rng.uniform(0.1, 1.0);
        right.d2 += mu * right.d1;
        const auto q = classifyJoint(left, right);
        EXPECT_EQ(q.level, ContinuityLevel::G2) << nameOf(q.level);
        EXPECT_TRUE(q.c1 && q.g2);
        EXPECT_FALSE(q.c2);
        EXPECT_NEAR(q.secondDerivativeDifference, mu * glm::length(right.d1), 1e-12 * glm::length(right.d1));
    }
}

TEST(Continuity, PerturbationsLowerTheLevelByWhatTheyBreak) {
    Rng rng(1405);
    const double eps = 1e-6;  // far above the tolerance, far below the data
    for (int trial = 0; trial < 500; ++trial) {
        const auto [left, right] = randomC2Joint(rng);
        const double L = 10.0;
        ASSERT_EQ(classifyJoint(left, right, kDefaultContinuityTolerance, L).level, ContinuityLevel::C2);
        // Tiny perturbations, 1e-3 of the tolerance, change nothing.
        Jet r = right;
        r.position += 1e-12 * L * rng.unitVector();
        r.d1 += 1e-12 * glm::length(r.d1) * rng.unitVector();
        r.d2 += 1e-12 * glm::length(r.d2) * rng.unitVector();
        EXPECT_EQ(classifyJoint(left, r, kDefaultContinuityTolerance, L).level, ContinuityLevel::C2);

        // A gap: discontinuous.
        r = right;
        const Vec3 jump = eps * L * rng.unitVector();
        r.position += jump;
        auto j = classifyJoint(left, r, kDefaultContinuityTolerance, L);
        EXPECT_EQ(j.level, ContinuityLevel::None);
        EXPECT_NEAR(j.gap, glm::length(jump), 1e-12 * L);

        // A turned tangent: a corner, C0 only; the angle is measured.
        r = right;
        const double angle = eps * rng.uniform(1.0, 100.0);
        const RigidMotion turn{perpendicular(rng, r.d1), angle, Vec3(0.0)};
        r.d1 = turn.rotate(r.d1);
        j = classifyJoint(left, r, kDefaultContinuityTolerance, L);
        EXPECT_EQ(j.level, ContinuityLevel::C0) << nameOf(j.level);
        EXPECT_NEAR(j.tangentAngle, angle, 1e-9 * angle);

        // A changed speed along the same tangent: G1 (the curvature, which
        // depends on the speed, changes too).
        r = right;
        const double factor = 1.0 + eps * rng.uniform(1.0, 100.0);
        r.d1 *= factor;
        j = classifyJoint(left, r, kDefaultContinuityTolerance, L);
        EXPECT_EQ(j.level, ContinuityLevel::G1) << nameOf(j.level);
        EXPECT_NEAR(j.speedRatio, factor, 1e-12);

        // A changed second derivative off the tangent: C1, not G2.
        r = right;
        const Vec3 bend = eps * glm::length(r.d2) * perpendicular(rng, r.d1);
        r.d2 += bend;
        j = classifyJoint(left, r, kDefaultContinuityTolerance, L);
        EXPECT_EQ(j.level, ContinuityLevel::C1) << nameOf(j.level);
        EXPECT_FALSE(j.g2);
        EXPECT_NEAR(j.secondDerivativeDifference, glm::length(bend), 1e-12 * glm::length(r.d2));
        // The curvature vector changes by the bend over the squared speed.
        const double expected = glm::length(bend) / lengthSquared(r.d1);
        EXPECT_NEAR(j.curvatureDifference, expected, 1e-6 * expected);
    }
}

TEST(Continuity, ZeroSpeedJointIsC1WithoutG1) {
    // Both one-sided derivatives vanish (a doubled control point on each
    // side of the joint): the parametric test passes but the tangent is
    // undefined, and here the curve turns a right angle there.
    PiecewiseCubic c;
    c.pieces.push_back({{Point3(-3, 0, 0), Point3(-2, 0, 0), Point3(0, 0, 0), Point3(0, 0, 0)}});
    c.pieces.push_back({{Point3(0, 0, 0), Point3(0, 0, 0), Point3(0, 2, 0), Point3(0, 3, 0)}});
    const auto j = analyzeContinuity(c);
    ASSERT_EQ(j.size(), 1u);
    EXPECT_TRUE(j[0].c0 && j[0].c1);
    EXPECT_FALSE(j[0].regular || j[0].g1 || j[0].g2 || j[0].c2);
    EXPECT_EQ(j[0].level, ContinuityLevel::C1);
    EXPECT_EQ(j[0].tangentAngle, 0.0);
    EXPECT_EQ(j[0].speedRatio, 0.0);
    // With the default length scale (the larger speed, here 0) only exact
    // agreement counts.
    EXPECT_EQ(classifyJoint(jetOf(c.pieces[0], 1.0), jetOf(c.pieces[1], 0.0)).level, ContinuityLevel::C1);
}

TEST(Continuity, CountsJointsOfOpenAndClosedCurves) {
    EXPECT_TRUE(analyzeContinuity(PiecewiseCubic{}).empty());
    PiecewiseCubic one;
    one.pieces.push_back({{Point3(0, 0, 0), Point3(1, 1, 0), Point3(2, 1, 0), Point3(3, 0, 0)}});
    EXPECT_TRUE(analyzeContinuity(one).empty());
    // A single closed piece has its closing joint.
    one.pieces[0].cp[3] = one.pieces[0].cp[0];
    const auto loop = analyzeContinuity(one);
    ASSERT_EQ(loop.size(), 1u);
    EXPECT_EQ(loop[0].level, ContinuityLevel::C0);
    // Pieces that do not meet.
    PiecewiseCubic apart = one;
    apart.pieces.push_back({{Point3(5, 0, 0), Point3(6, 0, 0), Point3(7, 0, 0), Point3(8, 0, 0)}});
    const auto j = analyzeContinuity(apart);
    ASSERT_EQ(j.size(), 1u);
    EXPECT_EQ(j[0].level, ContinuityLevel::None);
    EXPECT_EQ(j[0].gap, 5.0);
}

}  // namespace
}  // namespace swept::test
