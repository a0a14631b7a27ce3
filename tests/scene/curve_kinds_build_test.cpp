// Building swept's curve kinds from parsed models: sample counts, chains
// against independent evaluations (B-spline, NURBS, Bernstein, Hermite and
// interpolation conditions), sampling within a tolerance, the memory budget,
// and the surfaces made from them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "swept/curve/bspline.h"
#include "swept/curve/nurbs.h"
#include "swept/mesh/check.h"
#include "swept/scene/build.h"
#include "swp_test_helpers.h"

namespace swept::test {
namespace {

/// The only object of a one-object model.
SwpObject objectOf(const std::string& text) {
    const SwpModel m = parseOk(text);
    EXPECT_EQ(m.objects.size(), 1u) << text;
    return m.objects.empty() ? SwpObject{} : m.objects.front();
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

/// A curve of every kind and knot/param option, with its piece count worked
/// out by hand from the format's rules.
struct KindCase {
    std::string text;
    std::size_t pieces;
};

const std::vector<KindCase>& kindCases() {
    static const std::vector<KindCase> cases = {
        {"bezier2 a 5 2 5 [0 0] [1 1] [2 0] [3 -1] [4 0]", 2},
        {"bezier2 a 3 1 4 [0 0] [1 1] [2 0] [3 3]", 3},
        {"bezier3 a 4 4 9 [0 0 0] [1 1 0] [2 0 1] [3 -1 0] [4 0 0] [5 1 1] [6 0 2] [7 2 0] [8 0 0]", 2},
        {"bezier3 a 7 7 8 [0 0 0] [1 1 0] [2 0 1] [3 -1 0] [4 0 0] [5 1 1] [6 0 2] [7 2 0]", 1},
        {"bspline2 a 5 3 6 [0 0] [1 1] [2 0] [3 -1] [4 0] [5 2]", 3},
        {"bspline2 a 5 3 6 [0 0] [1 1] [2 0] [3 -1] [4 0] [5 2] knots=clamped", 3},
        {"bspline3 a 4 2 5 [0 0 0] [1 1 1] [2 0 0] [3 -1 1] [4 0 0] knots=uniform", 3},
        {"bspline2 a 6 3 5 [1 0] [0 1] [-1 0] [0 -1] [0.5 -0.5] knots=closed", 5},
        {"bspline3 a 3 2 5 [0 0 0] [1 1 0] [2 0 1] [3 1 0] [4 0 0] knots=0,0,0,1,2,3,3,3", 3},
        {"bspline3 a 3 2 5 [0 0 0] [1 1 0] [2 0 1] [3 1 0] [4 0 0] knots=0,0,0,1,1,2,2,2", 2},
        {"bspline2 a 3 5 7 [0 0] [1 1] [2 0] [3 1] [4 0] [5 1] [6 0]", 2},
        {"nurbs2 a 8 2 4 [0 0] [1 2] [2 0] [3 1] weights=1,3,0.5,1", 2},
        {"nurbs3 a 4 2 6 [1 0 0] [1 1 0] [0 1 1] [-1 1 0] [-1 0 1] [0 -1 0] knots=closed weights=1,2,1,2,1,0.5", 6},
        {"nurbs2 a 5 2 9 [1 2] [1 3] [0 3] [-1 3] [-1 2] [-1 1] [0 1] [1 1] [1 2] knots=0,0,0,1,1,2,2,3,3,4,4,4 "
         "weights=1,0.7071067811865476,1,0.7071067811865476,1,0.7071067811865476,1,0.7071067811865476,1",
         4},
        {"nurbs3 a 5 3 5 [0 0 0] [1 1 0] [2 0 1] [3 1 0] [4 0 0] knots=uniform weights=1,2,3,2,1", 2},
        {"hermite2 a 6 6 [0 0] [1 0] [1 1] [0 1] [2 0] [1 -1]", 2},
        {"hermite3 a 6 4 [0 0 0] [1 0 1] [1 1 1] [0 1 0]", 1},
        {"catmull2 a 5 4 [0 0] [1 0] [1 1] [0 3]", 3},
        {"catmull2 a 5 4 [0 0] [1 0] [1 1] [0 3] param=uniform", 3},
        {"catmull2 a 5 4 [0 0] [1 0] [1 1] [0 3] param=chordal", 3},
        {"catmull2 a 5 4 [0 0] [1 0] [1 1] [0 3] param=centripetal closed=yes", 4},
        {"catmull3 a 5 5 [0 0 0] [1 0 1] [1 1 0] [0 3 1] [2 2 2] param=chordal closed=yes", 5},
        {"catmull3 a 5 2 [0 0 0] [1 0 1]", 1},
        {"interp2 a 4 5 [0 0] [1 1] [2 0] [3 2] [4 0]", 4},
        {"interp2 a 4 4 [1 0] [0 1] [-1 0] [0 -1] closed=yes", 4},
        {"interp3 a 4 3 [0 0 0] [1 1 1] [2 0 3]", 2},
        {"interp3 a 4 3 [0 0 0] [1 1 1] [2 0 3] closed=yes", 3},
    };
    return cases;
}

TEST(CurveKindsBuild, EveryKindSamplesPiecesTimesStepsPlusOne) {
    for (const KindCase& k : kindCases()) {
        SCOPED_TRACE(k.text);
        const SwpObject o = objectOf(k.text);
        const BezierChain chain = chainOfObject(o);
        EXPECT_EQ(chain.pieceCount(), k.pieces);
        const std::vector<CurveSample> samples = sampleObject(o);
        ASSERT_EQ(samples.size(), k.pieces * o.steps + 1);
        EXPECT_EQ(sampleCountOf(o), samples.size());
        for (std::size_t i = 0; i < samples.size(); ++i) {
            const CurveSample& s = samples[i];
            ASSERT_TRUE(finite(s.position) && finite(s.d1) && finite(s.d2)) << i;
            EXPECT_NEAR(glm::length(s.tangent), 1.0, 1e-12) << i;
            EXPECT_NEAR(glm::length(s.tangentIn), 1.0, 1e-12) << i;
            // The samples lie on the chain, at their parameter.
            EXPECT_LE(maxAbs(s.position - evalAt(chain, s.u)), 1e-12) << i;
            if (i > 0) {
                EXPECT_LT(samples[i - 1].u, s.u) << i;
            }
            if (isPlanarCurve(o.kind)) {
                EXPECT_EQ(s.position.z, 0.0);
            }
        }
        EXPECT_EQ(samples.front().u, chain.domain().lo);
        EXPECT_EQ(samples.back().u, chain.domain().hi);
    }
}

/// u values spread over the domain, breaks included.
std::vector<double> parameters(const BezierChain& chain) {
    std::vector<double> us;
    for (std::size_t k = 0; k < chain.pieceCount(); ++k)
        for (int i = 0; i < 16; ++i)
            us.push_back(chain.breaks[k] + (chain.breaks[k + 1] - chain.breaks[k]) * (i + 0.37 * (i % 2)) / 16.0);
    us.push_back(chain.breaks.back());
    return us;
}

TEST(CurveKindsBuild, ClampedBSplineAgreesWithDeBoorOnUnitSpans) {
    // Clamped knots are spaced one unit apart: 0 (p+1 times), 1, ..., n-p (p+1 times).
    for (const char* text : {"bspline2 a 5 3 6 [0 0] [1 1] [2 0] [3 -1] [4 0] [5 2]",
                             "bspline3 a 5 5 9 [0 0 0] [2 0 1] [2 2 0] [0 2 1] [0 0 2] [2 0 3] [2 2 2] [0 2 3] [1 1 1]",
                             "bspline3 a 5 1 3 [0 0 0] [1 2 3] [4 4 4]"}) {
        SCOPED_TRACE(text);
        const SwpObject o = objectOf(text);
        const int p = static_cast<int>(o.degree);
        const int n = static_cast<int>(o.points.size());
        BSpline reference;
        reference.degree = p;
        reference.points = o.points;
        for (int i = 0; i <= p; ++i) reference.knots.push_back(0.0);
        for (int i = 1; i < n - p; ++i) reference.knots.push_back(i);
        for (int i = 0; i <= p; ++i) reference.knots.push_back(n - p);
        ASSERT_EQ(validate(reference), BSplineError::None);
        const BezierChain chain = chainOfObject(o);
        EXPECT_EQ(chain.domain().lo, 0.0);
        EXPECT_EQ(chain.domain().hi, double(n - p));
        for (double u : parameters(chain)) EXPECT_LE(maxAbs(evalAt(chain, u) - evalDeBoor(reference, u)), 1e-12) << u;
        EXPECT_EQ(evalAt(chain, 0.0), o.points.front());
        EXPECT_LE(maxAbs(evalAt(chain, n - p) - o.points.back()), 1e-14);
    }
}

TEST(CurveKindsBuild, UniformAndListedKnotsAgreeWithDeBoor) {
    struct Case {
        const char* text;
        std::vector<double> knots;
    };
    const std::vector<Case> cases = {
        {"bspline3 a 4 2 5 [0 0 0] [1 1 1] [2 0 0] [3 -1 1] [4 0 0] knots=uniform", {0, 1, 2, 3, 4, 5, 6, 7}},
        {"bspline2 a 4 3 6 [0 0] [1 1] [2 0] [3 -1] [4 0] [5 2] knots=uniform", {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}},
        {"bspline3 a 3 2 5 [0 0 0] [1 1 0] [2 0 1] [3 1 0] [4 0 0] knots=0,0,0,0.5,2,3,3,3",
         {0, 0, 0, 0.5, 2, 3, 3, 3}},
        {"bspline2 a 3 3 6 [0 0] [1 1] [2 0] [3 1] [4 0] [5 1] knots=-1,0,1,1,1,3,4,6,7,8",
         {-1, 0, 1, 1, 1, 3, 4, 6, 7, 8}},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.text);
        const SwpObject o = objectOf(c.text);
        const BSpline reference{static_cast<int>(o.degree), c.knots, o.points};
        ASSERT_EQ(validate(reference), BSplineError::None);
        const BezierChain chain = chainOfObject(o);
        EXPECT_EQ(chain.domain().lo, reference.domain().lo);
        EXPECT_EQ(chain.domain().hi, reference.domain().hi);
        for (double u : parameters(chain)) EXPECT_LE(maxAbs(evalAt(chain, u) - evalDeBoor(reference, u)), 1e-12) << u;
    }
}

TEST(CurveKindsBuild, NurbsAgreesWithTheRationalBSpline) {
    struct Case {
        const char* text;
        std::vector<double> knots;
    };
    const std::vector<Case> cases = {
        {"nurbs2 a 8 2 4 [0 0] [1 2] [2 0] [3 1] knots=0,0,0,1,2,2,2 weights=1,3,0.5,1", {0, 0, 0, 1, 2, 2, 2}},
        {"nurbs2 a 8 2 4 [0 0] [1 2] [2 0] [3 1] weights=1,3,0.5,1", {0, 0, 0, 1, 2, 2, 2}},  // clamped, unit spans
        {"nurbs3 a 5 3 5 [0 0 0] [1 1 0] [2 0 1] [3 1 0] [4 0 0] knots=uniform weights=1,2,3,2,1",
         {0, 1, 2, 3, 4, 5, 6, 7, 8}},
        {"nurbs3 a 5 4 6 [0 0 0] [1 1 0] [2 0 1] [3 1 0] [4 0 0] [5 5 5] knots=0,0,0,0,0,0.3,1,1,1,1,1 "
         "weights=0.5,1,4,1,2,1",
         {0, 0, 0, 0, 0, 0.3, 1, 1, 1, 1, 1}},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.text);
        const SwpObject o = objectOf(c.text);
        const Nurbs reference{static_cast<int>(o.degree), c.knots, o.points, o.weights};
        ASSERT_EQ(validate(reference), NurbsError{});
        const BezierChain chain = chainOfObject(o);
        EXPECT_TRUE(chain.rational());
        EXPECT_EQ(chain.domain().lo, reference.domain().lo);
        EXPECT_EQ(chain.domain().hi, reference.domain().hi);
        for (double u : parameters(chain)) EXPECT_LE(maxAbs(evalAt(chain, u) - evalAt(reference, u)), 1e-12) << u;
    }
}

TEST(CurveKindsBuild, ClosedKnotsMakeASmoothLoop) {
    for (const char* text : {"bspline2 a 6 3 5 [1 0] [0 1] [-1 0] [0 -1] [0.5 -0.5] knots=closed",
                             "bspline3 a 6 4 6 [1 0 0] [0 1 1] [-1 0 0] [0 -1 1] [2 2 2] [0 0 3] knots=closed",
                             "nurbs3 a 4 2 6 [1 0 0] [1 1 0] [0 1 1] [-1 1 0] [-1 0 1] [0 -1 0] knots=closed "
                             "weights=1,2,1,2,1,0.5"}) {
        SCOPED_TRACE(text);
        const SwpObject o = objectOf(text);
        const BezierChain chain = chainOfObject(o);
        const double lo = chain.domain().lo, hi = chain.domain().hi;
        // C^(p-1) where the loop closes: position and first derivative
        // (p >= 2), second derivative (p >= 3).
        EXPECT_LE(maxAbs(evalAt(chain, lo) - evalAt(chain, hi)), 1e-12);
        EXPECT_LE(maxAbs(derivativeAt(chain, lo) - derivativeAt(chain, hi)), 1e-10);
        if (o.degree >= 3) {
            EXPECT_LE(maxAbs(secondDerivativeAt(chain, lo) - secondDerivativeAt(chain, hi)), 1e-9);
        }
    }
}

/// The Bernstein form of degree p on the points p j .. p j + p.
Point3 bernstein(const std::vector<Point3>& cp, std::size_t first, int p, double t) {
    Point3 sum{0.0};
    for (int i = 0; i <= p; ++i) {
        double binom = 1.0;
        for (int j = 1; j <= i; ++j) binom = binom * (p - i + j) / j;
        sum += binom * std::pow(t, i) * std::pow(1.0 - t, p - i) * cp[first + static_cast<std::size_t>(i)];
    }
    return sum;
}

TEST(CurveKindsBuild, BezierOfAnyDegreeAgreesWithTheBernsteinForm) {
    for (const char* text : {"bezier2 a 5 2 5 [0 0] [1 1] [2 0] [3 -1] [4 0]",
                             "bezier3 a 4 4 9 [0 0 0] [1 1 0] [2 0 1] [3 -1 0] [4 0 0] [5 1 1] [6 0 2] [7 2 0] [8 0 0]",
                             "bezier3 a 7 7 8 [0 0 0] [1 1 0] [2 0 1] [3 -1 0] [4 0 0] [5 1 1] [6 0 2] [7 2 0]",
                             "bezier2 a 3 1 4 [0 0] [1 1] [2 0] [3 3]"}) {
        SCOPED_TRACE(text);
        const SwpObject o = objectOf(text);
        const int p = static_cast<int>(o.degree);
        const BezierChain chain = chainOfObject(o);
        const std::size_t pieces = (o.points.size() - 1) / static_cast<std::size_t>(p);
        ASSERT_EQ(chain.pieceCount(), pieces);
        for (std::size_t j = 0; j < pieces; ++j) {
            EXPECT_EQ(chain.breaks[j], double(j));
            for (double t : {0.0, 0.2, 0.5, 0.77, 1.0}) {
                const Point3 expected = bernstein(o.points, static_cast<std::size_t>(p) * j, p, t);
                EXPECT_LE(maxAbs(pieceJet(chain, j, t).position - expected), 1e-13) << j << " " << t;
            }
        }
    }
}

TEST(CurveKindsBuild, HermitePiecesInterpolateTheirPointsAndTangents) {
    for (const char* text : {"hermite2 a 6 6 [0 0] [1 0] [1 1] [0 1] [2 0] [1 -1]",
                             "hermite3 a 6 8 [0 0 0] [1 0 1] [1 1 1] [0 1 0] [2 0 1] [-3 0 0] [2 2 2] [0 0 5]"}) {
        SCOPED_TRACE(text);
        const SwpObject o = objectOf(text);
        const BezierChain chain = chainOfObject(o);
        const std::size_t n = o.points.size() / 2;
        ASSERT_EQ(chain.pieceCount(), n - 1);
        for (std::size_t j = 0; j + 1 < n; ++j)
            for (const auto& [k, t] : {std::pair<std::size_t, double>{j, 0.0}, {j, 1.0}}) {
                const std::size_t point = j + (t == 1.0 ? 1 : 0);
                const Jet3 jet = pieceJet(chain, k, t);
                EXPECT_LE(maxAbs(jet.position - o.points[2 * point]), 1e-14) << j << " " << t;
                EXPECT_LE(maxAbs(jet.d1 - o.points[2 * point + 1]), 1e-13) << j << " " << t;
            }
    }
}

TEST(CurveKindsBuild, InterpolatingSplinesPassThroughEveryPoint) {
    for (const char* text :
         {"catmull2 a 5 4 [0 0] [1 0] [1 1] [0 3]", "catmull2 a 5 4 [0 0] [1 0] [1 1] [0 3] param=uniform",
          "catmull2 a 5 4 [0 0] [1 0] [1 1] [0 3] param=chordal", "catmull2 a 5 4 [0 0] [1 0] [1 1] [0 3] closed=yes",
          "catmull3 a 5 5 [0 0 0] [1 0 1] [1 1 0] [0 3 1] [2 2 2] param=chordal closed=yes",
          "catmull3 a 5 5 [0 0 0] [1 0 1] [1 1 0] [0 3 1] [2 2 2] param=uniform closed=yes",
          "interp2 a 4 5 [0 0] [1 1] [2 0] [3 2] [4 0]", "interp2 a 4 4 [1 0] [0 1] [-1 0] [0 -1] closed=yes",
          "interp3 a 4 4 [0 0 0] [1 1 1] [2 0 3] [5 5 5]", "interp3 a 4 3 [0 0 0] [1 1 1] [2 0 3] closed=yes"}) {
        SCOPED_TRACE(text);
        const SwpObject o = objectOf(text);
        const BezierChain chain = chainOfObject(o);
        const std::size_t n = o.points.size();
        ASSERT_EQ(chain.pieceCount(), o.closed ? n : n - 1);
        for (std::size_t j = 0; j < chain.breaks.size(); ++j)
            EXPECT_LE(maxAbs(evalAt(chain, chain.breaks[j]) - o.points[j % n]), 1e-13) << j;
        if (o.closed) {
            EXPECT_LE(maxAbs(evalAt(chain, chain.domain().hi) - evalAt(chain, chain.domain().lo)), 1e-13);
            // And smoothly: the tangent directions agree where the loop closes.
            const Vec3 a = glm::normalize(derivativeAt(chain, chain.domain().lo));
            const Vec3 b = glm::normalize(derivativeAt(chain, chain.domain().hi));
            EXPECT_LE(maxAbs(a - b), 1e-12);
        }
    }
}

TEST(CurveKindsBuild, CircIsAnExactCircle) {
    for (const char* text : {"circ c 8 1", "circ c 8 2.5 center=1,-2", "circ c 8 1e3 center=-5,5"}) {
        SCOPED_TRACE(text);
        const SwpObject o = objectOf(text);
        const BezierChain chain = chainOfObject(o);
        EXPECT_EQ(chain.pieceCount(), 4u);
        EXPECT_TRUE(chain.rational());
        const Point3 center{o.center, 0.0};
        for (std::size_t k = 0; k < 4; ++k)
            for (int i = 0; i <= 200; ++i) {
                const Point3 p = pieceJet(chain, k, i / 200.0).position;
                EXPECT_LT(std::abs(glm::length(p - center) - o.radius), 1e-14 * std::max(1.0, o.radius))
                    << k << " " << i;
                EXPECT_EQ(p.z, 0.0);
            }
        EXPECT_EQ(evalAt(chain, chain.domain().lo), (center + Point3{o.radius, 0, 0}));
        // It runs counter-clockwise, as sampleCircle does.
        const std::vector<CurveSample> s = sampleObject(o);
        EXPECT_LE(maxAbs(s[2].position - (center + Point3{0, o.radius, 0})), 1e-12 * o.radius);
    }
}

// ---------------------------------------------------------------------------
// Sampling within a tolerance.

double distanceToSegment(const Point3& p, const Point3& a, const Point3& b) {
    const Vec3 e = b - a;
    const double ee = glm::dot(e, e);
    const double s = ee > 0.0 ? std::clamp(glm::dot(p - a, e) / ee, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + s * e));
}

