#include "swept/frame/rmf_error.h"

#include <algorithm>
#include <cmath>

namespace swept {

namespace {

constexpr std::size_t kMostTangents = 64;

/// The area between the tangent's path over a stretch of parameter length
/// d and the great circle arc joining its ends: with D = T(s) - T(a),
/// T(a)·(T × T') = (T(a) × D)·(T' - D/σ), at most σ turn · σ bend / 2,
/// over 1 + T(a)·T >= 1 + cos(σ turn); integrated, d³ turn bend /
/// (6 (1 + cos(d turn))). Infinite where the stretch may turn by π/2.
double leftOut(double d, double turn, double bend) noexcept {
    const double angle = d * turn;
    if (!(angle < 0.5 * M_PI)) return std::numeric_limits<double>::infinity();
    return d * d * d * turn * bend / (6.0 * (1.0 + std::cos(angle)));
}

/// The least rotation taking unit a to unit b, applied to v.
Vec3 leastRotation(const Vec3& a, const Vec3& b, const Vec3& v) noexcept {
    const Vec3 axis = glm::cross(a, b);
    const double c = glm::dot(a, b);
    return c * v + glm::cross(axis, v) + glm::dot(axis, v) / (1.0 + c) * axis;
}

}  // namespace

double sphericalTriangleArea(const Vec3& a, const Vec3& b, const Vec3& c) noexcept {
    // Van Oosterom and Strackee: tan(Ω/2) = a·(b × c) / (1 + a·b + b·c + c·a).
    return 2.0 * std::atan2(glm::dot(a, glm::cross(b, c)), 1.0 + glm::dot(a, b) + glm::dot(b, c) + glm::dot(c, a));
}

RmfError rmfErrorBound(Span<const CurveSample> samples, const RmfFrames& frames, Span<const StepBounds> steps,
                       const std::function<Vec3(std::size_t, double)>& tangentAt, double fanBudget, bool planar) {
    RmfError out;
    const std::size_t n = samples.size();
    out.angle.assign(n, 0.0);
    if (n < 2 || steps.size() + 1 != n) return out;
    double total = 0.0;
    for (const StepBounds& s : steps) total += s.length;
    // e[k]: the double reflection's turn less the exact one, summed to k;
    // f[k]: the bound on what the fans leave out, summed to k.
    std::vector<double> e(n, 0.0), f(n, 0.0);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const CurveSample& a = samples[i];
        const CurveSample& b = samples[i + 1];
        const StepBounds& s = steps[i];
        // The double reflection step's own turn about T_b, against the least rotation.
        const Vec3 r = axisPerpendicular(a.tangent);
        const Vec3 reflected = doubleReflect(r, a.position, a.tangent, b.position, b.tangent);
        const double own = signedAngle(leastRotation(a.tangent, b.tangent, r), reflected, b.tangent);
        double exact = 0.0, missed = 0.0;
        if (!planar) {
            // As few tangents inside the step as keep what the fan misses within its share.
            const double share = total > 0.0 ? fanBudget * s.length / total : fanBudget;
            std::size_t m = 1;
            while (m < kMostTangents && !(leftOut(s.length / double(m), s.turn, s.bend) * double(m) <= share)) ++m;
            missed = leftOut(s.length / double(m), s.turn, s.bend) * double(m);
            Vec3 previous = a.tangent;
            for (std::size_t k = 1; k <= m; ++k) {
                const Vec3 next = k == m ? b.tangent : tangentAt(i, double(k) / double(m));
                if (k > 1) exact += sphericalTriangleArea(a.tangent, previous, next);
                previous = next;
            }
        }
        // The exact step is the least rotation turned by the loop's enclosed area.
        e[i + 1] = e[i] + (own - exact);
        f[i + 1] = f[i] + missed;
    }
    const std::size_t anchor = std::min(frames.anchor, n - 1);
    for (std::size_t k = 0; k < n; ++k) out.angle[k] = std::abs(e[k] - e[anchor]) + std::abs(f[k] - f[anchor]);
    if (frames.closed) {
        // Mesh frame k turned by α λ̂_k, the exact by α_exact λ_k (λ̂ the
        // polyline's share of length, λ the curve's): the difference is
        // ē_k - (ē_n - ē_0) λ̂_k + α_exact (λ̂_k - λ_k), with
        // |λ̂ - λ| <= (L - C) / C for a curve of length L over a polyline of
        // length C, and a chord of a stretch that turns by at most θ short
        // of its arc by at most arc · (1 - cos(θ/2)).
        // Where every step's arc is known, λ is known within what their
        // errors allow, and |λ̂ - λ| is measured rather than bounded.
        std::vector<double> along(n, 0.0), arcs(n, 0.0);
        double excess = 0.0, arcError = 0.0;
        bool known = true;
        for (std::size_t i = 0; i + 1 < n; ++i) {
            along[i + 1] = along[i] + glm::length(samples[i + 1].position - samples[i].position);
            const double half = std::min(M_PI, 0.5 * steps[i].length * steps[i].turn);
            excess += steps[i].length * steps[i].speed * (1.0 - std::cos(half));
            known = known && steps[i].arc >= 0.0;
            arcs[i + 1] = arcs[i] + std::max(steps[i].arc, 0.0);
            arcError += steps[i].arcError;
        }
        const double C = along.back(), L = arcs.back();
        const double ends = std::abs((e[n - 1] - e[anchor]) - (e[0] - e[anchor])) + f[n - 1];
        out.spread = std::abs(frames.twist) + ends;
        out.chordLength = C;
        known = known && L > arcError;
        const double shares = C > 0.0 ? excess / C : std::numeric_limits<double>::infinity();
        const double arcSlack = known ? 2.0 * arcError / (L - arcError) : 0.0;
        for (std::size_t k = 0; k < n; ++k) {
            const double share = C > 0.0 ? along[k] / C : 1.0;
            const double apart = known ? std::abs(share - arcs[k] / L) + arcSlack : shares;
            out.angle[k] += ends * share + out.spread * std::min(apart, shares);
        }
    }
    return out;
}

}  // namespace swept
