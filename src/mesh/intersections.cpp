#include "swept/mesh/intersections.h"

#include <cstdio>
#include <string>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace swept {

namespace {

using Triangle = std::array<Point3, 3>;

// ---------------------------------------------------------------------------
// Exact signs of determinants (Shewchuk, "Adaptive Precision Floating-Point
// Arithmetic and Fast Robust Geometric Predicates", 1997): a double estimate
// with an error bound, and when that cannot decide, the determinant summed
// exactly as a floating-point expansion.

/// x + y == a + b exactly, x = fl(a + b) (Knuth's two-sum).
void twoSum(double a, double b, double& x, double& y) {
    x = a + b;
    const double bVirtual = x - a;
    const double aVirtual = x - bVirtual;
    y = (a - aVirtual) + (b - bVirtual);
}

/// x + y == a · b exactly, x = fl(a · b) (exact unless it underflows).
void twoProduct(double a, double b, double& x, double& y) {
    x = a * b;
    y = std::fma(a, b, -x);
}

/// A sum of doubles kept exact: nonoverlapping components of increasing
/// magnitude, no zeros (Shewchuk's Grow-Expansion with zero elimination), so
/// that the largest component has the sign of the sum.
class Expansion {
public:
    void add(double b) {
        if (b == 0.0) return;
        std::size_t out = 0;
        double q = b;
        for (std::size_t i = 0; i < c_.size(); ++i) {
            double x, y;
            twoSum(q, c_[i], x, y);
            q = x;
            if (y != 0.0) c_[out++] = y;
        }
        c_.resize(out);
        if (q != 0.0) c_.push_back(q);
    }
    /// Adds sign · x · y · z exactly, each factor an unevaluated sum hi + lo.
    void addProduct(double sign, const double x[2], const double y[2], const double z[2]) {
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) {
                if (x[i] == 0.0 || y[j] == 0.0) continue;
                double p, e;
                twoProduct(sign * x[i], y[j], p, e);
                for (int k = 0; k < 2; ++k) {
                    if (z[k] == 0.0) continue;
                    double h, l;
                    twoProduct(p, z[k], h, l);
                    add(l);
                    add(h);
                    twoProduct(e, z[k], h, l);
                    add(l);
                    add(h);
                }
            }
    }
    void addProduct(double sign, const double x[2], const double y[2]) {
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) {
                double h, l;
                twoProduct(sign * x[i], y[j], h, l);
                add(l);
                add(h);
            }
    }
    [[nodiscard]] int sign() const noexcept { return c_.empty() ? 0 : (c_.back() > 0.0 ? 1 : -1); }

private:
    std::vector<double> c_;
};

/// b - a as hi + lo exactly.
void twoDiff(double b, double a, double out[2]) { twoSum(b, -a, out[0], out[1]); }

/// The sign of det[b - a, c - a, d - a] = (d - a) · ((b - a) × (c - a)): > 0
/// when d lies on the side of the plane that (b - a) × (c - a) points to.
int orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
    const Vec3 u = b - a, v = c - a, w = d - a;
    const double m0 = v.y * w.z, m1 = v.z * w.y, m2 = v.z * w.x, m3 = v.x * w.z, m4 = v.x * w.y, m5 = v.y * w.x;
    const double det = u.x * (m0 - m1) + u.y * (m2 - m3) + u.z * (m4 - m5);
    const double permanent = std::abs(u.x) * (std::abs(m0) + std::abs(m1)) +
                             std::abs(u.y) * (std::abs(m2) + std::abs(m3)) +
                             std::abs(u.z) * (std::abs(m4) + std::abs(m5));
    // Shewchuk's bound for this evaluation is (7ε + 56ε²)·permanent, ε = 2^-53
    // (7.8e-16); 1e-15 leaves room.
    const double bound = 1e-15 * permanent;
    if (det > bound) return 1;
    if (det < -bound) return -1;
    if (permanent == 0.0) return 0;  // every product has an exactly zero factor
    double ux[2], uy[2], uz[2], vx[2], vy[2], vz[2], wx[2], wy[2], wz[2];
    twoDiff(b.x, a.x, ux), twoDiff(b.y, a.y, uy), twoDiff(b.z, a.z, uz);
    twoDiff(c.x, a.x, vx), twoDiff(c.y, a.y, vy), twoDiff(c.z, a.z, vz);
    twoDiff(d.x, a.x, wx), twoDiff(d.y, a.y, wy), twoDiff(d.z, a.z, wz);
    Expansion e;
    e.addProduct(1.0, ux, vy, wz);
    e.addProduct(-1.0, ux, vz, wy);
    e.addProduct(1.0, uy, vz, wx);
    e.addProduct(-1.0, uy, vx, wz);
    e.addProduct(1.0, uz, vx, wy);
    e.addProduct(-1.0, uz, vy, wx);
    return e.sign();
}

