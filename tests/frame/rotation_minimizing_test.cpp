// Properties of rotation-minimizing frames (frame/rotation_minimizing.h):
// orthonormality, no rotation about the tangent (against a much finer
// sampling of the same curve), exact closure of loops with the twist
// predicted by the total torsion, invariance under rigid motions, and the
// documented rules for the first frame.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "frame_test_helpers.h"
#include "swept/frame/frenet.h"
#include "swept/frame/rotation_minimizing.h"

namespace swept::test {
namespace {

/// The largest |N_coarse(u) - N_fine(u)| over the coarse samples; the fine
/// sampling has `factor` times the steps, so coarse sample i is fine sample
/// factor·i (same parameter, bitwise the same point and tangent).
double coarseFineGap(const PiecewiseCubic& curve, std::uint32_t steps, std::uint32_t factor) {
    const auto coarse = sampleUniform(curve, steps);
    const auto fine = sampleUniform(curve, steps * factor);
    const RmfFrames a = rotationMinimizingFrames(coarse);
    const RmfFrames b = rotationMinimizingFrames(fine);
    double gap = 0.0;
    for (std::size_t i = 0; i < coarse.size(); ++i) {
        const std::size_t j = factor * i;
        EXPECT_EQ(coarse[i].position, fine[j].position);
        gap = std::max(gap, maxAbs(a.frames[i].normal - b.frames[j].normal));
    }
    return gap;
}

TEST(RotationMinimizingFrames, OrthonormalRightHandedAlongTheTangent) {
    Rng rng(701);
    for (int trial = 0; trial < 600; ++trial) {
        PiecewiseCubic curve;
        switch (trial % 3) {
            case 0:
                curve = *piecewiseBezier(randomPoints(rng, 3 * static_cast<std::size_t>(rng.integer(1, 4)) + 1));
                break;
            case 1:
                curve = randomUniformBSpline(rng, 4, 9);
                break;
            default:
                curve =
                    *uniformCubicBSpline(closedLoop(randomPoints(rng, static_cast<std::size_t>(rng.integer(4, 8)))));
        }
        const auto samples = sampleUniform(curve, static_cast<std::uint32_t>(rng.integer(2, 24)));
        const RmfFrames r = rotationMinimizingFrames(samples);
        ASSERT_EQ(r.frames.size(), samples.size());
        for (std::size_t i = 0; i < samples.size(); ++i) {
            expectOrthonormalRightHanded(r.frames[i], 1e-12, "rmf", i);
            EXPECT_EQ(r.frames[i].origin, samples[i].position);
            // The tangent is the sample's (normalised derivative); a closed
            // loop's last frame is its first, whose tangent agrees to 1e-9.
            if (r.closed && i + 1 == samples.size()) {
                EXPECT_LE(maxAbs(r.frames[i].tangent - samples[i].tangent), 1e-9);
            } else {
                EXPECT_EQ(r.frames[i].tangent, samples[i].tangent);
            }
        }
    }
}

TEST(RotationMinimizingFrames, CoarseFramesAgreeWithFineOnes) {
    // Double reflection is fourth-order accurate (Wang et al. 2008, §4): the
    // gap between frames at 8, 16 and 32 steps per piece and those of a 16×
    // finer sampling shrinks by about 16 per halving of the step. Ask for
    // more than second order over two halvings (> 40, where h^2 gives 16)
    // and more than 10 over the last one. A rule that turned the frame
    // about T would not converge at all.
    Rng rng(702);
    int trials = 0;
    for (int trial = 0; trial < 60; ++trial) {
        const auto curve = randomUniformBSpline(rng, 4, 7);
        const double g8 = coarseFineGap(curve, 8, 16);
        const double g16 = coarseFineGap(curve, 16, 16);
        const double g32 = coarseFineGap(curve, 32, 16);
        if (g32 < 1e-11) continue;  // essentially planar: nothing to measure
        ++trials;
        EXPECT_LT(g32, 1e-4) << "trial " << trial;
        EXPECT_GT(g8 / g32, 40.0) << "trial " << trial << ": " << g8 << " " << g16 << " " << g32;
        EXPECT_GT(g16 / g32, 10.0) << "trial " << trial << ": " << g8 << " " << g16 << " " << g32;
    }
    EXPECT_GT(trials, 40);
}

TEST(RotationMinimizingFrames, NoAngularVelocityAboutTheTangent) {
    // The component of the frame's rotation about T between neighbours,
    //   ω_i = (N_{i+1} - N_i)·(B_i + B_{i+1})/2 / |x_{i+1} - x_i|,
    // vanishes for an exact RMF and is O(h^2) for the sampled one, while for
    // Frenet frames it is the torsion τ. Random wobbly 3D curves keep the
    // curvature bounded so that h^2 is small in the curve's own scale; the
    // loop correction is off, so the frames are the plain RMF.
    Rng rng(703);
    const RmfParams plain = openLoops<RmfParams>();
    for (int trial = 0; trial < 100; ++trial) {
        const auto curve =
            *uniformCubicBSpline(wobblyLoopPoints(rng, static_cast<std::size_t>(rng.integer(5, 9)), 0.5));
        const auto samples = sampleUniform(curve, 128);
        const RmfFrames r = rotationMinimizingFrames(samples, plain);
        const FrenetFrames f = frenetFrames(samples);
        ASSERT_EQ(f.fallbacks, 0u);
        double rmfRate = 0.0, frenetRate = 0.0;
        for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
            const double ds = glm::length(samples[i + 1].position - samples[i].position);
            auto rate = [&](const Frame& a, const Frame& b) {
                return std::abs(glm::dot(b.normal - a.normal, 0.5 * (a.binormal + b.binormal))) / ds;
            };
            rmfRate = std::max(rmfRate, rate(r.frames[i], r.frames[i + 1]));
            frenetRate = std::max(frenetRate, rate(f.frames[i], f.frames[i + 1]));
        }
        EXPECT_LT(rmfRate, 1e-4) << "trial " << trial;
        // The measure does see rotation about T: the Frenet frames turn.
        EXPECT_GT(frenetRate, 0.1) << "trial " << trial;
    }
}

TEST(RotationMinimizingFrames, ClosedLoopsCloseExactly) {
    Rng rng(704);
    for (int trial = 0; trial < 300; ++trial) {
        const auto cp = trial % 2 == 0 ? closedLoop(randomPoints(rng, static_cast<std::size_t>(rng.integer(4, 9))))
                                       : wobblyLoopPoints(rng, static_cast<std::size_t>(rng.integer(5, 10)));
        const auto samples = sampleUniform(*uniformCubicBSpline(cp), static_cast<std::uint32_t>(rng.integer(4, 32)));
        const RmfFrames r = rotationMinimizingFrames(samples);
        ASSERT_TRUE(r.closed) << "trial " << trial;
        EXPECT_TRUE(std::isfinite(r.twist));
        EXPECT_GT(r.twist, -M_PI - 1e-12);
        EXPECT_LE(r.twist, M_PI + 1e-12);
        const Frame& first = r.frames.front();
        const Frame& last = r.frames.back();
        EXPECT_EQ(last.tangent, first.tangent);
        EXPECT_EQ(last.normal, first.normal);
        EXPECT_EQ(last.binormal, first.binormal);
        EXPECT_EQ(last.origin, samples.back().position);
        EXPECT_EQ(samples.back().position, samples.front().position);
    }
}

TEST(RotationMinimizingFrames, TwistIsSpreadByArcLength) {
    // With closeLoops, frame i is the open RMF turned by α·s_i/S, where s_i is
    // the polyline arc length and α the angle from the last open normal to
    // the first.
    Rng rng(705);
    for (int trial = 0; trial < 200; ++trial) {
        const auto cp = wobblyLoopPoints(rng, static_cast<std::size_t>(rng.integer(5, 10)), 0.6);
        const auto samples = sampleUniform(*uniformCubicBSpline(cp), 16);
        const RmfFrames a = rotationMinimizingFrames(samples, openLoops<RmfParams>());
        const RmfFrames b = rotationMinimizingFrames(samples);
        EXPECT_FALSE(a.closed);
        ASSERT_TRUE(b.closed);
        const double alpha =
            std::atan2(glm::dot(glm::cross(a.frames.back().normal, a.frames.front().normal), a.frames.front().tangent),
                       glm::dot(a.frames.back().normal, a.frames.front().normal));
        EXPECT_NEAR(b.twist, alpha, 1e-12);
        std::vector<double> s(samples.size(), 0.0);
        for (std::size_t i = 1; i < samples.size(); ++i)
            s[i] = s[i - 1] + glm::length(samples[i].position - samples[i - 1].position);
        for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
            const double turned = signedAngle(a.frames[i].normal, b.frames[i].normal, a.frames[i].tangent);
            EXPECT_NEAR(turned, alpha * s[i] / s.back(), 1e-12) << "sample " << i;
        }
    }
}