/// Distance from p to the chain on [u0, u1]: a grid, then golden-section
/// search beside the nearest grid point (an upper bound of the distance to
/// the curve).
double distanceToArc(const BezierChain& chain, double u0, double u1, const Point3& p) {
    return test::minimumOnGrid([&](double u) { return glm::length(evalAt(chain, u) - p); }, u0, u1, 16, 45);
}

/// The largest distance between the samples' polyline and the chain, both
/// ways: dense curve points against the segments around their parameter,
/// and points along each segment against the arc between its end samples.
double polylineDeviation(const BezierChain& chain, const std::vector<CurveSample>& samples) {
    double worst = 0.0;
    for (std::size_t k = 0; k < chain.pieceCount(); ++k)
        for (int i = 0; i <= 400; ++i) {
            const double u = chain.breaks[k] + (chain.breaks[k + 1] - chain.breaks[k]) * i / 400.0;
            const Point3 p = evalAt(chain, u);
            const auto at = std::upper_bound(samples.begin(), samples.end(), u,
                                             [](double x, const CurveSample& s) { return x < s.u; });
            const auto s = static_cast<std::size_t>(std::max<std::ptrdiff_t>(at - samples.begin() - 1, 0));
            double d = INFINITY;
            for (std::size_t j = s < 2 ? 0 : s - 2; j <= s + 2 && j + 1 < samples.size(); ++j)
                d = std::min(d, distanceToSegment(p, samples[j].position, samples[j + 1].position));
            worst = std::max(worst, d);
        }
    for (std::size_t s = 0; s + 1 < samples.size(); ++s)
        for (double f : {0.0, 0.25, 0.5, 0.75}) {
            const Point3 x = samples[s].position + f * (samples[s + 1].position - samples[s].position);
            worst = std::max(worst, distanceToArc(chain, samples[s].u, samples[s + 1].u, x));
        }
    return worst;
}