/// The sign of (b - a) × (c - a) in the plane: > 0 when a, b, c turn
/// counter-clockwise.
int orient2d(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    const double l = (b.x - a.x) * (c.y - a.y), r = (b.y - a.y) * (c.x - a.x);
    const double det = l - r;
    // Shewchuk's bound: (3ε + 16ε²)·(|l| + |r|) = 3.3e-16·(|l| + |r|).
    const double bound = 5e-16 * (std::abs(l) + std::abs(r));
    if (det > bound) return 1;
    if (det < -bound) return -1;
    if (l == 0.0 && r == 0.0) return 0;
    double ux[2], uy[2], vx[2], vy[2];
    twoDiff(b.x, a.x, ux), twoDiff(b.y, a.y, uy);
    twoDiff(c.x, a.x, vx), twoDiff(c.y, a.y, vy);
    Expansion e;
    e.addProduct(1.0, ux, vy);
    e.addProduct(-1.0, uy, vx);
    return e.sign();
}

// ---------------------------------------------------------------------------
// Coplanar tests: in the plane of coordinates left when one axis is dropped,
// an axis along which the triangle of reference projects without
// degenerating (so the projection is an affine bijection of its plane and
// keeps every orientation of points in it).

glm::dvec2 project(const Point3& p, int axis) {
    switch (axis) {
        case 0:
            return {p.y, p.z};
        case 1:
            return {p.z, p.x};
        default:
            return {p.x, p.y};
    }
}

/// An axis along which t projects to a proper triangle, or -1 when there is
/// none (its corners coincide or are collinear). Tried in order of the
/// normal's largest component.
int projectionAxis(const Triangle& t) {
    const Vec3 n = glm::abs(glm::cross(t[1] - t[0], t[2] - t[0]));
    std::array<int, 3> axes = {0, 1, 2};
    std::sort(axes.begin(), axes.end(), [&](int i, int j) { return n[i] > n[j]; });
    for (const int axis : axes)
        if (orient2d(project(t[0], axis), project(t[1], axis), project(t[2], axis)) != 0) return axis;
    return -1;
}

bool between(double x, double a, double b) { return std::min(a, b) <= x && x <= std::max(a, b); }

/// Whether r, known to lie on the line pq, lies on the closed segment.
bool onSegment(const glm::dvec2& p, const glm::dvec2& q, const glm::dvec2& r) {
    return between(r.x, p.x, q.x) && between(r.y, p.y, q.y);
}

/// Whether p lies in the closed triangle abc (a proper triangle).
bool insideTriangle(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    const int o0 = orient2d(a, b, p), o1 = orient2d(b, c, p), o2 = orient2d(c, a, p);
    return !((o0 > 0 || o1 > 0 || o2 > 0) && (o0 < 0 || o1 < 0 || o2 < 0));
}