/// Total torsion ∫ τ ds of a piecewise cubic, τ = (C' × C'')·C''' / |C' × C''|^2
/// and ds = |C'| du, by composite Simpson's rule on each piece.
double totalTorsion(const PiecewiseCubic& curve, int intervals) {
    double total = 0.0;
    for (const auto& piece : curve.pieces) {
        const auto d1 = piece.derivative();
        const auto d2 = d1.derivative();
        const Vec3 d3 = d2.derivative();
        auto f = [&](double t) {
            const Vec3 a = d1.eval(t), b = d2.eval(t);
            const Vec3 c = glm::cross(a, b);
            return glm::dot(c, d3) / glm::dot(c, c) * glm::length(a);
        };
        const double h = 1.0 / intervals;
        double sum = f(0.0) + f(1.0);
        for (int k = 1; k < intervals; ++k) sum += (k % 2 == 1 ? 4.0 : 2.0) * f(k * h);
        total += sum * h / 3.0;
    }
    return total;
}

TEST(RotationMinimizingFrames, TwistOfALoopIsItsTotalTorsion) {
    // Against the Frenet frame, an RMF normal turns at the rate -τ (write
    // U = cos φ N + sin φ B; U'·(T × U) = φ' + τ = 0). The Frenet frame
    // closes, so the angle from the RMF's last normal back to its first is
    // ∫ τ ds modulo 2π.
    Rng rng(706);
    for (int trial = 0; trial < 100; ++trial) {
        const auto curve =
            *uniformCubicBSpline(wobblyLoopPoints(rng, static_cast<std::size_t>(rng.integer(6, 10)), 0.4));
        const auto samples = sampleUniform(curve, 64);
        const RmfFrames r = rotationMinimizingFrames(samples);
        ASSERT_TRUE(r.closed);
        const double expected = totalTorsion(curve, 512);
        EXPECT_NEAR(wrapAngle(r.twist - expected), 0.0, 1e-5)
            << "trial " << trial << ": twist " << r.twist << ", total torsion " << expected;
    }
}

