#include "swept/surface/path_fit.h"

#include <algorithm>
#include <cmath>

#include "swept/curve/bspline.h"
#include "swept/curve/interpolate.h"

namespace swept {

namespace {

constexpr int kDegree = 3;

bool finite(const Point3& p) noexcept { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

}  // namespace

std::optional<PathFit> fitPaths(const PathSamples& s, std::size_t every) {
    const std::size_t m = s.paths, rows = s.t.size();
    if (m == 0 || every == 0 || rows < 2 || s.points.size() != rows * m || s.breaks.size() < 2 ||
        s.breaks.front() != 0 || s.breaks.back() != rows - 1)
        return std::nullopt;
    if (!std::all_of(s.points.begin(), s.points.end(), finite)) return std::nullopt;
    PathFit fit;
    std::vector<double> values, params;
    for (std::size_t k = 0; k + 1 < s.breaks.size(); ++k) {
        const std::size_t first = s.breaks[k], last = s.breaks[k + 1];
        if (last <= first || (last - first) % every != 0 || (last - first) / every < kDegree) return std::nullopt;
        params.clear();
        values.clear();
        for (std::size_t j = first; j <= last; j += every) {
            params.push_back(s.t[j]);
            for (std::size_t i = 0; i < m; ++i) {
                const Point3& q = s.points[j * m + i];
                values.insert(values.end(), {q.x, q.y, q.z});
            }
        }
        const std::vector<double> knots = averagedKnots(params, kDegree);
        const std::optional<SplineValues> piece = interpolateValues(values, 3 * m, params, knots, kDegree);
        if (!piece) return std::nullopt;
        // Measure the piece at all its samples.
        const std::size_t count = piece->count();
        for (std::size_t j = first; j <= last; ++j) {
            const std::size_t span = findSpan(kDegree, piece->knots, count - 1, s.t[j]);
            const auto N = basisFunctions(span, s.t[j], kDegree, piece->knots);
            for (std::size_t i = 0; i < m; ++i) {
                Point3 q(0.0);
                for (int r = 0; r <= kDegree; ++r) {
                    const double* c = &piece->controls[(span - kDegree + std::size_t(r)) * 3 * m + 3 * i];
                    q += N[std::size_t(r)] * Point3(c[0], c[1], c[2]);
                }
                fit.deviation = std::max(fit.deviation, glm::length(q - s.points[j * m + i]));
            }
        }
        // Joined to the previous piece at their shared end point (both
        // interpolate the break's sample): a knot of multiplicity 3.
        const std::size_t skip = k == 0 ? 0 : 1;
        if (k == 0)
            fit.knots.assign(knots.begin(), knots.end() - (kDegree + 1));
        else
            fit.knots.insert(fit.knots.end(), knots.begin() + 1, knots.end() - (kDegree + 1));
        for (std::size_t c = skip; c < count; ++c)
            for (std::size_t i = 0; i < m; ++i) {
                const double* v = &piece->controls[c * 3 * m + 3 * i];
                fit.points.emplace_back(v[0], v[1], v[2]);
            }
        if (k + 2 == s.breaks.size()) fit.knots.insert(fit.knots.end(), kDegree + 1, knots.back());
    }
    return fit;
}

NurbsSurface surfaceOfPaths(const Nurbs& profile, const PathFit& fit) {
    NurbsSurface s;
    const std::size_t m = profile.points.size();
    s.degreeU = profile.degree;
    s.degreeV = kDegree;
    s.knotsU = profile.knots;
    s.knotsV = fit.knots;
    const std::size_t columns = m == 0 ? 0 : fit.points.size() / m;
    const bool rational = !weightsAreEqual(profile.weights);
    s.points.reserve(m * columns);
    for (std::size_t i = 0; i < m; ++i)
        for (std::size_t j = 0; j < columns; ++j) {
            s.points.push_back(fit.points[j * m + i]);
            if (rational) s.weights.push_back(profile.weights[i]);
        }
    return s;
}

NurbsSurface ruledBetween(const Nurbs& profile, Span<const Point3> from, Span<const Point3> to) {
    NurbsSurface s;
    s.degreeU = profile.degree;
    s.degreeV = 1;
    s.knotsU = profile.knots;
    s.knotsV = {0.0, 0.0, 1.0, 1.0};
    const bool rational = !weightsAreEqual(profile.weights);
    for (std::size_t i = 0; i < profile.points.size(); ++i) {
        s.points.push_back(from[i]);
        s.points.push_back(to[i]);
        if (rational) s.weights.insert(s.weights.end(), 2, profile.weights[i]);
    }
    return s;
}

Nurbs reversed(const Nurbs& curve) {
    Nurbs r = curve;
    if (curve.knots.empty()) return r;
    const Interval d = curve.domain();
    const std::size_t n = curve.knots.size();
    for (std::size_t k = 0; k < n; ++k) r.knots[k] = d.lo + d.hi - curve.knots[n - 1 - k];
    std::reverse(r.points.begin(), r.points.end());
    std::reverse(r.weights.begin(), r.weights.end());
    return r;
}

}  // namespace swept