/// Whether the closed segments pq and rs of the plane meet; when they do
/// and `where` is given, the points where they meet (a crossing, or the
/// endpoints on the other segment) go into it, mapped back to space as the
/// same combinations of P, Q, R, S.
bool segmentsMeet(const glm::dvec2& p, const glm::dvec2& q, const glm::dvec2& r, const glm::dvec2& s, const Point3& P,
                  const Point3& Q, const Point3& R, const Point3& S, Box3* where) {
    const int o0 = orient2d(p, q, r), o1 = orient2d(p, q, s), o2 = orient2d(r, s, p), o3 = orient2d(r, s, q);
    if (o0 * o1 < 0 && o2 * o3 < 0) {
        if (where) {
            const glm::dvec2 d = q - p, e = s - r;
            const double den = d.x * e.y - d.y * e.x;
            const double t = den != 0.0 ? std::clamp(((r.x - p.x) * e.y - (r.y - p.y) * e.x) / den, 0.0, 1.0) : 0.0;
            where->include(P + t * (Q - P));
        }
        return true;
    }
    // Touching or overlapping: the endpoints that lie on the other segment.
    bool meet = false;
    const auto touch = [&](bool on, const Point3& X) {
        if (!on) return;
        meet = true;
        if (where) where->include(X);
    };
    touch(o0 == 0 && onSegment(p, q, r), R);
    touch(o1 == 0 && onSegment(p, q, s), S);
    touch(o2 == 0 && onSegment(r, s, p), P);
    touch(o3 == 0 && onSegment(r, s, q), Q);
    return meet;
}

// ---------------------------------------------------------------------------
// A segment against a triangle, and triangle pairs.

/// The triangle t with what the tests of segments against it need.
struct Face {
    const Triangle& t;
    int axis = -2;  ///< projectionAxis, found when a coplanar test first needs it
    int projectedAxis() {
        if (axis == -2) axis = projectionAxis(t);
        return axis;
    }
};

/// Whether the closed segment pq meets the closed triangle f; sp and sq are
/// orient3d(f, p) and orient3d(f, q). With `where`, every point where they
/// meet that bounds the intersection goes into it.
bool segmentMeetsTriangle(const Point3& p, const Point3& q, int sp, int sq, Face& f, Box3* where) {
    if ((sp > 0 && sq > 0) || (sp < 0 && sq < 0)) return false;
    const Triangle& t = f.t;
    if (sp == 0 && sq == 0) {
        // In the triangle's plane: an endpoint inside, or a crossing of its edges.
        const int axis = f.projectedAxis();
        const glm::dvec2 p2 = project(p, axis), q2 = project(q, axis);
        const std::array<glm::dvec2, 3> c = {project(t[0], axis), project(t[1], axis), project(t[2], axis)};
        bool meet = false;
        if (insideTriangle(p2, c[0], c[1], c[2])) {
            if (!where) return true;
            meet = true;
            where->include(p);
        }
        if (insideTriangle(q2, c[0], c[1], c[2])) {
            if (!where) return true;
            meet = true;
            where->include(q);
        }
        for (int k = 0; k < 3; ++k) {
            const int l = (k + 1) % 3;
            if (segmentsMeet(p2, q2, c[k], c[l], p, q, t[k], t[l], where)) {
                if (!where) return true;
                meet = true;
            }
        }
        return meet;
    }
    // The segment crosses (or ends on) the plane at one point X: X is in the
    // triangle when the line pq passes no edge on the outside, that is when
    // orient3d(p, q, a, b), (p, q, b, c), (p, q, c, a) have no opposite signs.
    const int o0 = orient3d(p, q, t[0], t[1]), o1 = orient3d(p, q, t[1], t[2]), o2 = orient3d(p, q, t[2], t[0]);
    if ((o0 > 0 || o1 > 0 || o2 > 0) && (o0 < 0 || o1 < 0 || o2 < 0)) return false;
    if (where) {
        if (sp == 0) {
            where->include(p);
        } else if (sq == 0) {
            where->include(q);
        } else {
            const Vec3 n = glm::cross(t[1] - t[0], t[2] - t[0]);
            const double den = glm::dot(n, q - p);
            const double s = den != 0.0 ? std::clamp(glm::dot(n, t[0] - p) / den, 0.0, 1.0) : 0.0;
            where->include(p + s * (q - p));
        }
    }
    return true;
}