TEST(RotationMinimizingFrames, PlanarLoopHasNoTwist) {
    // A planar loop in any plane: the RMF keeps B along the plane's normal
    // and comes back to itself (zero holonomy).
    Rng rng(707);
    for (int trial = 0; trial < 200; ++trial) {
        auto cp = wobblyLoopPoints(rng, static_cast<std::size_t>(rng.integer(5, 9)), 0.0);
        const RigidMotion m = randomMotion(rng);
        for (Point3& p : cp) p = m.apply(p);
        const auto samples = sampleUniform(*uniformCubicBSpline(cp), 16);
        const RmfFrames r = rotationMinimizingFrames(samples);
        ASSERT_TRUE(r.closed);
        EXPECT_NEAR(r.twist, 0.0, 1e-10);
        const Vec3 planeNormal = m.rotate(Vec3{0, 0, 1});
        for (const Frame& f : r.frames) EXPECT_NEAR(std::abs(glm::dot(f.binormal, planeNormal)), 1.0, 1e-10);
    }
}

TEST(RotationMinimizingFrames, InvariantUnderRigidMotions) {
    // Frames of the moved curve are the moved frames: the first frame comes
    // from the geometry (principal normal), not from the coordinate axes.
    Rng rng(708);
    for (int trial = 0; trial < 400; ++trial) {
        const bool loop = trial % 2 == 1;
        auto cp = loop ? wobblyLoopPoints(rng, static_cast<std::size_t>(rng.integer(5, 9)))
                       : randomPoints(rng, static_cast<std::size_t>(rng.integer(4, 9)));
        const std::uint32_t steps = static_cast<std::uint32_t>(rng.integer(4, 20));
        const auto samples = sampleUniform(*uniformCubicBSpline(cp), steps);
        const RmfFrames a = rotationMinimizingFrames(samples);
        const RigidMotion m = randomMotion(rng);
        for (Point3& p : cp) p = m.apply(p);
        const auto moved = sampleUniform(*uniformCubicBSpline(cp), steps);
        const RmfFrames b = rotationMinimizingFrames(moved);
        EXPECT_EQ(a.rule, InitialFrameRule::PrincipalNormal);
        EXPECT_EQ(b.rule, InitialFrameRule::PrincipalNormal);
        EXPECT_EQ(a.closed, loop);
        EXPECT_EQ(b.closed, loop);
        EXPECT_NEAR(a.twist, b.twist, 1e-9);
        for (std::size_t i = 0; i < samples.size(); ++i) {
            EXPECT_LE(maxAbs(b.frames[i].origin - m.apply(a.frames[i].origin)), 1e-9);
            EXPECT_LE(maxAbs(b.frames[i].tangent - m.rotate(a.frames[i].tangent)), 1e-9);
            EXPECT_LE(maxAbs(b.frames[i].normal - m.rotate(a.frames[i].normal)), 1e-9)
                << "trial " << trial << " frame " << i;
            EXPECT_LE(maxAbs(b.frames[i].binormal - m.rotate(a.frames[i].binormal)), 1e-9);
        }
    }
}

