#include "swept/math/roots.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace swept {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Intervals narrower than 2^-26 (~1.5e-8, about sqrt(eps)) that still show
/// two or more sign changes are reported as one multiple root: below that
/// width the coefficients near a double root are rounding noise.
constexpr int kMaxClusterDepth = 26;
constexpr double kClusterWidth = 1.0 / (1 << 24);  // merge radius for such reports

/// Sign changes of the coefficient sequence, zeros skipped.
int signChanges(const std::vector<double>& b) noexcept {
    int changes = 0;
    double previous = 0.0;
    for (double x : b) {
        if (x == 0.0) continue;
        if (previous != 0.0 && (x < 0.0) != (previous < 0.0)) ++changes;
        previous = x;
    }
    return changes;
}

/// Coefficients of the two halves [0, 1/2] and [1/2, 1] (de Casteljau at 1/2).
void splitHalves(const std::vector<double>& b, std::vector<double>& left, std::vector<double>& right) {
    const std::size_t m = b.size();
    std::vector<double> w = b;
    left.resize(m);
    right.resize(m);
    left[0] = w[0];
    right[m - 1] = w[m - 1];
    for (std::size_t level = 1; level < m; ++level) {
        for (std::size_t i = 0; i + level < m; ++i) w[i] = 0.5 * (w[i] + w[i + 1]);
        left[level] = w[0];
        right[m - 1 - level] = w[m - 1 - level];
    }
}

/// f(t) and f'(t) of the Bernstein polynomial b on [0, 1], from the last two
/// points of the de Casteljau triangle: f' = m (w1 - w0), f = w0 + t (w1 - w0).
std::pair<double, double> valueAndSlope(const std::vector<double>& b, double t, std::vector<double>& w) {
    const std::size_t m = b.size();
    if (m == 1) return {b[0], 0.0};
    w = b;
    for (std::size_t level = 1; level + 1 < m; ++level)
        for (std::size_t i = 0; i + level < m; ++i) w[i] = w[i] + t * (w[i + 1] - w[i]);
    const double d = w[1] - w[0];
    return {w[0] + t * d, static_cast<double>(m - 1) * d};
}

/// The single root of f in (a, b): Newton's method kept inside a shrinking
/// sign bracket, with a bisection step whenever Newton would leave it.
double polishRoot(const std::vector<double>& f, double a, double b, std::vector<double>& w) {
    double fa = valueAndSlope(f, a, w).first;
    const double fb = valueAndSlope(f, b, w).first;
    if (fa == 0.0) return a;
    if (fb == 0.0) return b;
    if ((fa < 0.0) == (fb < 0.0)) {
        // The root lies within rounding of an end: take the smallest |f|.
        const double mid = 0.5 * (a + b);
        const double fm = std::abs(valueAndSlope(f, mid, w).first);
        if (std::abs(fa) <= std::abs(fb)) return std::abs(fa) <= fm ? a : mid;
        return std::abs(fb) <= fm ? b : mid;
    }
    double t = 0.5 * (a + b);
    for (int iteration = 0; iteration < 200; ++iteration) {
        const auto [ft, slope] = valueAndSlope(f, t, w);
        if (ft == 0.0) return t;
        if ((ft < 0.0) == (fa < 0.0)) {
            a = t;
            fa = ft;
        } else {
            b = t;
        }
        double next = slope != 0.0 ? t - ft / slope : a;
        if (!(next > a && next < b)) next = 0.5 * (a + b);
        if (std::abs(next - t) <= 2.0 * kEps * std::abs(t) || b - a <= 2.0 * kEps * b) return next;
        t = next;
    }
    return t;
}

struct RootInterval {
    double a, b;
    std::vector<double> coeff;  // Bernstein coefficients on [a, b]
    int depth;
};

struct FoundRoot {
    double t;
    bool cluster;  // reported from a narrow interval, not polished
};

}  // namespace

std::vector<double> bernsteinRoots(Span<const double> b) {
    std::vector<double> coeff(b.begin(), b.end());
    if (coeff.size() < 2 || std::all_of(coeff.begin(), coeff.end(), [](double x) { return x == 0.0; })) return {};

    std::vector<FoundRoot> found;
    std::vector<double> scratch;
    std::vector<RootInterval> stack;
    stack.push_back({0.0, 1.0, coeff, 0});
    while (!stack.empty()) {
        RootInterval r = std::move(stack.back());
        stack.pop_back();
        const int changes = signChanges(r.coeff);
        if (changes == 0) continue;
        // One change with non-zero end values: exactly one root, polish it.
        if (changes == 1 && r.coeff.front() != 0.0 && r.coeff.back() != 0.0) {
            found.push_back({polishRoot(coeff, r.a, r.b, scratch), false});
            continue;
        }
        const double mid = 0.5 * (r.a + r.b);
        if (r.depth >= kMaxClusterDepth) {
            found.push_back({mid, true});
            continue;
        }
        RootInterval left{r.a, mid, {}, r.depth + 1}, right{mid, r.b, {}, r.depth + 1};
        splitHalves(r.coeff, left.coeff, right.coeff);
        if (left.coeff.back() == 0.0) found.push_back({mid, false});  // exact root at the split
        stack.push_back(std::move(right));
        stack.push_back(std::move(left));
    }

    // Sort, keep roots inside (0, 1), and drop cluster reports that repeat a
    // neighbouring root.
    std::sort(found.begin(), found.end(), [](const FoundRoot& x, const FoundRoot& y) { return x.t < y.t; });
    std::vector<double> roots;
    bool lastCluster = false;
    for (const FoundRoot& f : found) {
        if (!(f.t > 0.0 && f.t < 1.0)) continue;
        if (!roots.empty()) {
            const double gap = f.t - roots.back();
            if (gap == 0.0) continue;
            if ((f.cluster || lastCluster) && gap < kClusterWidth) {
                if (lastCluster && !f.cluster) roots.back() = f.t;  // prefer the polished root
                lastCluster = lastCluster && f.cluster;
                continue;
            }
        }
        roots.push_back(f.t);
        lastCluster = f.cluster;
    }
    return roots;
}

}  // namespace swept
