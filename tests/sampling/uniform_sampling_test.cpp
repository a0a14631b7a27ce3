// Properties of uniform sampling (sampling/uniform_sampling.h): counts,
// joints, the tangents on either side of a joint, tangents where the first
// derivative vanishes, and circles that close bit for bit.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <ostream>
#include <vector>

#include <gtest/gtest.h>

#include "swept/curve/piecewise_cubic.h"
#include "swept/sampling/uniform_sampling.h"
#include "test_support.h"

namespace swept::test {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Points with runs of repeats (each point copies the previous one with
/// probability `repeat`).
std::vector<Point3> randomPoints(Rng& rng, std::size_t n, double repeat = 0.0) {
    std::vector<Point3> p;
    for (std::size_t i = 0; i < n; ++i)
        p.push_back(i > 0 && rng.uniform(0.0, 1.0) < repeat ? p.back() : rng.point(-1.0, 1.0));
    return p;
}

/// randomPoints(rng, same.size()) with point i replaced by point same[i], an
/// index that keeps its own point: a polygon with coincident control points.
std::vector<Point3> randomPointsCoinciding(Rng& rng, const std::vector<std::size_t>& same) {
    std::vector<Point3> p = randomPoints(rng, same.size());
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = p[same[i]];
    return p;
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void expectUnitAndFinite(const CurveSample& s) {
    ASSERT_TRUE(finite(s.tangent)) << "u " << s.u;
    ASSERT_TRUE(finite(s.tangentIn)) << "u " << s.u;
    EXPECT_NEAR(glm::length(s.tangent), 1.0, 4.0 * kEps) << "u " << s.u;
    EXPECT_NEAR(glm::length(s.tangentIn), 1.0, 4.0 * kEps) << "u " << s.u;
}

Vec3 unit(const Vec3& v) { return v / glm::length(v); }

/// A random piecewise Bézier curve and its uniform samples: the number of
/// pieces drawn from [minPieces, maxPieces] first, then steps from [1,
/// maxSteps], then the 3 pieces + 1 control points (randomPoints with
/// `repeat`).
struct SampledChain {
    std::size_t pieces = 0;
    std::uint32_t steps = 0;
    std::vector<Point3> cp;
    PiecewiseCubic curve;
    std::vector<CurveSample> samples;
};

SampledChain randomSampledChain(Rng& rng, int minPieces, int maxPieces, int maxSteps, double repeat = 0.0) {
    SampledChain c;
    c.pieces = static_cast<std::size_t>(rng.integer(minPieces, maxPieces));
    c.steps = static_cast<std::uint32_t>(rng.integer(1, maxSteps));
    c.cp = randomPoints(rng, 3 * c.pieces + 1, repeat);
    c.curve = *piecewiseBezier(c.cp);
    c.samples = sampleUniform(c.curve, c.steps);
    return c;
}

TEST(SampleUniform, CountIsPiecesTimesStepsPlusOne) {
    Rng rng(501);
    for (int trial = 0; trial < 500; ++trial) {
        const auto [pieces, steps, cp, curve, samples] = randomSampledChain(rng, 1, 8, 50);
        EXPECT_EQ(samples.size(), pieces * steps + 1);
        EXPECT_EQ(samples.size(), uniformSampleCount(pieces, steps));
    }
    EXPECT_EQ(uniformSampleCount(3, 10), 31u);
}

TEST(SampleUniform, SamplesAreTheCurveAtUniformParameters) {
    Rng rng(502);
    for (int trial = 0; trial < 300; ++trial) {
        const auto [pieces, steps, cp, curve, samples] = randomSampledChain(rng, 1, 5, 30);
        for (std::size_t i = 0; i < samples.size(); ++i) {
            // Piece k = i / steps (the last sample closes the last piece at t = 1).
            const std::size_t k = std::min(i / steps, pieces - 1);
            const double t = static_cast<double>(i - k * steps) / steps;
            const CurveSample& s = samples[i];
            EXPECT_NEAR(s.u, static_cast<double>(k) + t, 8.0 * kEps);
            if (i > 0) {
                EXPECT_GT(s.u, samples[i - 1].u);
            }
            const auto& b = curve.pieces[k];
            EXPECT_LE(maxAbs(s.position - bernstein(b, t)), 16.0 * kEps);
            EXPECT_LE(maxAbs(s.d1 - bernsteinD1(b, t)), 64.0 * kEps);
            EXPECT_LE(maxAbs(s.d2 - bernsteinD2(b, t)), 256.0 * kEps);
            // The tangent is the normalised first derivative.
            EXPECT_LE(maxAbs(s.tangent - unit(bernsteinD1(b, t))), 1e-12);
        }
        EXPECT_EQ(samples.front().u, 0.0);
        EXPECT_EQ(samples.back().u, static_cast<double>(pieces));
    }
}

TEST(SampleUniform, JointsAreNotRepeated) {
    Rng rng(503);
    for (int trial = 0; trial < 300; ++trial) {
        const auto [pieces, steps, cp, curve, samples] = randomSampledChain(rng, 2, 6, 20);
        for (std::size_t i = 1; i < samples.size(); ++i) {
            EXPECT_NE(samples[i].position, samples[i - 1].position) << "sample " << i << " repeats";
        }
        for (std::size_t j = 1; j < pieces; ++j) {
            const CurveSample& joint = samples[j * steps];
            EXPECT_EQ(joint.u, static_cast<double>(j));
            EXPECT_EQ(joint.position, cp[3 * j]);
        }
    }
}

TEST(SampleUniform, JointCarriesFollowingPieceAndArrivingTangentIn) {
    // Independent handles on either side of every joint make corners.
    Rng rng(504);
    for (int trial = 0; trial < 500; ++trial) {
        const auto [pieces, steps, cp, curve, samples] = randomSampledChain(rng, 2, 6, 12);
        for (std::size_t i = 0; i < samples.size(); ++i) {
            const CurveSample& s = samples[i];
            expectUnitAndFinite(s);
            const bool joint = i % steps == 0 && i > 0 && i < samples.size() - 1;
            if (!joint) {
                EXPECT_EQ(s.tangentIn, s.tangent) << "sample " << i;
                continue;
            }
            const std::size_t j = 3 * (i / steps);
            // Leaving: the following piece's start, d1 = 3(P1 - P0), d2 = 6(P2 - 2P1 + P0).
            EXPECT_LE(maxAbs(s.d1 - 3.0 * (cp[j + 1] - cp[j])), 32.0 * kEps);
            EXPECT_LE(maxAbs(s.d2 - 6.0 * (cp[j + 2] - 2.0 * cp[j + 1] + cp[j])), 64.0 * kEps);
            EXPECT_LE(maxAbs(s.tangent - unit(cp[j + 1] - cp[j])), 1e-13);
            // Arriving: the previous piece's end tangent, along P3 - P2.
            EXPECT_LE(maxAbs(s.tangentIn - unit(cp[j] - cp[j - 1])), 1e-13);
        }
        // The end of the curve arrives (and "leaves") along the last handle.
        const std::size_t last = cp.size() - 1;
        EXPECT_LE(maxAbs(samples.back().tangent - unit(cp[last] - cp[last - 1])), 1e-13);
        EXPECT_LE(maxAbs(samples.back().tangentIn - unit(cp[last] - cp[last - 1])), 1e-13);
    }
}

TEST(SampleUniform, SmoothJointHasEqualTangents) {
    // A C1 chain (mirrored handles): tangent and tangentIn agree at joints.
    Rng rng(505);
    for (int trial = 0; trial < 300; ++trial) {
        auto cp = randomPoints(rng, 7);
        cp[4] = 2.0 * cp[3] - cp[2];
        const auto samples = sampleUniform(*piecewiseBezier(cp), 8);
        EXPECT_LE(maxAbs(samples[8].tangent - samples[8].tangentIn), 1e-12);
    }
}

TEST(SampleUniform, TangentsAreUnitAndNeverNaN) {
    // Random curves with runs of repeated control points, including pieces
    // that stand still.
    Rng rng(506);
    for (int trial = 0; trial < 2000; ++trial) {
        const auto [pieces, steps, cp, curve, samples] = randomSampledChain(rng, 1, 5, 16, 0.4);
        for (const CurveSample& s : samples) expectUnitAndFinite(s);
        if (cp.size() >= 4)
            for (const CurveSample& s : sampleUniform(*uniformCubicBSpline(cp), steps)) expectUnitAndFinite(s);
    }
}

/// Direction from C(t) to a point a little further along (or, arriving,
/// from a point a little before), from the closed form.
Vec3 chordLeaving(const CubicBezier<Point3>& b, double t, double h) {
    return unit(bernstein(b, t + h) - bernstein(b, t));
}
Vec3 chordArriving(const CubicBezier<Point3>& b, double t, double h) {
    return unit(bernstein(b, t) - bernstein(b, t - h));
}

TEST(SampleUniform, VanishingDerivativeTakesNextDerivativeWithTravelSign) {
    // Where C' = 0 the chord to a point at distance h in parameter turns
    // like O(h) toward the direction of the next non-vanishing derivative;
    // the sign must be that of travel (dot product near +1, not -1).
    Rng rng(507);
    const double h = 1e-5;
    for (int trial = 0; trial < 1000; ++trial) {
        // Both pieces have the form (A, A, B, B): double points at both ends,
        // so C' vanishes at the start, on both sides of the joint and at the
        // end. C(t) - A = (3t^2 - 2t^3)(B - A): the chords point exactly along B - A.
        const auto cp = randomPointsCoinciding(rng, {0, 0, 3, 3, 3, 6, 6});
        const auto curve = *piecewiseBezier(cp);
        const std::uint32_t steps = 4;
        const auto samples = sampleUniform(curve, steps);
        const auto& a = curve.pieces[0];
        const auto& b = curve.pieces[1];
        for (const CurveSample& s : samples) expectUnitAndFinite(s);
        // Start: d1 = 0, leave along +d2 = 6(P2 - P1).
        EXPECT_GT(glm::dot(samples[0].tangent, chordLeaving(a, 0.0, h)), 1.0 - 1e-6);
        EXPECT_LE(maxAbs(samples[0].tangent - unit(cp[2] - cp[0])), 1e-12);
        // Joint: arrive along -d2 of piece 0 (from P1 toward P2 = P3), leave along +d2 of piece 1.
        const CurveSample& joint = samples[steps];
        EXPECT_GT(glm::dot(joint.tangentIn, chordArriving(a, 1.0, h)), 1.0 - 1e-6);
        EXPECT_GT(glm::dot(joint.tangent, chordLeaving(b, 0.0, h)), 1.0 - 1e-6);
        EXPECT_LE(maxAbs(joint.tangentIn - unit(cp[3] - cp[1])), 1e-12);
        EXPECT_LE(maxAbs(joint.tangent - unit(cp[5] - cp[3])), 1e-12);
        // End: arriving at a double point, along -d2 = P3 - P1 of piece 1.
        EXPECT_GT(glm::dot(samples.back().tangentIn, chordArriving(b, 1.0, h)), 1.0 - 1e-6);
        EXPECT_GT(glm::dot(samples.back().tangent, chordArriving(b, 1.0, h)), 1.0 - 1e-6);
        // The nearby sample agrees in direction too (coarse, but the right sign).
        EXPECT_GT(glm::dot(samples[0].tangent, unit(samples[1].position - samples[0].position)), 0.0);
    }
}

TEST(SampleUniform, TriplePointTakesThirdDerivative) {
    // P0 = P1 = P2: C' = C'' = 0 at t = 0, C''' = 6(P3 - P0) leads both ways.
    // C(t) - P0 = t^3 (P3 - P0) exactly; h = 1e-2 keeps the chord well above rounding.
    Rng rng(508);
    const double h = 1e-2;
    for (int trial = 0; trial < 1000; ++trial) {
        const auto cp = randomPointsCoinciding(rng, {0, 0, 0, 3});
        const auto curve = *piecewiseBezier(cp);
        const auto samples = sampleUniform(curve, 5);
        EXPECT_LE(maxAbs(samples[0].tangent - unit(cp[3] - cp[0])), 1e-12);
        EXPECT_GT(glm::dot(samples[0].tangent, chordLeaving(curve.pieces[0], 0.0, h)), 1.0 - 1e-9);
        // At the other end, a triple point arrives along P3 - P0 as well.
        auto rev = cp;
        std::reverse(rev.begin(), rev.end());
        const auto back = sampleUniform(*piecewiseBezier(rev), 5);
        EXPECT_LE(maxAbs(back.back().tangentIn - unit(rev[3] - rev[0])), 1e-12);
        EXPECT_GT(glm::dot(back.back().tangentIn, chordArriving(piecewiseBezier(rev)->pieces[0], 1.0, h)), 1.0 - 1e-9);
    }
}

TEST(SampleUniform, TripledBSplineEndPointLeavesTowardTheCurve) {
    // The course's pawn: a B-spline with a tripled end point has Bézier
    // points that agree only up to rounding, so its first two derivatives
    // are tiny but not zero; the tangent must still follow the curve.
    // On the window (a, a, a, Q), C(t) - a = (t^3/6)(Q - a) exactly.
    Rng rng(509);
    const double h = 1e-2;
    for (int trial = 0; trial < 1000; ++trial) {
        auto cp = randomPoints(rng, 5);
        cp.insert(cp.begin(), {cp[0], cp[0]});
        cp.push_back(cp.back());
        cp.push_back(cp.back());
        const auto curve = *uniformCubicBSpline(cp);
        const auto samples = sampleUniform(curve, 10);
        for (const CurveSample& s : samples) expectUnitAndFinite(s);
        EXPECT_GT(glm::dot(samples.front().tangent, chordLeaving(curve.pieces.front(), 0.0, h)), 1.0 - 1e-9);
        EXPECT_GT(glm::dot(samples.back().tangentIn, chordArriving(curve.pieces.back(), 1.0, h)), 1.0 - 1e-9);
    }
}

TEST(SampleUniform, TangentsAreTranslationInvariant) {
    // Moving a curve moves its samples and leaves the tangents alone. The
    // tripled end point is the delicate case: its Bézier points agree only
    // up to rounding of the coordinates, which grows with the distance from
    // the origin, while the curve's own size stays the same.
    Rng rng(514);
    for (double offset : {1e3, 1e4, 1e6}) {
        int changed = 0;
        for (int trial = 0; trial < 300; ++trial) {
            auto cp = randomPoints(rng, 4);
            cp.insert(cp.begin(), {cp[0], cp[0]});
            cp.push_back(cp.back());
            cp.push_back(cp.back());
            const auto here = sampleUniform(*uniformCubicBSpline(cp), 8);
            const Vec3 shift = offset * Vec3{1.0, -0.7, 0.3};
            for (Point3& p : cp) p += shift;
            const auto there = sampleUniform(*uniformCubicBSpline(cp), 8);
            bool same = true;
            for (std::size_t i = 0; i < here.size(); ++i) {
                same = same && glm::dot(here[i].tangent, there[i].tangent) > 0.999;
                same = same && glm::dot(here[i].tangentIn, there[i].tangentIn) > 0.999;
            }
            if (!same) ++changed;
        }
        EXPECT_EQ(changed, 0) << "offset " << offset << ": " << changed
                              << " of 300 curves with tripled end points change tangents when translated";
    }
}

TEST(SampleUniform, SinglePointCurveHasFiniteTangents) {
    Rng rng(510);
    for (int trial = 0; trial < 200; ++trial) {
        const Point3 p = rng.point(-100.0, 100.0);
        const std::size_t pieces = static_cast<std::size_t>(rng.integer(1, 4));
        const std::vector<Point3> cp(3 * pieces + 1, p);
        const auto samples = sampleUniform(*piecewiseBezier(cp), static_cast<std::uint32_t>(rng.integer(1, 10)));
        // Bernstein weights sum to 1 (and their derivatives to 0) only up
        // to rounding, so inside a piece the point and derivatives are p and
        // 0 within a few ulps of |p|; the tangents must be finite all the same.
        for (const CurveSample& s : samples) {
            expectUnitAndFinite(s);
            EXPECT_LE(maxAbs(s.position - p), 8.0 * kEps * maxAbs(p));
            EXPECT_LE(maxAbs(s.d1), 64.0 * kEps * maxAbs(p));
            EXPECT_LE(maxAbs(s.d2), 256.0 * kEps * maxAbs(p));
        }
        EXPECT_EQ(samples.front().position, p);
        EXPECT_EQ(samples.back().position, p);
    }
    // A curve that stands still for a whole middle piece borrows a tangent.
    std::vector<Point3> cp = {Point3{0, 0, 0}, Point3{1, 0, 0}, Point3{2, 0, 0}, Point3{3, 0, 0}, Point3{3, 0, 0},
                              Point3{3, 0, 0}, Point3{3, 0, 0}, Point3{3, 1, 0}, Point3{3, 2, 0}, Point3{3, 3, 0}};
    for (const CurveSample& s : sampleUniform(*piecewiseBezier(cp), 6)) expectUnitAndFinite(s);
}

TEST(TravelDirection, PicksTheFirstNonVanishingDerivative) {
    const Vec3 zero{0.0}, a{3, 0, 4}, b{0, -2, 0}, c{0, 0, 5};
    EXPECT_EQ(*travelDirection(a, b, c, false, 1e-12), (Vec3{0.6, 0, 0.8}));
    EXPECT_EQ(*travelDirection(a, b, c, true, 1e-12), (Vec3{0.6, 0, 0.8}));
    EXPECT_EQ(*travelDirection(zero, b, c, false, 1e-12), (Vec3{0, -1, 0}));
    EXPECT_EQ(*travelDirection(zero, b, c, true, 1e-12), (Vec3{0, 1, 0}));
    EXPECT_EQ(*travelDirection(zero, zero, c, false, 1e-12), (Vec3{0, 0, 1}));
    EXPECT_EQ(*travelDirection(zero, zero, c, true, 1e-12), (Vec3{0, 0, 1}));
    EXPECT_FALSE(travelDirection(zero, zero, zero, false, 0.0));
    // "Vanishes" means an infinity norm at most `zero`.
    EXPECT_EQ(*travelDirection(Vec3{1e-3, 0, 0}, b, c, false, 1e-3), (Vec3{0, -1, 0}));
    EXPECT_EQ(*travelDirection(Vec3{2e-3, 0, 0}, b, c, false, 1e-3), (Vec3{1, 0, 0}));
}

TEST(SampleCircle, ClosesExactlyAndLiesOnTheCircle) {
    Rng rng(511);
    for (int trial = 0; trial < 1000; ++trial) {
        const std::uint32_t steps = static_cast<std::uint32_t>(trial < 20 ? trial + 1 : rng.integer(1, 2000));
        const Circle circle{{rng.uniform(-5, 5), rng.uniform(-5, 5)}, trial % 7 == 0 ? 0.0 : rng.uniform(-3.0, 3.0)};
        const auto s = sampleCircle(circle, steps);
        ASSERT_EQ(s.size(), steps + 1u);
        EXPECT_EQ(s.front().position, s.back().position);
        EXPECT_EQ(s.front().tangent, s.back().tangent);
        EXPECT_EQ(s.front().tangentIn, s.back().tangentIn);
        EXPECT_EQ(s.front().d1, s.back().d1);
        EXPECT_EQ(s.front().d2, s.back().d2);
        EXPECT_EQ(s.front().u, 0.0);
        EXPECT_NEAR(s.back().u, 2.0 * M_PI, 4.0 * kEps);
        const Point3 c{circle.center.x, circle.center.y, 0.0};
        const double r = circle.radius;
        for (std::size_t i = 0; i < s.size(); ++i) {
            const double theta = 2.0 * M_PI * static_cast<double>(i) / steps;
            EXPECT_NEAR(s[i].u, theta, 8.0 * kEps);
            EXPECT_EQ(s[i].position.z, 0.0);
            const Point3 expected = c + r * Vec3{std::cos(theta), std::sin(theta), 0.0};
            EXPECT_LE(maxAbs(s[i].position - expected), 4e-14);
            EXPECT_NEAR(glm::length(s[i].position - c), std::abs(r), 1e-14);
            // d1 = dC/dθ, d2 = d²C/dθ², tangent along the direction of travel.
            EXPECT_LE(maxAbs(s[i].d1 - r * Vec3{-std::sin(theta), std::cos(theta), 0.0}), 4e-14);
            EXPECT_LE(maxAbs(s[i].d2 + r * Vec3{std::cos(theta), std::sin(theta), 0.0}), 4e-14);
            const Vec3 travel = (r < 0.0 ? -1.0 : 1.0) * Vec3{-std::sin(theta), std::cos(theta), 0.0};
            EXPECT_LE(maxAbs(s[i].tangent - travel), 4e-15);
            EXPECT_EQ(s[i].tangent, s[i].tangentIn);
            if (r != 0.0) {
                EXPECT_LE(maxAbs(s[i].tangent - unit(s[i].d1)), 2e-15);
            }
            if (r != 0.0 && i + 1 < s.size() && steps >= 3) {
                EXPECT_GT(glm::dot(s[i].tangent, s[i + 1].position - s[i].position), 0.0);
            }
        }
        // Multiples of 90° are exact (math/turn.h).
        if (steps % 4 == 0) {
            EXPECT_EQ(s[steps / 4].position, (Point3{c.x, c.y + r, 0.0}));
            EXPECT_EQ(s[steps / 2].position, (Point3{c.x - r, c.y, 0.0}));
            EXPECT_EQ(s[3 * steps / 4].position, (Point3{c.x, c.y - r, 0.0}));
        }
    }
}

TEST(SampleCircle, NegativeRadiusStartsHalfATurnLaterCounterClockwise) {
    Rng rng(512);
    for (int trial = 0; trial < 300; ++trial) {
        const std::uint32_t steps = static_cast<std::uint32_t>(rng.integer(3, 200));
        const double r = rng.uniform(0.1, 3.0);
        const Circle pos{{0.5, -0.25}, r}, neg{{0.5, -0.25}, -r};
        const auto a = sampleCircle(pos, steps), b = sampleCircle(neg, steps);
        for (std::size_t i = 0; i + 1 < b.size(); ++i) {
            const Vec3 p = b[i].position - Vec3{0.5, -0.25, 0.0};
            const Vec3 q = b[i + 1].position - Vec3{0.5, -0.25, 0.0};
            EXPECT_GT(glm::cross(p, q).z, 0.0);  // counter-clockwise seen from +z
            // Sample i of the negative circle is the positive one's point at θ + π,
            // and it travels the same way.
            const double theta = 2.0 * M_PI * static_cast<double>(i) / steps + M_PI;
            EXPECT_LE(maxAbs(b[i].position - (Vec3{0.5, -0.25, 0} + r * Vec3{std::cos(theta), std::sin(theta), 0})),
                      4e-14);
            EXPECT_LE(maxAbs(b[i].tangent - Vec3{-std::sin(theta), std::cos(theta), 0}), 4e-14);
        }
        if (steps % 2 == 0) {
            EXPECT_EQ(b[0].position, a[steps / 2].position);
        }
    }
}

TEST(SampleCircle, ZeroRadiusKeepsTheCircleFrame) {
    // A radius-0 circle (the course's probe) is a point whose tangents still
    // turn with the angle: T = (-sin θ, cos θ, 0), exactly at multiples of 90°.
    const auto s = sampleCircle(Circle{{2.0, -1.0}, 0.0}, 4);
    ASSERT_EQ(s.size(), 5u);
    const Vec3 expected[5] = {{0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {1, 0, 0}, {0, 1, 0}};
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(s[i].position, (Point3{2.0, -1.0, 0.0}));
        EXPECT_EQ(s[i].tangent, expected[i]) << "sample " << i;
        EXPECT_EQ(s[i].tangentIn, expected[i]) << "sample " << i;
        EXPECT_EQ(maxAbs(s[i].d1), 0.0);
        EXPECT_EQ(maxAbs(s[i].d2), 0.0);
    }
    Rng rng(513);
    for (int trial = 0; trial < 200; ++trial) {
        const std::uint32_t steps = static_cast<std::uint32_t>(rng.integer(1, 500));
        for (const CurveSample& c : sampleCircle(Circle{{0.0, 0.0}, 0.0}, steps)) {
            expectUnitAndFinite(c);
            EXPECT_EQ(c.tangent.z, 0.0);
        }
    }
}

}  // namespace
}  // namespace swept::test