/// Whether every uniform step u = breaks[k] + (s / steps) h is a sample.
bool keepsSteps(const BezierChain& chain, const std::vector<CurveSample>& samples, std::uint32_t steps) {
    for (std::size_t k = 0; k < chain.pieceCount(); ++k)
        for (std::uint32_t s = 0; s < steps; ++s) {
            const double u = chain.breaks[k] + (chain.breaks[k + 1] - chain.breaks[k]) * s / steps;
            const bool found = std::any_of(samples.begin(), samples.end(), [&](const CurveSample& c) {
                return std::abs(c.u - u) <= 1e-12 * (1.0 + std::abs(u));
            });
            if (!found) return false;
        }
    return true;
}

TEST(CurveKindsBuild, ToleranceBoundsTheDistanceAndKeepsSteps) {
    for (const KindCase& k : kindCases()) {
        for (double tol : {1e-2, 1e-4}) {
            const std::string text = k.text + " tolerance=" + std::to_string(tol);
            SCOPED_TRACE(text);
            const SwpObject o = objectOf(text);
            ASSERT_TRUE(o.tolerance.has_value());
            EXPECT_EQ(toleranceFor(o, {}), o.tolerance);
            const BezierChain chain = chainOfObject(o);
            const std::vector<CurveSample> samples = sampleObject(o);
            ASSERT_GE(samples.size(), k.pieces * o.steps + 1);
            EXPECT_LE(samples.size(), sampleCountOf(o));  // the count is an upper bound
            EXPECT_TRUE(keepsSteps(chain, samples, o.steps));
            for (std::size_t i = 1; i < samples.size(); ++i) ASSERT_LT(samples[i - 1].u, samples[i].u) << i;
            EXPECT_LE(polylineDeviation(chain, samples), tol * (1 + 1e-9) + 1e-13);
            for (const CurveSample& s : samples) {
                EXPECT_NEAR(glm::length(s.tangent), 1.0, 1e-12);
                EXPECT_LE(maxAbs(s.position - evalAt(chain, s.u)), 1e-12);
            }
        }
    }
}