TEST(RotationMinimizingFrames, FirstNormalIsThePrincipalNormal) {
    Rng rng(709);
    for (int trial = 0; trial < 500; ++trial) {
        const auto samples = sampleUniform(randomUniformBSpline(rng, 4, 8), 8);
        const RmfFrames r = rotationMinimizingFrames(samples);
        ASSERT_EQ(r.rule, InitialFrameRule::PrincipalNormal);
        const Vec3& t = samples[0].tangent;
        const Vec3 principal = unit(samples[0].d2 - glm::dot(samples[0].d2, t) * t);
        EXPECT_LE(maxAbs(r.frames[0].normal - principal), 1e-12);
    }
}

TEST(RotationMinimizingFrames, StraightStartCarriesTheFirstBendBack) {
    // A straight first piece (integer points on a line, so C'' = 0 exactly)
    // and a bend after it: the normal at the first bend is its principal
    // normal, and the straight start has that same normal throughout.
    const std::vector<Point3> cp = {Point3{0, 0, 0},  Point3{1, 2, 3},  Point3{2, 4, 6}, Point3{3, 6, 9},
                                    Point3{4, 8, 12}, Point3{6, 5, 13}, Point3{7, 9, 8}};
    const auto samples = sampleUniform(*piecewiseBezier(cp), 10);
    const RmfFrames r = rotationMinimizingFrames(samples);
    EXPECT_EQ(r.rule, InitialFrameRule::PrincipalNormal);
    const CurveSample& bend = samples[10];
    const Vec3 principal = unit(bend.d2 - glm::dot(bend.d2, bend.tangent) * bend.tangent);
    EXPECT_LE(maxAbs(r.frames[10].normal - principal), 1e-12);
    for (std::size_t i = 0; i < 10; ++i) EXPECT_LE(maxAbs(r.frames[i].normal - principal), 1e-12) << "sample " << i;
}

