#include "swept/surface/loft.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "swept/curve/knot_vector.h"

namespace swept {

namespace {

Span<const double> view(const std::vector<double>& x) noexcept { return {x.data(), x.size()}; }

/// The same curve on knots clamped to its domain [U_p, U_{m-p}]: each end
/// knot raised to multiplicity p by insertKnot, then the knots and control
/// points outside the domain dropped (the end knots then p + 1 times).
std::optional<Nurbs> clampToDomain(Nurbs c) {
    const std::size_t p = static_cast<std::size_t>(c.degree);
    const Interval d = c.domain();
    for (const double end : {d.lo, d.hi}) {
        const std::size_t s = knotMultiplicity(view(c.knots), end);
        if (s < p) {
            std::optional<Nurbs> inserted = insertKnot(c, end, static_cast<int>(p - s));
            if (!inserted) return std::nullopt;
            c = std::move(*inserted);
        }
    }
    const double tol = knotTolerance(view(c.knots));
    // Left: the last knot of the run at d.lo is U_l; C(d.lo) = P_{l-p}.
    std::size_t l = 0;
    while (l + 1 < c.knots.size() && c.knots[l + 1] - d.lo <= tol) ++l;
    const std::size_t drop = l - p;
    c.knots.erase(c.knots.begin(), c.knots.begin() + static_cast<std::ptrdiff_t>(drop));
    c.points.erase(c.points.begin(), c.points.begin() + static_cast<std::ptrdiff_t>(drop));
    c.weights.erase(c.weights.begin(), c.weights.begin() + static_cast<std::ptrdiff_t>(drop));
    // Right: the first knot of the run at d.hi is U_f; C(d.hi) = P_{f-1}.
    std::size_t f = c.knots.size() - 1;
    while (f > 0 && d.hi - c.knots[f - 1] <= tol) --f;
    c.knots.resize(f + p + 1);
    c.points.resize(f);
    c.weights.resize(f);
    std::fill(c.knots.begin(), c.knots.begin() + static_cast<std::ptrdiff_t>(p + 1), d.lo);
    std::fill(c.knots.end() - static_cast<std::ptrdiff_t>(p + 1), c.knots.end(), d.hi);
    if (validate(c) != NurbsError{}) return std::nullopt;
    return c;
}

/// The clamped curve's knots mapped linearly onto [0, 1] (the same curve,
/// reparametrised); the end knots exactly 0 and 1.
void normaliseDomain(Nurbs& c) {
    const std::size_t p = static_cast<std::size_t>(c.degree);
    const double a = c.knots.front(), b = c.knots.back();
    for (double& u : c.knots) u = (u - a) / (b - a);
    std::fill(c.knots.begin(), c.knots.begin() + static_cast<std::ptrdiff_t>(p + 1), 0.0);
    std::fill(c.knots.end() - static_cast<std::ptrdiff_t>(p + 1), c.knots.end(), 1.0);
    for (double& u : c.knots) u = std::clamp(u, 0.0, 1.0);
}

/// The interior knot runs of a clamped knot vector.
std::vector<KnotRun> interiorRuns(const std::vector<double>& U) {
    std::vector<KnotRun> runs = knotRuns(view(U));
    if (runs.size() < 2) return {};
    return std::vector<KnotRun>(runs.begin() + 1, runs.end() - 1);
}

/// Raises the multiplicity of the interior knot u of c to `target` (at most
/// p + 1): by insertKnot up to p, then, for p + 1, by repeating the control
/// point C(u) = P_{f-1} (f the first index of the run of multiplicity p),
/// which splits the curve there without changing it.
std::optional<Nurbs> raiseMultiplicity(Nurbs c, double u, std::size_t target) {
    const std::size_t p = static_cast<std::size_t>(c.degree);
    const std::size_t s = knotMultiplicity(view(c.knots), u);
    if (s >= target) return c;
    if (s < p) {
        std::optional<Nurbs> inserted = insertKnot(c, u, static_cast<int>(std::min(target, p) - s));
        if (!inserted) return std::nullopt;
        c = std::move(*inserted);
    }
    if (target <= p) return c;
    const double tol = knotTolerance(view(c.knots));
    std::size_t f = 0;
    while (f < c.knots.size() && !(std::abs(c.knots[f] - u) <= tol)) ++f;
    if (f == 0 || f >= c.knots.size()) return std::nullopt;
    const double knot = c.knots[f];
    c.knots.insert(c.knots.begin() + static_cast<std::ptrdiff_t>(f), knot);
    c.points.insert(c.points.begin() + static_cast<std::ptrdiff_t>(f), c.points[f - 1]);
    c.weights.insert(c.weights.begin() + static_cast<std::ptrdiff_t>(f), c.weights[f - 1]);
    return c;
}

/// The sections made compatible (loft step 1): one degree, one knot vector
/// on [0, 1].
std::optional<std::vector<Nurbs>> compatibleSections(Span<const Nurbs> sections) {
    int p = 1;
    for (const Nurbs& c : sections) p = std::max(p, c.degree);
    std::vector<Nurbs> out;
    for (const Nurbs& section : sections) {
        std::optional<Nurbs> c = clampToDomain(section);
        if (c) c = elevateDegree(*c, p - c->degree);
        if (!c) return std::nullopt;
        normaliseDomain(*c);
        out.push_back(std::move(*c));
    }
    // The merged interior knots: every run of every section, runs closer than
    // the tolerance of [0, 1] joined, each with its largest multiplicity.
    std::vector<KnotRun> all;
    for (const Nurbs& c : out) {
        const std::vector<KnotRun> runs = interiorRuns(c.knots);
        all.insert(all.end(), runs.begin(), runs.end());
    }
    std::sort(all.begin(), all.end(), [](const KnotRun& a, const KnotRun& b) { return a.value < b.value; });
    const double tol = kKnotRelativeTolerance;
    std::vector<KnotRun> merged;
    for (const KnotRun& r : all) {
        if (!merged.empty() && r.value - merged.back().value <= tol)
            merged.back().multiplicity = std::max(merged.back().multiplicity, r.multiplicity);
        else
            merged.push_back({r.value, 0, r.multiplicity});
    }
    for (Nurbs& c : out)
        for (const KnotRun& r : merged) {
            std::optional<Nurbs> raised = raiseMultiplicity(std::move(c), r.value, r.multiplicity);
            if (!raised) return std::nullopt;
            c = std::move(*raised);
        }
    // Knots that count as one are made one: the first section's.
    for (Nurbs& c : out) {
        if (c.knots.size() != out.front().knots.size()) return std::nullopt;
        for (std::size_t i = 0; i < c.knots.size(); ++i)
            if (!(std::abs(c.knots[i] - out.front().knots[i]) <= 4.0 * tol)) return std::nullopt;
        c.knots = out.front().knots;
    }
    return out;
}

}  // namespace

std::optional<Loft> loft(Span<const Nurbs> sections, const LoftParams& params) {
    const std::size_t K = sections.size();
    if (K < 2 || params.degreeV < 1) return std::nullopt;
    bool rational = false;
    for (const Nurbs& c : sections) {
        if (validate(c) != NurbsError{}) return std::nullopt;
        rational = rational || std::any_of(c.weights.begin(), c.weights.end(), [](double w) { return w != 1.0; });
    }
    const std::optional<std::vector<Nurbs>> compatible = compatibleSections(sections);
    if (!compatible) return std::nullopt;
    const std::vector<Nurbs>& C = *compatible;
    const std::size_t m = C.front().points.size();
    const int q = std::min(params.degreeV, static_cast<int>(K) - 1);

    // The v steps: mean distance between corresponding control points.
    std::vector<double> distances;
    for (std::size_t k = 1; k <= (params.closed ? K : K - 1); ++k) {
        double sum = 0.0;
        for (std::size_t i = 0; i < m; ++i) sum += glm::length(C[k % K].points[i] - C[k - 1].points[i]);
        distances.push_back(sum / static_cast<double>(m));
    }
    const std::optional<std::vector<double>> t = parametersFromDistances(view(distances), params.parametrization);
    if (!t) return std::nullopt;

    // Row k: section k's control points, homogeneous when rational.
    const std::size_t stride = rational ? 4 : 3, dimension = stride * m;
    std::vector<double> values;
    values.reserve(K * dimension);
    for (const Nurbs& c : C)
        for (std::size_t i = 0; i < m; ++i) {
            const double w = rational ? c.weights[i] : 1.0;
            values.insert(values.end(), {w * c.points[i].x, w * c.points[i].y, w * c.points[i].z});
            if (rational) values.push_back(w);
        }
    std::optional<SplineValues> across;
    if (params.closed) {
        across = interpolateClosedValues(view(values), dimension, view(*t), q);
    } else {
        const std::vector<double> V = averagedKnots(view(*t), q);
        across = interpolateValues(view(values), dimension, view(*t), view(V), q);
    }
    if (!across) return std::nullopt;

    Loft result;
    NurbsSurface& s = result.surface;
    s.degreeU = C.front().degree;
    s.degreeV = q;
    s.knotsU = C.front().knots;
    s.knotsV = across->knots;
    const std::size_t countV = across->count();
    s.points.resize(m * countV);
    if (rational) s.weights.resize(m * countV);
    for (std::size_t j = 0; j < countV; ++j)
        for (std::size_t i = 0; i < m; ++i) {
            const double* h = &across->controls[j * dimension + i * stride];
            const double w = rational ? h[3] : 1.0;
            if (!(w > 0.0) || !std::isfinite(w)) return std::nullopt;
            s.points[i * countV + j] = Point3(h[0], h[1], h[2]) / w;
            if (rational) s.weights[i * countV + j] = w;
        }
    if (!validate(s).ok()) return std::nullopt;
    result.sectionV.assign(t->begin(), t->begin() + static_cast<std::ptrdiff_t>(K));
    return result;
}

std::optional<NurbsSurface> loftSections(Span<const Nurbs> sections, const LoftParams& params) {
    std::optional<Loft> l = loft(sections, params);
    if (!l) return std::nullopt;
    return std::move(l->surface);
}

}  // namespace swept