TEST(CurveKindsBuild, BuildOptionsToleranceOverridesTheModel) {
    const SwpObject loose = objectOf("bspline2 a 2 3 6 [0 0] [1 3] [2 0] [3 -3] [4 0] [5 2] tolerance=0.1");
    const SwpObject none = objectOf("bspline2 a 2 3 6 [0 0] [1 3] [2 0] [3 -3] [4 0] [5 2]");
    BuildOptions options;
    options.tolerance = 1e-5;
    EXPECT_EQ(toleranceFor(loose, options), 1e-5);
    EXPECT_EQ(toleranceFor(none, options), 1e-5);
    EXPECT_FALSE(toleranceFor(none, {}).has_value());
    const BezierChain chain = chainOfObject(loose);
    const std::vector<CurveSample> a = sampleObject(loose), b = sampleObject(loose, options),
                                   c = sampleObject(none, options), d = sampleObject(none);
    EXPECT_EQ(d.size(), 3u * 2u + 1u);  // STEPS without a tolerance
    EXPECT_GT(b.size(), a.size());
    EXPECT_EQ(b.size(), c.size());  // the override replaces the model's value entirely
    EXPECT_GT(polylineDeviation(chain, a), 1e-5);
    EXPECT_LE(polylineDeviation(chain, a), 0.1 * (1 + 1e-9));
    EXPECT_LE(polylineDeviation(chain, b), 1e-5 * (1 + 1e-9));
    EXPECT_LE(polylineDeviation(chain, c), 1e-5 * (1 + 1e-9));
    EXPECT_TRUE(keepsSteps(chain, b, 2));
    EXPECT_LE(b.size(), sampleCountOf(loose, options));
}

