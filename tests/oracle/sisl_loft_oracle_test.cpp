// swept's lofts (surface/loft.h) against SISL's spline lofting, s1539:
// lofts of B-spline sections of different degrees and knot vectors.
//
// The two definitions coincide only where the interpolant across the
// sections does not depend on the knots chosen in v: s1539 takes the v
// parameters of the sections (epar; swept's are passed) but places its own
// interior knots in the lofting direction (s1357), which for degrees 2 and up
// are not swept's averages (eq. 9.8) unless the parameters are uniform. Two
// cases leave no choice: degree K - 1 across K sections (no interior knot;
// the interpolant is the unique polynomial of that degree through the
// sections at their parameters), and degree 1 (the knots must be the
// parameters; the piecewise linear interpolant is unique). Those are
// compared, everywhere on the surface. s1539 lofts polynomial (kind 1)
// curves only, so the sections are B-splines; closed lofts are not compared
// (SISL's periodic knots differ from periodicKnots as well). The sections
// are clamped on [0, 1], so that no reparametrisation along them is in play.
//
// SISL's surface has the direction along the curves first (its knots are the
// curves' common basis) and the lofting direction second, like swept's u and
// v; gpar returns each section's parameter in the lofting direction.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include <gtest/gtest.h>

#include <sisl.h>

#include "swept/curve/knot_vector.h"
#include "swept/surface/loft.h"
#include "test_support.h"

namespace swept::test {
namespace {

/// A random clamped B-spline section on [0, 1]: degree 1..5, p+1..p+6
/// control points in [-1, 1]³ (lifted by `height` in z), random interior
/// knots, some repeated.
Nurbs randomClampedSection(Rng& rng, double height) {
    const int p = rng.integer(1, 5);
    const std::size_t count = static_cast<std::size_t>(p + 1 + rng.integer(0, 5));
    std::vector<double> interior;
    while (interior.size() + static_cast<std::size_t>(p) + 1 < count) {
        if (!interior.empty() && rng.integer(0, 3) == 0 &&
            knotMultiplicity(Span<const double>(interior.data(), interior.size()), interior.back()) <
                static_cast<std::size_t>(p))
            interior.push_back(interior.back());
        else
            interior.push_back(rng.uniform(0.05, 0.95));
        std::sort(interior.begin(), interior.end());
    }
    Nurbs c;
    c.degree = p;
    c.knots.assign(static_cast<std::size_t>(p) + 1, 0.0);
    c.knots.insert(c.knots.end(), interior.begin(), interior.end());
    c.knots.insert(c.knots.end(), static_cast<std::size_t>(p) + 1, 1.0);
    for (std::size_t i = 0; i < count; ++i) {
        c.points.push_back(rng.point(-1.0, 1.0) + Vec3(0.0, 0.0, height));
        c.weights.push_back(1.0);
    }
    return c;
}

SISLCurve* toSisl(const Nurbs& c) {
    std::vector<double> knots = c.knots, coef;
    for (const Point3& p : c.points) coef.insert(coef.end(), {p.x, p.y, p.z});
    return newCurve(static_cast<int>(c.points.size()), c.degree + 1, knots.data(), coef.data(), 1, 3, 1);
}

TEST(SislLoftOracle, UniqueInterpolantsAcrossTheSectionsMatchS1539) {
    Rng rng(11401);
    double worst = 0.0, worstV = 0.0;
    int compared = 0;
    for (int trial = 0; trial < 40; ++trial) {
        const int count = rng.integer(2, 6);
        std::vector<Nurbs> sections;
        for (int k = 0; k < count; ++k) {
            const Nurbs c = randomClampedSection(rng, 1.5 * k);
            ASSERT_EQ(validate(c), NurbsError{});
            sections.push_back(c);
        }
        LoftParams params;
        params.degreeV = rng.integer(0, 1) == 0 ? 1 : count - 1;
        params.parametrization = static_cast<Parametrization>(rng.integer(0, 2));
        const std::optional<Loft> ours = loft(Span<const Nurbs>(sections.data(), sections.size()), params);
        ASSERT_TRUE(ours);

        std::vector<SISLCurve*> curves;
        for (const Nurbs& c : sections) curves.push_back(toSisl(c));
        std::vector<int> types(sections.size(), 1);
        std::vector<double> epar = ours->sectionV;
        SISLSurf* theirs = nullptr;
        double* gpar = nullptr;
        int status = 0;
        s1539(count, curves.data(), types.data(), epar.data(), 0.0, 1, params.degreeV + 1, 0, &theirs, &gpar, &status);
        ASSERT_GE(status, 0) << "s1539";
        ASSERT_NE(theirs, nullptr);
        EXPECT_EQ(theirs->ik2, params.degreeV + 1);
        for (int k = 0; k < count; ++k)
            worstV = std::max(worstV, std::abs(gpar[k] - ours->sectionV[static_cast<std::size_t>(k)]));
        // SISL's domain along the curves, mapped onto swept's [0, 1].
        const double u0 = theirs->et1[theirs->ik1 - 1], u1 = theirs->et1[theirs->in1];
        for (int s = 0; s < 50; ++s) {
            const double u = rng.uniform(0.0, 1.0), v = rng.uniform(0.0, 1.0);
            double par[2] = {u0 + u * (u1 - u0), v}, der[3], normal[3];
            int left1 = 0, left2 = 0;
            s1421(theirs, 0, par, &left1, &left2, der, normal, &status);
            ASSERT_GE(status, 0) << "s1421";
            worst = std::max(worst, glm::length(ours->surface.eval(u, v) - Point3(der[0], der[1], der[2])));
            ++compared;
        }
        freeSurf(theirs);
        std::free(gpar);
        for (SISLCurve* c : curves) freeCurve(c);
    }
    EXPECT_GT(compared, 0);
    EXPECT_LT(worstV, 1e-14) << scientific(worstV);
    EXPECT_LT(worst, 1e-11) << scientific(worst);
}

}  // namespace
}  // namespace swept::test
