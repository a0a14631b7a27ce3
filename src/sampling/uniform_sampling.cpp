#include "swept/sampling/uniform_sampling.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include "swept/math/turn.h"

namespace swept {

std::optional<Vec3> travelDirection(const Vec3& d1, const Vec3& d2, const Vec3& d3, bool arriving,
                                    double zero) noexcept {
    // Leaving a point with C' = 0: C(u + h) - C(u) = C'' h^2/2 + O(h^3), so
    // travel follows +C''; arriving, C(u) - C(u - h) = -C'' h^2/2 + ... follows
    // -C''. With C' = C'' = 0 both sides follow +C''' (the h^3/6 term).
    if (maxAbs(d1) > zero) return d1 / glm::length(d1);
    if (maxAbs(d2) > zero) return (arriving ? -d2 : d2) / glm::length(d2);
    if (maxAbs(d3) > zero) return d3 / glm::length(d3);
    return std::nullopt;
}

namespace {

/// Bernstein weights of the cubic and of its first two derivatives at t.
struct BasisRow {
    std::array<double, 4> b, db, ddb;
};

BasisRow bernsteinRow(double t) {
    const double s = 1.0 - t;
    BasisRow r;
    r.b = {s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t};
    r.db = {-3.0 * s * s, 3.0 * s * s - 6.0 * t * s, 6.0 * t * s - 3.0 * t * t, 3.0 * t * t};
    r.ddb = {6.0 * s, 18.0 * t - 12.0, 6.0 - 18.0 * t, 6.0 * t};
    return r;
}

Vec3 combine(const std::array<double, 4>& w, const std::array<Point3, 4>& p) {
    return w[0] * p[0] + w[1] * p[1] + w[2] * p[2] + w[3] * p[3];
}

Vec3 thirdDerivative(const std::array<Point3, 4>& p) { return 6.0 * ((p[3] - p[0]) + 3.0 * (p[1] - p[2])); }

}  // namespace

void fillMissingTangents(std::vector<CurveSample>& samples, const std::vector<char>& known) {
    std::size_t firstKnown = samples.size();
    for (std::size_t i = 0; i < samples.size(); ++i)
        if (known[i]) {
            firstKnown = i;
            break;
        }
    if (firstKnown == samples.size()) return;  // keep the +x defaults
    for (std::size_t i = 0; i < firstKnown; ++i)
        samples[i].tangent = samples[i].tangentIn = samples[firstKnown].tangentIn;
    for (std::size_t i = firstKnown + 1; i < samples.size(); ++i)
        if (!known[i]) samples[i].tangent = samples[i].tangentIn = samples[i - 1].tangent;
}

std::vector<CurveSample> sampleUniform(const PiecewiseCubic& curve, std::uint32_t steps) {
    assert(steps >= 1 && !curve.pieces.empty());
    const std::size_t n = curve.pieces.size();

    // A derivative counts as vanishing below 1e-12 of the control polygon's
    // extent (pieces have unit parameter length, so derivatives are lengths),
    // and below the rounding noise of coordinates far from the origin:
    // repeated points converted to Bezier form differ by a few ulps of their
    // magnitude (about 1e-15 relative), so 1e-13 of the largest coordinate
    // is not a direction.
    const Point3 origin = curve.pieces.front().cp[0];
    double extent = 0.0, magnitude = 0.0;
    for (const auto& piece : curve.pieces)
        for (const Point3& p : piece.cp) {
            extent = std::max(extent, maxAbs(p - origin));
            magnitude = std::max(magnitude, maxAbs(p));
        }
    const double zero = std::max(1e-12 * extent, 1e-13 * magnitude);

    std::vector<BasisRow> table(steps + 1);
    for (std::uint32_t s = 0; s <= steps; ++s)
        table[s] = bernsteinRow(static_cast<double>(s) / static_cast<double>(steps));

    std::vector<CurveSample> samples(uniformSampleCount(n, steps));
    std::vector<char> known(samples.size(), 1);
    std::size_t out = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const auto& p = curve.pieces[k].cp;
        const Vec3 d3 = thirdDerivative(p);
        const std::uint32_t last = (k + 1 == n) ? steps : steps - 1;
        for (std::uint32_t s = 0; s <= last; ++s, ++out) {
            const BasisRow& row = table[s];
            CurveSample& c = samples[out];
            c.u = static_cast<double>(k) + static_cast<double>(s) / static_cast<double>(steps);
            c.position = combine(row.b, p);
            c.d1 = combine(row.db, p);
            c.d2 = combine(row.ddb, p);
            const bool atEnd = (s == steps);
            const auto leaving = travelDirection(c.d1, c.d2, d3, atEnd, zero);
            if (!leaving) {
                known[out] = 0;
                continue;
            }
            c.tangent = c.tangentIn = *leaving;
            if (s == 0 && k > 0) {
                // A joint: the previous piece arrives with its own end derivatives.
                const auto& q = curve.pieces[k - 1].cp;
                const BasisRow& end = table[steps];
                const auto arriving =
                    travelDirection(combine(end.db, q), combine(end.ddb, q), thirdDerivative(q), true, zero);
                if (arriving) c.tangentIn = *arriving;
            }
        }
    }
    assert(out == samples.size());
    fillMissingTangents(samples, known);
    return samples;
}

std::vector<CurveSample> sampleCircle(const Circle& circle, std::uint32_t steps) {
    assert(steps >= 1);
    std::vector<CurveSample> samples(static_cast<std::size_t>(steps) + 1);
    const double r = circle.radius;
    const double direction = r < 0.0 ? -1.0 : 1.0;
    for (std::uint32_t i = 0; i <= steps; ++i) {
        const CosSin cs = cosSinTurn(i, steps);
        CurveSample& c = samples[i];
        c.u = 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(steps);
        c.position = {circle.center.x + r * cs.cos, circle.center.y + r * cs.sin, 0.0};
        c.d1 = {-r * cs.sin, r * cs.cos, 0.0};
        c.d2 = {-r * cs.cos, -r * cs.sin, 0.0};
        c.tangent = c.tangentIn = {-direction * cs.sin, direction * cs.cos, 0.0};
    }
    return samples;
}

}  // namespace swept