TEST(CurveKindsBuild, CircWithAToleranceTakesTheFewestEqualSteps) {
    const SwpObject o = objectOf("circ c 4 2 center=1,1 tolerance=1e-3");
    const std::vector<CurveSample> s = sampleObject(o);
    // n equal steps stray 2 (1 - cos(π/n)): 1e-3 needs n = 100.
    ASSERT_EQ(s.size(), 101u);
    EXPECT_EQ(sampleCountOf(o), 101u);
    for (const CurveSample& x : s) EXPECT_NEAR(glm::length(x.position - Point3{1, 1, 0}), 2.0, 1e-12);
    // A coarse tolerance keeps STEPS.
    EXPECT_EQ(sampleObject(objectOf("circ c 40 2 tolerance=0.5")).size(), 41u);
}

TEST(CurveKindsBuild, MemoryBudgetRejectsAnAbsurdlySmallTolerance) {
    const std::string text =
        "bezier3 fine 1 3 4 [0 0 0] [1e4 2e4 0] [2e4 -2e4 0] [3e4 0 0] tolerance=1e-15\n"
        "bezier2 plain 4 3 4 [0 0] [1 1] [2 -1] [3 0]\n"
        "circ   ring 4 1 tolerance=1e-15\n";
    const SwpModel m = parseOk(text);
    ASSERT_EQ(m.objects.size(), 3u);
    const std::vector<Diagnostic> d = checkMemoryBudget(m, "big.swp", BuildOptions{});
    ASSERT_EQ(d.size(), 2u) << describe(d);
    EXPECT_EQ(d[0].severity, Diagnostic::Severity::Error);
    EXPECT_EQ(d[0].file, "big.swp");
    EXPECT_EQ(d[0].loc.line, 1);
    EXPECT_EQ(d[0].loc.column, 9);  // at the name
    EXPECT_NE(d[0].message.find("'fine'"), std::string::npos) << d[0].message;
    EXPECT_EQ(d[1].loc.line, 3);
    EXPECT_EQ(d[1].loc.column, 8);
    EXPECT_NE(d[1].message.find("'ring'"), std::string::npos) << d[1].message;

    // The command line's tolerance can do the same to a model without one;
    // a sensible one passes.
    const SwpModel plain = parseOk("bezier2 plain 4 3 4 [0 0] [1e4 1e4] [2e4 -1e4] [3e4 0]\nsrev s 64 plain\n");
    BuildOptions options;
    options.tolerance = 1e-15;
    const std::vector<Diagnostic> e = checkMemoryBudget(plain, "p.swp", options);
    ASSERT_FALSE(e.empty());
    EXPECT_EQ(e[0].loc.line, 1);
    EXPECT_EQ(e[0].loc.column, 9);
    options.tolerance = 1.0;
    EXPECT_TRUE(checkMemoryBudget(plain, "p.swp", options).empty());
    EXPECT_TRUE(checkMemoryBudget(plain, "p.swp", {}).empty());
}

