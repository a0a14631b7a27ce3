// swept's B-spline and NURBS surfaces against SISL's tensor-product
// surfaces: positions and partial derivatives of random surfaces of degree
// 1 to 7 in each direction, polynomial and rational, and knot insertion.
//
// SISL describes a surface by its orders k1 = p + 1 and k2 = q + 1, the
// counts n1 and n2 of vertices in its first and second parameter
// directions, the two knot vectors, and its kind: 1 for a polynomial
// surface with idim coordinates per vertex, 2 for a rational one whose
// coefficients are homogeneous, (w x, w y, w z, w). The vertices are stored
// with the first direction running fastest: vertex (i, j) at (j n1 + i).
// swept's u is SISL's first direction. s1425 evaluates the partials D(i, j)
// for i <= ider1, j <= ider2 from the right or the left in each direction
// (eder[(j (ider1 + 1) + i) idim + c]); s1421 evaluates from the right every
// partial of total order <= ider, as (0,0), (1,0), (0,1), (2,0), (1,1),
// (0,2), ..., and the unnormalised normal S_u × S_v; s1025 inserts knots in
// both directions.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include <sisl.h>

#include "swept/curve/knot_vector.h"
#include "swept/surface/nurbs_surface.h"
#include "test_support.h"

namespace swept::test {
namespace {

/// A random surface as the surface tests draw them (the degree and knots of
/// two random B-splines, points in [-1, 1]³, weights log-uniform in [1/4, 4]
/// when rational), drawn again while a first or last span of a direction is
/// empty (U[p] == U[p+1] or U[n-1] == U[n]), which SISL's evaluators refuse.
NurbsSurface randomSislSurface(Rng& rng, bool rational) {
    const auto emptyEnd = [](int p, const std::vector<double>& U) {
        const std::size_t pp = static_cast<std::size_t>(p), n = U.size() - pp - 1;
        return U[pp] == U[pp + 1] || U[n - 1] == U[n];
    };
    for (;;) {
        const BSpline a = randomBSpline(rng), b = randomBSpline(rng);
        if (emptyEnd(a.degree, a.knots) || emptyEnd(b.degree, b.knots)) continue;
        NurbsSurface s{a.degree, b.degree, a.knots, b.knots, {}, {}};
        for (std::size_t k = 0; k < s.countU() * s.countV(); ++k) {
            s.points.push_back(rng.point(-1.0, 1.0));
            if (rational) s.weights.push_back(std::exp(rng.uniform(std::log(0.25), std::log(4.0))));
        }
        return s;
    }
}

/// The surface as a SISL surface (kind 1, or kind 2 with homogeneous
/// coefficients); the arrays are copied (icopy = 1).
SISLSurf* toSisl(const NurbsSurface& s) {
    const std::size_t nu = s.countU(), nv = s.countV();
    std::vector<double> knotsU = s.knotsU, knotsV = s.knotsV, coef;
    for (std::size_t j = 0; j < nv; ++j)
        for (std::size_t i = 0; i < nu; ++i) {
            const std::size_t k = i * nv + j;
            const double w = s.rational() ? s.weights[k] : 1.0;
            coef.insert(coef.end(), {w * s.points[k].x, w * s.points[k].y, w * s.points[k].z});
            if (s.rational()) coef.push_back(w);
        }
    return newSurf(static_cast<int>(nu), static_cast<int>(nv), s.degreeU + 1, s.degreeV + 1, knotsU.data(),
                   knotsV.data(), coef.data(), s.rational() ? 2 : 1, 3, 1);
}

constexpr int kSide = 2;  // partials D(i, j), i, j <= kSide, compared through s1425

/// The parameters compared: the domain's corners and breakpoints mixed with
/// random ones.
std::vector<std::array<double, 2>> parameters(Rng& rng, const NurbsSurface& s, int count) {
    const std::vector<double> bu = domainBreakpoints(s.degreeU, Span<const double>(s.knotsU.data(), s.knotsU.size()));
    const std::vector<double> bv = domainBreakpoints(s.degreeV, Span<const double>(s.knotsV.data(), s.knotsV.size()));
    std::vector<std::array<double, 2>> uv;
    for (int k = 0; k < count; ++k) {
        const auto pick = [&rng](const std::vector<double>& b) {
            return rng.integer(0, 3) == 0 ? b[static_cast<std::size_t>(rng.integer(0, static_cast<int>(b.size()) - 1))]
                                          : rng.uniform(b.front(), b.back());
        };
        uv.push_back({pick(bu), pick(bv)});
    }
    uv.push_back({bu.front(), bv.front()});
    uv.push_back({bu.back(), bv.back()});
    return uv;
}

/// Compares every D(i, j), i, j <= kSide, of swept with SISL's s1425 (from
/// the right, except from the left at the upper end of a domain, where
/// swept takes the last span), and, away from the upper ends, every partial
/// of total order <= 3 with s1421 and its normal with swept's; each order
/// relative to the largest magnitude of that order seen (at least 1).
/// Returns the largest relative difference.
double compareWithSisl(Rng& rng, const NurbsSurface& s, int samples) {
    SISLSurf* ss = toSisl(s);
    EXPECT_NE(ss, nullptr);
    const Interval du = s.domainU(), dv = s.domainV();
    struct Pair {
        int order;
        Vec3 ours, theirs;
        std::array<double, 2> at;
    };
    std::vector<Pair> pairs;
    std::array<double, 2 * kSide + 1> scale{};
    scale.fill(1.0);
    for (const std::array<double, 2>& at : parameters(rng, s, samples)) {
        double par[2] = {at[0], at[1]};
        const SurfacePartials d = partialDerivatives(s, at[0], at[1], 2 * kSide);
        int left1 = 0, left2 = 0, status = 0;
        double eder[(kSide + 1) * (kSide + 1) * 3];
        s1425(ss, kSide, kSide, at[0] == du.hi ? -1 : 1, at[1] == dv.hi ? -1 : 1, par, &left1, &left2, eder, &status);
        EXPECT_GE(status, 0) << "s1425 at " << at[0] << ", " << at[1];
        for (int j = 0; j <= kSide; ++j)
            for (int i = 0; i <= kSide; ++i) {
                const double* e = eder + 3 * (j * (kSide + 1) + i);
                pairs.push_back({i + j, d(i, j), Vec3(e[0], e[1], e[2]), at});
            }
        if (at[0] < du.hi && at[1] < dv.hi) {
            constexpr int kTotal = 3;
            double all[3 * (kTotal + 1) * (kTotal + 2) / 2], normal[3];
            left1 = left2 = 0;
            s1421(ss, kTotal, par, &left1, &left2, all, normal, &status);
            EXPECT_GE(status, 0) << "s1421 at " << at[0] << ", " << at[1];
            std::size_t k = 0;
            for (int order = 0; order <= kTotal; ++order)
                for (int j = 0; j <= order; ++j, ++k)
                    pairs.push_back({order, d(order - j, j), Vec3(all[3 * k], all[3 * k + 1], all[3 * k + 2]), at});
            // SISL's normal is S_u × S_v unnormalised; where it is far from
            // vanishing, its direction is swept's normal.
            const Vec3 theirs(normal[0], normal[1], normal[2]);
            const SurfaceNormal n = normalAt(s, at[0], at[1]);
            if (n.order == 0 && glm::length(theirs) > 1e-6 * glm::length(d(1, 0)) * glm::length(d(0, 1))) {
                EXPECT_LE(maxAbs(n.normal - glm::normalize(theirs)), 1e-9) << "normal at " << at[0] << ", " << at[1];
            }
        }
    }
    freeSurf(ss);
    for (const Pair& pr : pairs)
        scale[static_cast<std::size_t>(pr.order)] =
            std::max(scale[static_cast<std::size_t>(pr.order)], maxAbs(pr.theirs));
    double worst = 0.0;
    for (const Pair& pr : pairs) {
        const double rel = maxAbs(pr.ours - pr.theirs) / scale[static_cast<std::size_t>(pr.order)];
        EXPECT_LE(rel, 1e-12) << "order " << pr.order << " at " << pr.at[0] << ", " << pr.at[1] << ", degrees "
                              << s.degreeU << " x " << s.degreeV << (s.rational() ? ", rational" : ", polynomial");
        worst = std::max(worst, rel);
    }
    return worst;
}

/// compareWithSisl on 500 random surfaces drawn from `seed`, every pair of
/// degrees 1..7 x 1..7 among them; prints the largest relative difference.
void agreeOnRandomSurfaces(std::uint64_t seed, bool rational, const char* what) {
    Rng rng(seed);
    double worst = 0.0;
    const int count = 500;
    std::array<std::array<bool, 8>, 8> seen{};
    for (int trial = 0; trial < count; ++trial) {
        const NurbsSurface s = randomSislSurface(rng, rational);
        seen[static_cast<std::size_t>(s.degreeU)][static_cast<std::size_t>(s.degreeV)] = true;
        worst = std::max(worst, compareWithSisl(rng, s, 12));
    }
    for (std::size_t p = 1; p <= 7; ++p)
        for (std::size_t q = 1; q <= 7; ++q) EXPECT_TRUE(seen[p][q]) << "degrees " << p << " x " << q;
    std::printf("SISL oracle, %s: %d surfaces, max relative difference %.3g\n", what, count, worst);
}

TEST(SislSurfaceOracle, PolynomialSurfacesAgree) { agreeOnRandomSurfaces(1401, false, "B-spline surfaces"); }

TEST(SislSurfaceOracle, RationalSurfacesAgree) { agreeOnRandomSurfaces(1402, true, "NURBS surfaces"); }

TEST(SislSurfaceOracle, KnotInsertionAgrees) {
    // One new knot in each direction (not already a knot) by swept's
    // insertKnot, u then v, and by SISL's s1025: the same knot vectors and
    // the same (homogeneous) control points.
    Rng rng(1403);
    double worst = 0.0;
    int compared = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const NurbsSurface s = randomSislSurface(rng, trial % 2 == 1);
        double tu = rng.uniform(s.domainU()), tv = rng.uniform(s.domainV());
        if (knotMultiplicity(Span<const double>(s.knotsU.data(), s.knotsU.size()), tu) != 0 ||
            knotMultiplicity(Span<const double>(s.knotsV.data(), s.knotsV.size()), tv) != 0)
            continue;
        const std::optional<NurbsSurface> inU = insertKnot(s, SurfaceDirection::U, tu, 1);
        ASSERT_TRUE(inU.has_value());
        const std::optional<NurbsSurface> q = insertKnot(*inU, SurfaceDirection::V, tv, 1);
        ASSERT_TRUE(q.has_value());
        SISLSurf* ss = toSisl(s);
        SISLSurf* refined = nullptr;
        int status = 0;
        s1025(ss, &tu, 1, &tv, 1, &refined, &status);
        ASSERT_GE(status, 0);
        ASSERT_NE(refined, nullptr);
        ASSERT_EQ(refined->in1, static_cast<int>(q->countU()));
        ASSERT_EQ(refined->in2, static_cast<int>(q->countV()));
        for (std::size_t i = 0; i < q->knotsU.size(); ++i) EXPECT_EQ(refined->et1[i], q->knotsU[i]) << "u knot " << i;
        for (std::size_t j = 0; j < q->knotsV.size(); ++j) EXPECT_EQ(refined->et2[j], q->knotsV[j]) << "v knot " << j;
        const std::size_t stride = s.rational() ? 4 : 3;
        const double* coef = s.rational() ? refined->rcoef : refined->ecoef;
        for (std::size_t j = 0; j < q->countV(); ++j)
            for (std::size_t i = 0; i < q->countU(); ++i) {
                const std::size_t k = i * q->countV() + j;
                const double* c = coef + stride * (j * q->countU() + i);
                const double w = s.rational() ? q->weights[k] : 1.0;
                const double diff = maxAbs(Vec3(c[0], c[1], c[2]) - w * q->points[k]);
                worst = std::max(worst, diff);
                EXPECT_LE(diff, 1e-13) << "point " << i << ", " << j;
                if (s.rational()) {
                    EXPECT_NEAR(c[3], w, 1e-13) << "weight " << i << ", " << j;
                }
            }
        freeSurf(refined);
        freeSurf(ss);
        ++compared;
    }
    EXPECT_GT(compared, 300);
    std::printf("SISL oracle, surface knot insertion: %d surfaces, max difference %.3g\n", compared, worst);
}

}  // namespace
}  // namespace swept::test
