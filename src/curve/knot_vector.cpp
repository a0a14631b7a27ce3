#include "swept/curve/knot_vector.h"

#include <cassert>
#include <cmath>

namespace swept {

double knotTolerance(Span<const double> U) noexcept {
    if (U.empty()) return 0.0;
    return kKnotRelativeTolerance * (U.back() - U.front());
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

std::size_t knotMultiplicity(Span<const double> U, double u) noexcept {
    const double tol = knotTolerance(U);
    std::size_t s = 0;
    for (const double k : U)
        if (std::abs(k - u) <= tol) ++s;
    return s;
}

std::vector<double> domainBreakpoints(int p, Span<const double> U) {
    const std::size_t pp = static_cast<std::size_t>(p);
    assert(U.size() >= 2 * pp + 2);
    const double tol = knotTolerance(U);
    const double lo = U[pp], hi = U[U.size() - 1 - pp];
    std::vector<double> breaks = {lo};
    for (std::size_t i = pp + 1; i + pp < U.size(); ++i)
        if (U[i] - breaks.back() > tol && hi - U[i] > tol) breaks.push_back(U[i]);
    if (hi - lo > tol) breaks.push_back(hi);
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