// When no count of steps can reach the tolerance the estimate saturates;
// it once wrapped around to a few bytes, so the budget passed and sampling
// then ran out of memory.
TEST(CurveKindsBuild, MemoryBudgetRejectsACircleNoStepCountCanFlatten) {
    const SwpModel m = parseOk("circ ring 4 1e4 tolerance=1e-15\n");
    ASSERT_EQ(m.objects.size(), 1u);
    EXPECT_GT(estimatedBytes(m, 0), std::uint64_t(1) << 40);
    const std::vector<Diagnostic> d = checkMemoryBudget(m, "c.swp", BuildOptions{});
    ASSERT_EQ(d.size(), 1u) << describe(d);
    EXPECT_EQ(d[0].loc.column, 6);
}

// For a tolerance far below rounding the segment bound saturates, and the
// sample count must stay saturated too (adding the end sample once wrapped
// it to 0).
TEST(CurveKindsBuild, SampleCountWithAToleranceIsNeverBelowTheStepCount) {
    for (const char* tol : {"1e-3", "1e-12", "1e-30"}) {
        const SwpObject o = objectOf(std::string("bezier2 q 4 2 3 [0 0] [1 1] [2 0] tolerance=") + tol);
        EXPECT_GE(sampleCountOf(o), 5u) << tol;
    }
    // Below what a model may say (docs/swp-format.md), through the library.
    BuildOptions options;
    options.tolerance = 1e-300;
    EXPECT_GE(sampleCountOf(objectOf("bezier2 q 4 2 3 [0 0] [1 1] [2 0]"), options), 5u);
}

