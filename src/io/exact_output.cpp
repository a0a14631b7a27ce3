#include "exact_output.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "swept/curve/knot_vector.h"
#include "swept/math/number_text.h"

namespace swept::detail {

void appendReal(std::string& out, double v, char exponentMark) {
    assert(std::isfinite(v));
    // The shortest text is digits with an optional point, then an optional
    // e[+-]digits; a point goes where the mantissa ends if it has none.
    const std::string text = shortestText(v);
    const std::size_t e = text.find('e');
    const std::string mantissa = text.substr(0, e);
    out += mantissa;
    if (mantissa.find('.') == std::string::npos) out += '.';
    if (e != std::string::npos) {
        out += exponentMark;
        out.append(text, e + 1, std::string::npos);
    }
}

KnotsWithMultiplicities knotsWithMultiplicities(Span<const double> U) {
    KnotsWithMultiplicities out;
    for (const KnotRun& run : knotRuns(U)) {
        out.knots.push_back(run.value);
        out.multiplicities.push_back(run.multiplicity);
    }
    return out;
}

namespace {

double extentOf(Span<const Point3> points) noexcept {
    double extent = 0.0;
    for (const Point3& p : points) extent = std::max(extent, maxAbs(p));
    return extent;
}

bool near(const Point3& a, const Point3& b, double tolerance) noexcept { return maxAbs(a - b) <= tolerance; }

}  // namespace

bool endsMeet(const Nurbs& curve) {
    const Interval d = curve.domain();
    const double tolerance = 1e-12 * std::max(1.0, extentOf(curve.points));
    return near(curve.eval(d.lo), curve.eval(d.hi), tolerance);
}

bool closesIn(const NurbsSurface& surface, SurfaceDirection direction) {
    const bool alongU = direction == SurfaceDirection::U;
    const Interval closing = alongU ? surface.domainU() : surface.domainV();
    const int q = alongU ? surface.degreeV : surface.degreeU;
    const std::vector<double>& other = alongU ? surface.knotsV : surface.knotsU;
    const std::vector<double> breaks = domainBreakpoints(q, other);
    const double tolerance = 1e-12 * std::max(1.0, extentOf(surface.points));
    auto meets = [&](double t) {
        const Point3 a = alongU ? surface.eval(closing.lo, t) : surface.eval(t, closing.lo);
        const Point3 b = alongU ? surface.eval(closing.hi, t) : surface.eval(t, closing.hi);
        return near(a, b, tolerance);
    };
    for (std::size_t k = 0; k < breaks.size(); ++k) {
        if (!meets(breaks[k])) return false;
        if (k + 1 < breaks.size() && !meets(0.5 * (breaks[k] + breaks[k + 1]))) return false;
    }
    return true;
}

std::optional<Vec3> planeOf(Span<const Point3> points) {
    if (points.size() == 0) return Vec3{0.0, 0.0, 1.0};
    // The plane through the first point, the one farthest from it, and the
    // one farthest from the line through those two.
    const Point3& o = points[0];
    Vec3 a{0.0};
    for (const Point3& p : points)
        if (glm::length(p - o) > glm::length(a)) a = p - o;
    if (a == Vec3(0.0)) return Vec3{0.0, 0.0, 1.0};
    Vec3 n{0.0};
    for (const Point3& p : points) {
        const Vec3 c = glm::cross(a, p - o);
        if (glm::length(c) > glm::length(n)) n = c;
    }
    const double tolerance = 1e-12 * std::max(1.0, extentOf(points));
    if (glm::length(n) <= tolerance * glm::length(a)) {
        // On one line: the plane of the line and the coordinate axis least along it.
        const Vec3 d = glm::normalize(a);
        const Vec3 seed = std::abs(d.z) < 0.9 ? Vec3{0.0, 0.0, 1.0} : Vec3{1.0, 0.0, 0.0};
        return glm::normalize(glm::cross(glm::cross(d, seed), d));
    }
    n = glm::normalize(n);
    for (const Point3& p : points)
        if (std::abs(glm::dot(p - o, n)) > tolerance) return std::nullopt;
    // Exact axis normals for the xy-plane and its kin (2D curves).
    for (int k = 0; k < 3; ++k)
        if (std::abs(n[k]) == 1.0 || (n[(k + 1) % 3] == 0.0 && n[(k + 2) % 3] == 0.0)) {
            Vec3 axis{0.0};
            axis[k] = 1.0;  // the plane's either normal: +z for the xy-plane
            return axis;
        }
    return n;
}

std::vector<double> weightsOf(const NurbsSurface& surface) {
    if (surface.rational()) return surface.weights;
    return std::vector<double>(surface.points.size(), 1.0);
}

}  // namespace swept::detail
