#include "swept/curve/knot_vector.h"

#include <cassert>

namespace swept {

double knotTolerance(Span<const double> U) noexcept {
    if (U.empty()) return 0.0;
    return kKnotRelativeTolerance * (U.back() - U.front());
}

bool withinRun(Span<const double> U, std::size_t first, std::size_t last, double u, double tol) noexcept {
    return U[first] - u <= tol && u - U[last] <= tol;
}

std::vector<KnotRun> knotRuns(Span<const double> U) {
    std::vector<KnotRun> runs;
    const double tol = knotTolerance(U);
    for (std::size_t i = 0; i < U.size(); ++i) {
        if (!runs.empty() && U[i] - U[i - 1] <= tol) {
            ++runs.back().multiplicity;
        } else {
            runs.push_back({U[i], i, 1});
        }
    }
    return runs;
}

std::vector<double> snapKnots(Span<const double> U) {
    std::vector<double> out(U.begin(), U.end());
    for (const KnotRun& run : knotRuns(U))
        for (std::size_t i = run.first; i < run.first + run.multiplicity; ++i) out[i] = run.value;
    return out;
}

std::size_t knotMultiplicity(Span<const double> U, double u) noexcept {
    // The run whose knots, widened by the tolerance, hold u (consecutive
    // knots within the tolerance chain into one run, as in knotRuns).
    const double tol = knotTolerance(U);
    std::size_t i = 0;
    while (i < U.size()) {
        std::size_t j = i;
        while (j + 1 < U.size() && U[j + 1] - U[j] <= tol) ++j;
        if (withinRun(U, i, j, u, tol)) return j - i + 1;
        i = j + 1;
    }
    return 0;
}

std::vector<double> domainBreakpoints(int p, Span<const double> U) {
    const std::size_t pp = static_cast<std::size_t>(p);
    assert(U.size() >= 2 * pp + 2);
    const std::size_t hiIndex = U.size() - 1 - pp;
    std::vector<double> breaks;
    for (const KnotRun& run : knotRuns(U)) {
        const std::size_t last = run.first + run.multiplicity - 1;
        if (last < pp || run.first > hiIndex) continue;  // outside the domain
        if (run.first <= pp) {
            breaks.push_back(U[pp]);
        } else if (last >= hiIndex) {
            breaks.push_back(U[hiIndex]);
        } else {
            breaks.push_back(run.value);
        }
    }
    return breaks;
}

std::vector<double> clampedUniformKnots(std::size_t count, int p) {
    assert(p >= 1 && count >= static_cast<std::size_t>(p) + 1);
    const std::size_t pp = static_cast<std::size_t>(p);
    const std::size_t spans = count - pp;
    std::vector<double> U(count + pp + 1, 0.0);
    for (std::size_t i = 1; i < spans; ++i) U[pp + i] = static_cast<double>(i) / static_cast<double>(spans);
    for (std::size_t i = count; i < U.size(); ++i) U[i] = 1.0;
    return U;
}

std::vector<double> uniformKnots(std::size_t count, int p) {
    assert(p >= 1 && count >= static_cast<std::size_t>(p) + 1);
    std::vector<double> U(count + static_cast<std::size_t>(p) + 1);
    for (std::size_t i = 0; i < U.size(); ++i) U[i] = static_cast<double>(i);
    return U;
}

}  // namespace swept