// ---------------------------------------------------------------------------
// Surfaces from the new kinds.

void expectGoodSurfaces(const SwpModel& model, const std::vector<std::pair<std::string, bool>>& expected) {
    std::size_t surfaces = 0;
    for (std::size_t i = 0; i < model.objects.size(); ++i) {
        const SwpObject& o = model.objects[i];
        if (isCurve(o.kind)) continue;
        SCOPED_TRACE(labelOf(o));
        ASSERT_LT(surfaces, expected.size());
        EXPECT_EQ(o.name, expected[surfaces].first);
        const SurfaceMesh<double> s = buildSurface<double>(model, i, BuildOptions{});
        EXPECT_EQ(s.closed, expected[surfaces].second);
        const MeshCheck check = checkMesh(s.mesh);
        const MeshVerdict verdict = judge(check, s.closed);
        std::string why;
        for (const std::string& f : verdict.failures) why += f + "; ";
        EXPECT_TRUE(verdict.ok) << why;
        EXPECT_GT(check.triangles, 0u);
        EXPECT_EQ(check.misorientedEdges, 0u);
        EXPECT_EQ(check.invertedFaces, 0u);
        if (s.closed) {
            EXPECT_TRUE(check.watertight());
            EXPECT_GT(check.signedVolume, 0.0);
        }
        ++surfaces;
    }
    EXPECT_EQ(surfaces, expected.size());
}