/// trianglesIntersect for two proper triangles; with `where`, the box of
/// their intersection grows by it (when they intersect).
bool properTrianglesIntersect(const Triangle& a, const Triangle& b, Box3* where) {
    // Corners at the same coordinates are shared vertices.
    std::array<int, 3> partnerOfA = {-1, -1, -1}, partnerOfB = {-1, -1, -1};
    int shared = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (a[i] == b[j]) partnerOfA[i] = j, partnerOfB[j] = i, ++shared;
    if (shared == 3) {
        if (where) where->merge({glm::min(glm::min(a[0], a[1]), a[2]), glm::max(glm::max(a[0], a[1]), a[2])});
        return true;
    }

    // Each triangle against the other's plane: when the corners of one that
    // are not shared all lie strictly on one side, the two meet in shared
    // vertices at most.
    std::array<int, 3> sideOfB{}, sideOfA{};
    for (int j = 0; j < 3; ++j) sideOfB[j] = partnerOfB[j] >= 0 ? 0 : orient3d(a[0], a[1], a[2], b[j]);
    auto allOneSide = [](const std::array<int, 3>& side, const std::array<int, 3>& partner) {
        int positive = 0, negative = 0, free = 0;
        for (int k = 0; k < 3; ++k) {
            if (partner[k] >= 0) continue;
            ++free;
            positive += side[k] > 0;
            negative += side[k] < 0;
        }
        return positive == free || negative == free;
    };
    if (allOneSide(sideOfB, partnerOfB)) return false;
    for (int i = 0; i < 3; ++i) sideOfA[i] = partnerOfA[i] >= 0 ? 0 : orient3d(b[0], b[1], b[2], a[i]);
    if (allOneSide(sideOfA, partnerOfA)) return false;

    Face faceA{a}, faceB{b};
    if (shared == 2) {
        // The third corner of b lies in a's plane (or b would have been
        // rejected): coplanar, folded when both third corners lie on the
        // same side of the shared edge.
        std::array<int, 2> edge = {-1, -1};
        int freeA = -1, freeB = -1;
        for (int k = 0; k < 3; ++k) {
            if (partnerOfA[k] < 0)
                freeA = k;
            else
                edge[edge[0] < 0 ? 0 : 1] = k;
            if (partnerOfB[k] < 0) freeB = k;
        }
        const int i0 = edge[0], i1 = edge[1];
        const int axis = faceA.projectedAxis();
        const glm::dvec2 u = project(a[i0], axis), w = project(a[i1], axis);
        const bool folded = orient2d(u, w, project(a[freeA], axis)) * orient2d(u, w, project(b[freeB], axis)) > 0;
        if (folded && where) {
            where->include(a[i0]);
            where->include(a[i1]);
        }
        return folded;
    }
    if (shared == 1) {
        // They meet beyond the shared vertex v exactly when the edge opposite
        // v in one meets the other: a ray from v into both leaves one of
        // them first, through its opposite edge, at a point of the other.
        std::array<int, 2> oppositeA = {-1, -1}, oppositeB = {-1, -1};
        for (int k = 0; k < 3; ++k) {
            if (partnerOfA[k] < 0) oppositeA[oppositeA[0] < 0 ? 0 : 1] = k;
            if (partnerOfB[k] < 0) oppositeB[oppositeB[0] < 0 ? 0 : 1] = k;
        }
        const int i1 = oppositeA[0], i2 = oppositeA[1], j1 = oppositeB[0], j2 = oppositeB[1];
        bool meet = segmentMeetsTriangle(a[i1], a[i2], sideOfA[i1], sideOfA[i2], faceB, where);
        if (meet && !where) return true;
        meet = segmentMeetsTriangle(b[j1], b[j2], sideOfB[j1], sideOfB[j2], faceA, where) || meet;
        if (meet && where) {
            for (int i = 0; i < 3; ++i)
                if (partnerOfA[i] >= 0) where->include(a[i]);
        }
        return meet;
    }
    // Nothing shared: the closed triangles meet exactly when an edge of one
    // meets the other (the ends of the segment where they cross each lie on
    // an edge; two coplanar triangles that overlap have an edge of one
    // inside or across the other).
    bool meet = false;
    for (int k = 0; k < 3; ++k) {
        const int l = (k + 1) % 3;
        if (segmentMeetsTriangle(a[k], a[l], sideOfA[k], sideOfA[l], faceB, where)) {
            if (!where) return true;
            meet = true;
        }
        if (segmentMeetsTriangle(b[k], b[l], sideOfB[k], sideOfB[l], faceA, where)) {
            if (!where) return true;
            meet = true;
        }
    }
    return meet;
}