TEST(RotationMinimizingFrames, XYPlaneCurvesHaveBinormalPlusZ) {
    Rng rng(710);
    for (int trial = 0; trial < 500; ++trial) {
        auto cp = trial % 2 == 0 ? randomPoints(rng, 3 * static_cast<std::size_t>(rng.integer(1, 4)) + 1)
                                 : closedLoop(randomPoints(rng, static_cast<std::size_t>(rng.integer(4, 8))));
        for (Point3& p : cp) p.z = 0.0;
        const auto curve = trial % 2 == 0 ? *piecewiseBezier(cp) : *uniformCubicBSpline(cp);
        const auto samples = sampleUniform(curve, static_cast<std::uint32_t>(rng.integer(2, 20)));
        const RmfFrames r = rotationMinimizingFrames(samples);
        EXPECT_EQ(r.rule, InitialFrameRule::PlanarXY);
        for (std::size_t i = 0; i < samples.size(); ++i) {
            EXPECT_LE(maxAbs(r.frames[i].binormal - Vec3{0, 0, 1}), 1e-12) << "trial " << trial << " sample " << i;
            EXPECT_LE(maxAbs(r.frames[i].normal - glm::cross(Vec3{0, 0, 1}, r.frames[i].tangent)), 1e-12);
        }
        if (r.closed) {
            EXPECT_NEAR(r.twist, 0.0, 1e-12);
        }
    }
    // Circles, including the course's radius-0 probe circle.
    for (double radius : {2.0, 0.5, -1.0}) {
        const auto samples = sampleCircle(Circle{{1.0, -2.0}, radius}, 40);
        const RmfFrames r = rotationMinimizingFrames(samples);
        EXPECT_EQ(r.rule, InitialFrameRule::PlanarXY);
        EXPECT_TRUE(r.closed);
        for (const Frame& f : r.frames) EXPECT_LE(maxAbs(f.binormal - Vec3{0, 0, 1}), 1e-12) << "radius " << radius;
    }
}

TEST(RotationMinimizingFrames, CoincidentSamplesDoNotFlipTheFrame) {
    // A radius-0 circle (the course's probe) is one point whose tangent turns:
    // every chord is zero. It lies in z = 0, so the documented rule gives
    // B = +z and N = z × T at every sample, as courseFrames does; and with no
    // distance travelled, the rotation-minimizing way to turn T_i into
    // T_{i+1} is the rotation about T_i × T_{i+1} (here ±z), which keeps B.
    for (std::uint32_t steps : {4u, 7u, 40u}) {
        const auto samples = sampleCircle(Circle{{1.0, -2.0}, 0.0}, steps);
        const RmfFrames r = rotationMinimizingFrames(samples);
        EXPECT_EQ(r.rule, InitialFrameRule::PlanarXY);
        std::size_t flipped = 0, firstFlipped = samples.size();
        for (std::size_t i = 0; i < samples.size(); ++i) {
            expectOrthonormalRightHanded(r.frames[i], 1e-12, "rmf", i);
            const bool ok = maxAbs(r.frames[i].binormal - Vec3{0, 0, 1}) <= 1e-12 &&
                            maxAbs(r.frames[i].normal - glm::cross(Vec3{0, 0, 1}, samples[i].tangent)) <= 1e-12;
            if (!ok) {
                ++flipped;
                firstFlipped = std::min(firstFlipped, i);
            }
        }
        EXPECT_EQ(flipped, 0u) << "steps " << steps << ": " << flipped << " of " << samples.size()
                               << " frames do not have B = +z, N = z × T; the first is frame " << firstFlipped
                               << " with B = (" << r.frames[firstFlipped % samples.size()].binormal.x << ", "
                               << r.frames[firstFlipped % samples.size()].binormal.y << ", "
                               << r.frames[firstFlipped % samples.size()].binormal.z << ")";
    }
}