TEST(CurveKindsBuild, ExampleModelBuildsCleanSurfaces) {
    const auto text = readFile(SWEPT_SOURCE_DIR "/examples/curve-kinds.swp");
    ASSERT_TRUE(text.has_value());
    const SwpModel m = parseOk(*text);
    // Whatever the example holds: each surface is clean, and it uses the
    // new kinds (none of the course's curve kinds) for both srev and gcyl.
    std::vector<std::pair<std::string, bool>> expected;
    bool srev = false, gcyl = false;
    for (std::size_t i = 0; i < m.objects.size(); ++i) {
        const SwpObject& o = m.objects[i];
        if (isCurve(o.kind)) continue;
        srev = srev || o.kind == ObjectKind::Srev;
        gcyl = gcyl || o.kind == ObjectKind::Gcyl;
        const SwpObject& profile = m.objects[o.profile.object];
        EXPECT_FALSE(isCourseKind(profile.kind) && profile.kind != ObjectKind::Circ) << labelOf(o);
        expected.push_back({o.name, buildSurface<double>(m, i, {}).closed});
    }
    EXPECT_TRUE(srev);
    EXPECT_TRUE(gcyl);
    expectGoodSurfaces(m, expected);
}

TEST(CurveKindsBuild, ClosedSurfacesFromTheNewKindsAreWatertightAndOutward) {
    const SwpModel m = parseOk(
        // Profiles from the axis to the axis, both ways round, and closed loops.
        "interp2 dome 8 3 [0 -1] [1 0] [0 1]\n"
        "srev ball 24 dome\n"
        "bezier2 down 8 2 5 [0 1] [1 1] [1 0] [1 -1] [0 -1]\n"
        "srev pill 24 down\n"
        "bspline2 loop 6 3 5 [2 0] [3 1] [2 2] [1.5 1] [1.6 0.5] knots=closed\n"
        "srev ringA 32 loop\n"
        "nurbs2 circle 6 2 9 [3 0] [3 1] [2 1] [1 1] [1 0] [1 -1] [2 -1] [3 -1] [3 0] "
        "knots=0,0,0,1,1,2,2,3,3,4,4,4 "
        "weights=1,0.7071067811865476,1,0.7071067811865476,1,0.7071067811865476,1,0.7071067811865476,1\n"
        "srev ringB 32 circle axis=y\n"
        // A closed section along closed 3D loops of three kinds.
        "catmull2 section 6 4 [0.2 0] [0 0.1] [-0.2 0] [0 -0.1] closed=yes\n"
        "interp3 path 12 4 [2 0 0] [0 2 0.5] [-2 0 0] [0 -2 -0.5] closed=yes\n"
        "gcyl tubeA section path\n"
        "bspline3 knot 12 3 5 [2 0 0] [0 2 1] [-2 0 0] [0 -2 -1] [1 -1 0] knots=closed\n"
        "gcyl tubeB section knot\n"
        "catmull3 path2 12 5 [2 0 0] [0 2 0] [-2 0 1] [-1 -2 0] [1 -2 0] closed=yes param=chordal\n"
        "gcyl tubeC section path2\n"
        // Open ones: a Hermite sweep of a NURBS profile, a vase of degree 4.
        "nurbs2 blade 8 2 4 [0 -0.2] [0.3 0] [0 0.2] [-0.1 0.3] weights=1,2,1,1\n"
        "hermite3 arc 10 6 [0 0 0] [3 0 0] [2 1 0.5] [0 3 0] [0 2 1] [-3 0 0]\n"
        "gcyl ribbon blade arc\n"
        "bezier2 vase 10 4 9 [0 0] [1 0] [0.8 0.5] [0.4 1] [0.6 1.5] [0.9 2] [0.5 2.5] [0.6 2.8] [0.7 3]\n"
        "srev vaseS 40 vase\n");
    expectGoodSurfaces(m, {{"ball", true},
                           {"pill", true},
                           {"ringA", true},
                           {"ringB", true},
                           {"tubeA", true},
                           {"tubeB", true},
                           {"tubeC", true},
                           {"ribbon", false},
                           {"vaseS", false}});
}

}  // namespace
}  // namespace swept::test