bool finiteTriangle(const Triangle& t) {
    for (const Point3& p : t)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
    return true;
}

// ---------------------------------------------------------------------------
// The bounding-volume hierarchy of the triangles' boxes.

struct Node {
    Box3 box;
    std::uint32_t first = 0;  ///< leaf: its first item in `order`
    std::uint32_t count = 0;  ///< leaf: its number of items; 0 for an inner node
    std::uint32_t right = 0;  ///< inner node: its second child (the first follows it)
};

constexpr std::uint32_t kLeafSize = 4;

bool overlap(const Box3& a, const Box3& b) {
    return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y && a.lo.z <= b.hi.z &&
           b.lo.z <= a.hi.z;
}

class Hierarchy {
public:
    Hierarchy(const std::vector<Box3>& boxes, std::vector<std::uint32_t> items)
        : boxes_(boxes), order_(std::move(items)) {
        if (order_.empty()) return;
        nodes_.reserve(2 * order_.size() / kLeafSize + 2);
        build(0, static_cast<std::uint32_t>(order_.size()));
    }

    /// Calls visit(g) for every item g whose box overlaps `box`.
    template <class Visit>
    void query(const Box3& box, Visit&& visit) const {
        if (nodes_.empty()) return;
        std::uint32_t stack[96];
        int top = 0;
        stack[top++] = 0;
        while (top > 0) {
            const Node& node = nodes_[stack[--top]];
            if (!overlap(node.box, box)) continue;
            if (node.count > 0) {
                for (std::uint32_t k = node.first; k < node.first + node.count; ++k)
                    if (overlap(boxes_[order_[k]], box)) visit(order_[k]);
            } else {
                stack[top++] = node.right;
                stack[top++] = static_cast<std::uint32_t>(&node - nodes_.data()) + 1;
            }
        }
    }

private:
    // Splits at the median of the box centres along the widest axis of
    // their spread: depth about log2(F / kLeafSize), well within the stack.
    std::uint32_t build(std::uint32_t begin, std::uint32_t end) {
        const auto index = static_cast<std::uint32_t>(nodes_.size());
        nodes_.emplace_back();
        Box3 box, centres;
        for (std::uint32_t k = begin; k < end; ++k) {
            box.merge(boxes_[order_[k]]);
            centres.include(boxes_[order_[k]].center());
        }
        nodes_[index].box = box;
        if (end - begin <= kLeafSize) {
            nodes_[index].first = begin;
            nodes_[index].count = end - begin;
            return index;
        }
        const Vec3 spread = centres.extent();
        const int axis = spread.x >= spread.y && spread.x >= spread.z ? 0 : (spread.y >= spread.z ? 1 : 2);
        const std::uint32_t mid = begin + (end - begin) / 2;
        std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                         [&](std::uint32_t f, std::uint32_t g) {
                             return boxes_[f].lo[axis] + boxes_[f].hi[axis] < boxes_[g].lo[axis] + boxes_[g].hi[axis];
                         });
        build(begin, mid);
        const std::uint32_t right = build(mid, end);
        nodes_[index].right = right;
        return index;
    }

    const std::vector<Box3>& boxes_;
    std::vector<std::uint32_t> order_;
    std::vector<Node> nodes_;
};

}  // namespace