TEST(RotationMinimizingFrames, StraightLineUsesAxisFallback) {
    Rng rng(711);
    for (int trial = 0; trial < 300; ++trial) {
        const Point3 a = rng.point(-5, 5);
        Vec3 d = rng.unitVector();
        if (std::abs(d.z) < 0.1) d.z = 0.5;  // not in a plane z = const
        std::vector<Point3> cp = {a, a + d, a + 2.0 * d, a + 3.0 * d};
        const auto samples = sampleUniform(*piecewiseBezier(cp), 8);
        const RmfFrames r = rotationMinimizingFrames(samples);
        EXPECT_EQ(r.rule, InitialFrameRule::AxisFallback);
        EXPECT_FALSE(r.closed);
        const Vec3 n0 = axisPerpendicular(samples[0].tangent);
        for (std::size_t i = 0; i < samples.size(); ++i) {
            expectOrthonormalRightHanded(r.frames[i], 1e-12, "line", i);
            EXPECT_LE(maxAbs(r.frames[i].normal - n0), 1e-9) << "sample " << i;
        }
    }
    // A straight line in the plane z = 0 follows the planar rule first.
    const std::vector<Point3> flat = {Point3{0, 0, 0}, Point3{1, 1, 0}, Point3{2, 2, 0}, Point3{3, 3, 0}};
    const RmfFrames r = rotationMinimizingFrames(sampleUniform(*piecewiseBezier(flat), 4));
    EXPECT_EQ(r.rule, InitialFrameRule::PlanarXY);
    for (const Frame& f : r.frames) EXPECT_LE(maxAbs(f.binormal - Vec3{0, 0, 1}), 1e-15);
}

TEST(RotationMinimizingFrames, InitialNormalIsHonoured) {
    // The given direction, made perpendicular to T_0, is the first normal;
    // the rest differ from the default RMF by one constant turn about T.
    Rng rng(712);
    for (int trial = 0; trial < 400; ++trial) {
        auto cp = randomPoints(rng, static_cast<std::size_t>(rng.integer(4, 8)));
        if (trial % 4 == 0) {
            for (Point3& p : cp) p.z = 0.0;  // the given normal wins over the planar rule too
        }
        const auto samples = sampleUniform(*uniformCubicBSpline(cp), 12);
        RmfParams params;
        const Vec3 up = rng.point(-2, 2);
        params.initialNormal = up;
        const RmfFrames r = rotationMinimizingFrames(samples, params);
        const RmfFrames plain = rotationMinimizingFrames(samples);
        EXPECT_EQ(r.rule, InitialFrameRule::Given);
        const Vec3& t = samples[0].tangent;
        EXPECT_LE(maxAbs(r.frames[0].normal - unit(up - glm::dot(up, t) * t)), 1e-12);
        const double phi = signedAngle(plain.frames[0].normal, r.frames[0].normal, t);
        for (std::size_t i = 0; i < samples.size(); ++i) {
            const double turn = signedAngle(plain.frames[i].normal, r.frames[i].normal, r.frames[i].tangent);
            EXPECT_NEAR(wrapAngle(turn - phi), 0.0, 1e-10) << "sample " << i;
        }
    }
    // A given normal along T cannot be used: another rule applies, without NaN.
    const std::vector<Point3> cp = {Point3{0, 0, 0}, Point3{1, 0, 0}, Point3{2, 1, 0.5}, Point3{3, 1, 1}};
    const auto samples = sampleUniform(*piecewiseBezier(cp), 8);
    RmfParams along;
    along.initialNormal = Vec3{2, 0, 0};
    const RmfFrames r = rotationMinimizingFrames(samples, along);
    EXPECT_NE(r.rule, InitialFrameRule::Given);
    for (std::size_t i = 0; i < r.frames.size(); ++i) expectOrthonormalRightHanded(r.frames[i], 1e-12, "rmf", i);
}

TEST(RotationMinimizingFrames, EmptyAndSingleSample) {
    EXPECT_TRUE(rotationMinimizingFrames(std::vector<CurveSample>{}).frames.empty());
    CurveSample s;
    s.position = {1, 2, 3};
    s.tangent = s.tangentIn = unit(Vec3{1, 1, 1});
    const RmfFrames r = rotationMinimizingFrames(std::vector<CurveSample>{s});
    ASSERT_EQ(r.frames.size(), 1u);
    expectOrthonormalRightHanded(r.frames[0], 1e-14, "single", 0);
    EXPECT_FALSE(r.closed);
}

}  // namespace
}  // namespace swept::test
