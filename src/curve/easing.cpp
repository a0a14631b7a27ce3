#include "swept/curve/easing.h"

#include <cmath>
#include <limits>

namespace swept {
namespace {

/// An unevaluated sum hi + lo with |lo| <= ulp(hi)/2 (double-double).
struct DoubleDouble {
    double hi = 0.0;
    double lo = 0.0;
};

/// a + b exactly, as hi + lo (Knuth's TwoSum).
DoubleDouble twoSum(double a, double b) noexcept {
    const double s = a + b;
    const double bv = s - a;
    return {s, (a - (s - bv)) + (b - bv)};
}

/// s + e with |e| small against s, renormalised (Dekker's FastTwoSum).
DoubleDouble fastTwoSum(double s, double e) noexcept {
    const double hi = s + e;
    return {hi, e - (hi - s)};
}

DoubleDouble add(const DoubleDouble& x, const DoubleDouble& y) noexcept {
    const DoubleDouble s = twoSum(x.hi, y.hi);
    return fastTwoSum(s.hi, s.lo + x.lo + y.lo);
}

DoubleDouble sub(const DoubleDouble& x, const DoubleDouble& y) noexcept { return add(x, {-y.hi, -y.lo}); }

/// a b exactly, as hi + lo: by fma where the hardware has it, else by
/// Dekker's splitting into 26-bit halves (2^27 + 1 = 134217729), exact for
/// the moderate magnitudes here.
DoubleDouble twoProduct(double a, double b) noexcept {
    const double p = a * b;
#ifdef FP_FAST_FMA
    return {p, std::fma(a, b, -p)};
#else
    const auto split = [](double v) {
        const double c = 134217729.0 * v;
        const double hi = c - (c - v);
        return DoubleDouble{hi, v - hi};
    };
    const DoubleDouble as = split(a), bs = split(b);
    return {p, ((as.hi * bs.hi - p) + as.hi * bs.lo + as.lo * bs.hi) + as.lo * bs.lo};
#endif
}

/// x t for a double t.
DoubleDouble mul(const DoubleDouble& x, double t) noexcept {
    const DoubleDouble p = twoProduct(x.hi, t);
    return fastTwoSum(p.hi, p.lo + x.lo * t);
}

/// x + t (y - x) in double-double.
DoubleDouble lerp(const DoubleDouble& x, const DoubleDouble& y, double t) noexcept { return add(x, mul(sub(y, x), t)); }

/// 3 a t(1-t)^2 + 3 b t^2(1-t) + t^3, the cubic with Bernstein coefficients
/// (0, a, b, 1), by de Casteljau's algorithm.
double bezier01(double a, double b, double t) noexcept {
    const double p01 = t * a, p12 = a + t * (b - a), p23 = b + t * (1.0 - b);
    const double q0 = p01 + t * (p12 - p01), q1 = p12 + t * (p23 - p12);
    return q0 + t * (q1 - q0);
}

}  // namespace

double CubicBezierEasing::xAt(double t) const noexcept { return bezier01(x1, x2, t); }
double CubicBezierEasing::yAt(double t) const noexcept { return bezier01(y1, y2, t); }

double CubicBezierEasing::solveT(double x) const noexcept {
    if (!(x > 0.0)) return 0.0;
    if (x >= 1.0) return 1.0;
    // x(t) - x, accurate to about 1e-32: de Casteljau in double-double on
    // the exact coefficients (0, x1, x2, 1), then the exact target.
    const auto residual = [this, x](double t) {
        const DoubleDouble a{0.0, 0.0}, b{x1, 0.0}, c{x2, 0.0}, d{1.0, 0.0};
        const DoubleDouble ab = lerp(a, b, t), bc = lerp(b, c, t), cd = lerp(c, d, t);
        const DoubleDouble r = sub(lerp(lerp(ab, bc, t), lerp(bc, cd, t), t), {x, 0.0});
        return r.hi + r.lo;
    };
    // x'(t) = 3 [x1 (1-t)^2 + 2 (x2 - x1) t(1-t) + (1 - x2) t^2] >= 0.
    const auto slope = [this](double t) {
        const double s = 1.0 - t;
        return 3.0 * (x1 * s * s + 2.0 * (x2 - x1) * t * s + (1.0 - x2) * t * t);
    };

    double lo = 0.0, hi = 1.0;       // x(lo) < x < x(hi)
    double rLo = -x, rHi = 1.0 - x;  // their residuals
    double t = x;                    // x(t) = t when x1 = 1/3, x2 = 2/3
    for (int iteration = 0; iteration < 2000; ++iteration) {
        // Plain double first: its error is below 1e-15 (convex combinations of
        // numbers in [0, 1]), so its sign is right while |r| > 1e-12.
        const double rFast = bezier01(x1, x2, t) - x;
        const double r = std::abs(rFast) > 1e-12 ? rFast : residual(t);
        if (r == 0.0) return t;
        if (r < 0.0) {
            lo = t;
            rLo = r;
        } else {
            hi = t;
            rHi = r;
        }
        if (std::nextafter(lo, 1.0) >= hi) return -rLo <= rHi ? lo : hi;  // adjacent doubles
        const double d = slope(t);
        const double newton = d > 0.0 ? t - r / d : t;
        if (newton == t && d > 0.0) return t;  // the Newton step is below one ulp of t
        t = newton > lo && newton < hi ? newton : 0.5 * (lo + hi);
    }
    return t;
}

double CubicBezierEasing::y(double x) const noexcept {
    if (std::isnan(x)) return x;
    if (x < 0.0) {
        // The tangent at P0: through P1, or through P2 if P1 = P0 in x.
        const double slope = x1 > 0.0 ? y1 / x1 : (x2 > 0.0 ? y2 / x2 : 0.0);
        return slope == 0.0 ? 0.0 : slope * x;
    }
    if (x > 1.0) {
        // The tangent at P3: through P2, or through P1 if P2 = P3 in x.
        const double slope = x2 < 1.0 ? (1.0 - y2) / (1.0 - x2) : (x1 < 1.0 ? (1.0 - y1) / (1.0 - x1) : 0.0);
        return slope == 0.0 ? 1.0 : 1.0 + slope * (x - 1.0);
    }
    // x1 = y1 and x2 = y2: the curve lies on y = x, whatever t solves x(t).
    if (x1 == y1 && x2 == y2) return x;
    return yAt(solveT(x));
}

std::optional<CubicBezierEasing> makeCubicBezierEasing(double x1, double y1, double x2, double y2) noexcept {
    if (!(std::isfinite(x1) && std::isfinite(y1) && std::isfinite(x2) && std::isfinite(y2))) return std::nullopt;
    if (x1 < 0.0 || x1 > 1.0 || x2 < 0.0 || x2 > 1.0) return std::nullopt;
    return CubicBezierEasing{x1, y1, x2, y2};
}

std::optional<CubicBezierEasing> presetEasing(std::string_view name) noexcept {
    if (name == "ease") return CubicBezierEasing{0.25, 0.1, 0.25, 1.0};
    if (name == "ease-in") return CubicBezierEasing{0.42, 0.0, 1.0, 1.0};
    if (name == "ease-out") return CubicBezierEasing{0.0, 0.0, 0.58, 1.0};
    if (name == "ease-in-out") return CubicBezierEasing{0.42, 0.0, 0.58, 1.0};
    if (name == "linear") return CubicBezierEasing{0.0, 0.0, 1.0, 1.0};
    return std::nullopt;
}

}  // namespace swept