bool degenerateTriangle(const std::array<Point3, 3>& t) { return !finiteTriangle(t) || projectionAxis(t) < 0; }

bool trianglesIntersect(const std::array<Point3, 3>& a, const std::array<Point3, 3>& b) {
    if (degenerateTriangle(a) || degenerateTriangle(b)) return false;
    return properTrianglesIntersect(a, b, nullptr);
}

template <class Real>
MeshIntersections findSelfIntersections(const BasicMesh<Real>& mesh, std::size_t maxPairsReported) {
    MeshIntersections result;
    const std::size_t triangles = mesh.triangleCount();
    const std::size_t vertices = mesh.positions.size();
    auto corners = [&](std::size_t f) {
        return Triangle{Point3(mesh.positions[mesh.indices[3 * f]]), Point3(mesh.positions[mesh.indices[3 * f + 1]]),
                        Point3(mesh.positions[mesh.indices[3 * f + 2]])};
    };

    // The boxes of the proper triangles; the others are skipped.
    std::vector<Box3> boxes(triangles);
    std::vector<std::uint32_t> proper;
    proper.reserve(triangles);
    for (std::size_t f = 0; f < triangles; ++f) {
        if (mesh.indices[3 * f] >= vertices || mesh.indices[3 * f + 1] >= vertices ||
            mesh.indices[3 * f + 2] >= vertices) {
            ++result.skipped;
            continue;
        }
        const Triangle t = corners(f);
        if (degenerateTriangle(t)) {
            ++result.skipped;
            continue;
        }
        for (const Point3& p : t) boxes[f].include(p);
        proper.push_back(static_cast<std::uint32_t>(f));
    }

    // Each proper triangle against those after it whose boxes overlap its own.
    const Hierarchy hierarchy(boxes, proper);
    std::vector<std::uint32_t> hits;
    for (const std::uint32_t f : proper) {
        const Triangle a = corners(f);
        hits.clear();
        hierarchy.query(boxes[f], [&](std::uint32_t g) {
            if (g > f && properTrianglesIntersect(a, corners(g), nullptr)) hits.push_back(g);
        });
        if (hits.empty()) continue;
        std::sort(hits.begin(), hits.end());
        result.pairs += hits.size();
        for (const std::uint32_t g : hits) {
            properTrianglesIntersect(a, corners(g), &result.where);
            if (result.examples.size() < maxPairsReported) result.examples.push_back({f, g});
        }
    }
    return result;
}

template MeshIntersections findSelfIntersections<float>(const BasicMesh<float>&, std::size_t);
template MeshIntersections findSelfIntersections<double>(const BasicMesh<double>&, std::size_t);

void judgeIntersections(const MeshIntersections& x, bool expectClosed, MeshVerdict& verdict) {
    if (!x.intersects()) return;
    const auto number = [](double v) {
        char text[32];
        std::snprintf(text, sizeof text, "%.6g", v);
        return std::string(text);
    };
    const std::string what = "it passes through itself: " + std::to_string(x.pairs) +
                             (x.pairs == 1 ? " pair" : " pairs") + " of triangles intersect, within (" +
                             number(x.where.lo.x) + ", " + number(x.where.lo.y) + ", " + number(x.where.lo.z) +
                             ") to (" + number(x.where.hi.x) + ", " + number(x.where.hi.y) + ", " +
                             number(x.where.hi.z) + ")";
    if (expectClosed) {
        verdict.ok = false;
        verdict.failures.push_back(what);
    } else {
        verdict.warnings.push_back(what);
    }
}

}  // namespace swept
