// swept's B-splines and NURBS against SISL (SINTEF's spline library), an
// independent implementation used here only as a test oracle: positions and
// first and second derivatives of random curves of degree 1 to 7, polynomial
// and rational, and single knot insertion.
//
// SISL describes a curve by its order k = p + 1, n control points, the
// n + k knots, and its kind: 1 for a polynomial B-spline with idim
// coordinates per vertex, 2 for a rational one whose coefficients are
// homogeneous, (w x, w y, w z, w) per vertex. s1221 evaluates the position
// and derivatives from the right, s1227 from the left, s1017 inserts a knot.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include <sisl.h>

#include "swept/curve/bspline.h"
#include "swept/curve/knot_vector.h"
#include "swept/curve/nurbs.h"
#include "test_support.h"

namespace swept::test {
namespace {

BSpline polynomialPart(const Nurbs& c) { return {c.degree, c.knots, c.points}; }

/// The curve as a SISL curve (kind 1 with 3 coordinates, or kind 2 with
/// homogeneous ones); the arrays are copied (icopy = 1). newCurve drops the
/// leading control points whose basis functions vanish on the whole domain
/// (U[p+1+j] == U[p]) by an overlapping memcpy on its input, which the
/// sanitizers reject; they are dropped here first (the curve on its domain
/// is the same).
SISLCurve* toSisl(const Nurbs& c, bool rational) {
    const std::size_t p = static_cast<std::size_t>(c.degree), count = c.points.size();
    std::size_t skip = 0;
    while (skip < count && c.knots[p + 1 + skip] == c.knots[p]) ++skip;
    std::vector<double> knots(c.knots.begin() + static_cast<std::ptrdiff_t>(skip), c.knots.end()), coef;
    for (std::size_t i = skip; i < count; ++i) {
        const double w = rational ? c.weights[i] : 1.0;
        coef.insert(coef.end(), {w * c.points[i].x, w * c.points[i].y, w * c.points[i].z});
        if (rational) coef.push_back(w);
    }
    return newCurve(static_cast<int>(count - skip), c.degree + 1, knots.data(), coef.data(), rational ? 2 : 1, 3, 1);
}

/// Position, first and second derivative from SISL; from the left (s1227)
/// or the right (s1221).
struct SislDerivatives {
    Vec3 d[3];
    int status = 0;
};
SislDerivatives sislEval(SISLCurve* curve, double u, bool fromLeft) {
    double out[9];
    int left = 0;
    SislDerivatives r;
    if (fromLeft) {
        s1227(curve, 2, u, &left, out, &r.status);
    } else {
        s1221(curve, 2, u, &left, out, &r.status);
    }
    for (int k = 0; k < 3; ++k) r.d[k] = Vec3(out[3 * k], out[3 * k + 1], out[3 * k + 2]);
    return r;
}

/// Compares swept's C, C', C'' with SISL's at the domain ends, every knot of
/// the domain and `samples` random parameters; returns the largest relative
/// difference, each order relative to the largest magnitude of that order on
/// the curve (at least 1).
double compareWithSisl(Rng& rng, const Nurbs& c, bool rational, int samples) {
    SISLCurve* sc = toSisl(c, rational);
    EXPECT_NE(sc, nullptr);
    const Interval d = c.domain();
    std::vector<double> us = domainBreakpoints(c.degree, Span<const double>(c.knots.data(), c.knots.size()));
    for (int i = 0; i < samples; ++i) us.push_back(rng.uniform(d.lo, d.hi));
    const BSpline b = polynomialPart(c);
    std::vector<std::array<Vec3, 3>> ours, theirs;
    double scale[3] = {1.0, 1.0, 1.0};
    for (const double u : us) {
        // swept takes the right-hand span at interior knots and the last
        // span at the end of the domain: SISL from the right, except there.
        const SislDerivatives s = sislEval(sc, u, u == d.hi);
        EXPECT_GE(s.status, 0) << "SISL status at u " << u;
        // Both swept paths: the fixed two-derivative one and the general order.
        const Jet e = rational ? evalWithDerivatives(c, u) : evalWithDerivatives(b, u);
        const std::vector<Vec3> g = rational ? derivativesAt(c, u, 2) : derivativesAt(b, u, 2);
        ours.push_back({e.position, e.d1, e.d2});
        ours.push_back({g[0], g[1], g[2]});
        theirs.push_back({s.d[0], s.d[1], s.d[2]});
        theirs.push_back({s.d[0], s.d[1], s.d[2]});
        for (int k = 0; k < 3; ++k) scale[k] = std::max(scale[k], maxAbs(s.d[k]));
    }
    freeCurve(sc);
    double worst = 0.0;
    for (std::size_t i = 0; i < ours.size(); ++i)
        for (std::size_t k = 0; k < 3; ++k) {
            const double rel = maxAbs(ours[i][k] - theirs[i][k]) / scale[k];
            EXPECT_LE(rel, 1e-12) << "order " << k << " at u " << us[i / 2] << ", degree " << c.degree
                                  << (rational ? ", rational" : ", polynomial");
            worst = std::max(worst, rel);
        }
    return worst;
}

/// compareWithSisl on 1000 random curves drawn from `seed`, polynomial or
/// rational; prints the largest relative difference found.
void agreeOnRandomCurves(std::uint64_t seed, bool rational, const char* what) {
    Rng rng(seed);
    double worst = 0.0;
    int count = 0;
    for (int trial = 0; trial < 1000; ++trial) {
        worst = std::max(worst, compareWithSisl(rng, randomNurbs(rng, rational), rational, 30));
        ++count;
    }
    std::printf("SISL oracle, %s: %d curves, max relative difference %.3g\n", what, count, worst);
}

TEST(SislOracle, PolynomialBSplinesAgree) { agreeOnRandomCurves(701, false, "B-splines"); }

TEST(SislOracle, RationalCurvesAgree) { agreeOnRandomCurves(702, true, "NURBS"); }

TEST(SislOracle, KnotInsertionAgrees) {
    // One new knot (not already a knot) by swept's A5.1 and SISL's s1017:
    // the same knot vector and the same (homogeneous) control points.
    Rng rng(703);
    int compared = 0;
    double worst = 0.0;
    for (int trial = 0; trial < 600; ++trial) {
        const bool rational = trial % 2 == 1;
        const Nurbs c = randomNurbs(rng, rational);
        const Interval d = c.domain();
        const double u = rng.uniform(d.lo, d.hi);
        if (knotMultiplicity(Span<const double>(c.knots.data(), c.knots.size()), u) != 0) continue;
        // SISL drops a control point whose basis function vanishes on the
        // whole domain (U[p+1] == U[p] at the start, U[n] == U[n+1] at the
        // end); swept keeps the representation it was given.
        const std::size_t p = static_cast<std::size_t>(c.degree), n = c.points.size() - 1;
        if (c.knots[p + 1] == c.knots[p] || c.knots[n] == c.knots[n + 1]) continue;
        const auto q = insertKnot(c, u, 1);
        ASSERT_TRUE(q.has_value());
        SISLCurve* sc = toSisl(c, rational);
        SISLCurve* refined = nullptr;
        int status = 0;
        s1017(sc, &refined, u, &status);
        ASSERT_GE(status, 0);
        ASSERT_NE(refined, nullptr);
        ASSERT_EQ(refined->in, static_cast<int>(q->points.size()));
        for (std::size_t i = 0; i < q->knots.size(); ++i) EXPECT_EQ(refined->et[i], q->knots[i]) << "knot " << i;
        const int stride = rational ? 4 : 3;
        const double* coef = rational ? refined->rcoef : refined->ecoef;
        for (std::size_t i = 0; i < q->points.size(); ++i) {
            const double w = rational ? q->weights[i] : 1.0;
            const Vec3 theirs(coef[stride * i], coef[stride * i + 1], coef[stride * i + 2]);
            const double diff = maxAbs(theirs - w * q->points[i]);
            worst = std::max(worst, diff);
            EXPECT_LE(diff, 1e-14 * 8.0) << "point " << i;
            if (rational) {
                EXPECT_NEAR(coef[stride * i + 3], w, 1e-14 * 8.0);
            }
        }
        freeCurve(refined);
        freeCurve(sc);
        ++compared;
    }
    EXPECT_GT(compared, 400);
    std::printf("SISL oracle, knot insertion: %d curves, max difference %.3g\n", compared, worst);
}

}  // namespace
}  // namespace swept::test
