#include "swept/curve/catmull_rom.h"

#include <cmath>
#include <cstddef>

#include "swept/curve/hermite.h"
#include "swept/math/vec.h"

namespace swept {
namespace {

/// The points with consecutive repeats removed (and, closed, a last point
/// equal to the first).
std::vector<Point3> distinctPoints(Span<const Point3> points, bool closed) {
    std::vector<Point3> q;
    q.reserve(points.size());
    for (const Point3& p : points)
        if (q.empty() || p != q.back()) q.push_back(p);
    if (closed && q.size() > 1 && q.back() == q.front()) q.pop_back();
    return q;
}

/// |d|, scaled first so that its square cannot overflow (chords beyond 1e154)
/// or underflow (below 1e-154).
double chordLength(const Vec3& d) {
    const double scale = maxAbs(d);
    return scale == 0.0 ? 0.0 : scale * glm::length(d / scale);
}

/// Δ = |b - a|^alpha for a != b.
double knotInterval(const Point3& a, const Point3& b, CatmullRomParam param) {
    switch (param) {
        case CatmullRomParam::Uniform:
            return 1.0;
        case CatmullRomParam::Chordal:
            return chordLength(b - a);
        case CatmullRomParam::Centripetal:
            break;
    }
    return std::sqrt(chordLength(b - a));
}

/// Knot intervals Δ_i between q_i and q_{i+1}, wrapping once if closed.
std::vector<double> knotIntervals(const std::vector<Point3>& q, CatmullRomParam param, bool closed) {
    const std::size_t n = q.size();
    std::vector<double> h;
    h.reserve(n);
    for (std::size_t i = 0; i + 1 < n; ++i) h.push_back(knotInterval(q[i], q[i + 1], param));
    if (closed) h.push_back(knotInterval(q[n - 1], q[0], param));
    return h;
}

/// The Barry–Goldman tangent at P_i from the chords d0 = P_i - P_{i-1},
/// d1 = P_{i+1} - P_i and their knot intervals a, b, in the weighted form
/// that avoids forming P_{i+1} - P_{i-1}.
Vec3 catmullRomTangent(const Vec3& d0, const Vec3& d1, double a, double b) {
    return (b / (a * (a + b))) * d0 + (a / (b * (a + b))) * d1;
}

bool enoughPoints(std::size_t n, bool closed) { return closed ? n >= 3 : n >= 2; }

}  // namespace

std::vector<double> catmullRomKnots(Span<const Point3> points, CatmullRomParam param, bool closed) {
    const std::vector<Point3> q = distinctPoints(points, closed);
    if (q.size() < 2) return {};
    const std::vector<double> h = knotIntervals(q, param, closed);
    std::vector<double> t(h.size() + 1, 0.0);
    for (std::size_t i = 0; i < h.size(); ++i) t[i + 1] = t[i] + h[i];
    return t;
}

std::optional<PiecewiseCubic> catmullRomSpline(Span<const Point3> points, CatmullRomParam param, bool closed) {
    const std::vector<Point3> q = distinctPoints(points, closed);
    const std::size_t n = q.size();
    if (!enoughPoints(n, closed)) return std::nullopt;
    const std::vector<double> h = knotIntervals(q, param, closed);

    // Tangents dC/dt at the distinct points.
    std::vector<Vec3> m(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (!closed && i == 0) {
            m[i] = (q[1] - q[0]) / h[0];  // reflected phantom point P_{-1} = 2 P_0 - P_1
        } else if (!closed && i == n - 1) {
            m[i] = (q[n - 1] - q[n - 2]) / h[n - 2];  // phantom P_n = 2 P_{n-1} - P_{n-2}
        } else {
            const std::size_t prev = (i + n - 1) % n, next = (i + 1) % n;
            m[i] = catmullRomTangent(q[i] - q[prev], q[next] - q[i], h[prev], h[i]);
        }
    }

    // Hermite pieces with the tangents scaled to each piece's knot interval
    // (d/du = Δ_k d/dt). The intervals are used as they are, never as
    // differences of summed knots: beside a chord of 1e29 a chord of 0.3
    // vanishes from the sum, and its piece would have no length.
    PiecewiseCubic curve;
    curve.pieces.reserve(h.size());
    for (std::size_t k = 0; k < h.size(); ++k) {
        const std::size_t next = (k + 1) % n;  // closed: the last piece returns to q_0
        curve.pieces.push_back(CubicHermite<Point3>{q[k], h[k] * m[k], q[next], h[k] * m[next]}.toBezier());
    }
    return curve;
}

}  // namespace swept
