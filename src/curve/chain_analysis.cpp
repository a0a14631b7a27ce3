#include "swept/curve/chain_analysis.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include "swept/curve/arc_length.h"
#include "swept/curve/bezier_curve.h"
#include "swept/curve/differential.h"
#include "swept/math/binomial.h"
#include "swept/math/roots.h"

namespace swept {

namespace {

/// Diagonal of the box of every control point.
double controlExtent(const BezierChain& chain) {
    Box3 box;
    for (const BezierPiece& piece : chain.pieces)
        for (const Point3& p : piece.cp) box.include(p);
    return glm::length(box.extent());
}

/// One piece of the chain as a chain of its own on [0, 1].
BezierChain single(const BezierPiece& piece) { return {{piece}, {0.0, 1.0}}; }

/// Bernstein coefficients of the product of two Bernstein polynomials of
/// degrees m and n: (a b)_k = sum_{i+j=k} C(m,i) C(n,j) / C(m+n,k) a_i b_j.
std::vector<double> bernsteinProduct(const std::vector<double>& a, const std::vector<double>& b) {
    const int m = static_cast<int>(a.size()) - 1, n = static_cast<int>(b.size()) - 1;
    std::vector<double> out(a.size() + b.size() - 1, 0.0);
    for (int i = 0; i <= m; ++i)
        for (int j = 0; j <= n; ++j)
            out[i + j] += binomial(m, i) * binomial(n, j) / binomial(m + n, i + j) * a[i] * b[j];
    return out;
}

/// Parameters in (0, 1) where coordinate `axis` of the piece may be extreme.
std::vector<double> criticalParams(const BezierPiece& piece, int axis) {
    const std::size_t n = piece.cp.size() - 1;
    if (n < 2 && !piece.rational()) return {};
    std::vector<double> x(n + 1), w(n + 1, 1.0);
    for (std::size_t i = 0; i <= n; ++i) {
        if (piece.rational()) w[i] = piece.weights[i];
        x[i] = w[i] * piece.cp[i][axis];
    }
    // Derivative coefficients (degree n - 1) of X and W.
    std::vector<double> dx(n), dw(n);
    for (std::size_t i = 0; i < n; ++i) {
        dx[i] = static_cast<double>(n) * (x[i + 1] - x[i]);
        dw[i] = static_cast<double>(n) * (w[i + 1] - w[i]);
    }
    if (!piece.rational()) return bernsteinRoots(dx);
    std::vector<double> numerator = bernsteinProduct(dx, w);
    const std::vector<double> second = bernsteinProduct(x, dw);
    for (std::size_t k = 0; k < numerator.size(); ++k) numerator[k] -= second[k];
    return bernsteinRoots(numerator);
}

/// The highest degree of a rational piece on the exact path (exactPath).
constexpr int kMaxExactRationalDegree = 5;

/// Bernstein coefficients of the derivative of a Bernstein polynomial:
/// n (b_{i+1} - b_i), degree n - 1.
std::vector<double> bernsteinDerivative(const std::vector<double>& b) {
    const std::size_t n = b.size() - 1;
    std::vector<double> d(std::max<std::size_t>(n, 1), 0.0);
    for (std::size_t i = 0; i < n; ++i) d[i] = static_cast<double>(n) * (b[i + 1] - b[i]);
    return d;
}

/// a - b, for Bernstein coefficients of the same degree.
std::vector<double> bernsteinDifference(std::vector<double> a, const std::vector<double>& b) {
    for (std::size_t k = 0; k < a.size(); ++k) a[k] -= b[k];
    return a;
}

/// The value at t of a scalar Bernstein polynomial, by de Casteljau (in
/// place on the stack: the weights of the pieces this is used for number
/// at most kMaxExactRationalDegree + 1).
double bernsteinAt(const std::vector<double>& b, double t) {
    std::array<double, 8> w{};
    assert(b.size() <= w.size());
    std::copy(b.begin(), b.end(), w.begin());
    for (std::size_t m = b.size(); m > 1; --m)
        for (std::size_t i = 0; i + 1 < m; ++i) w[i] += t * (w[i + 1] - w[i]);
    return w[0];
}

/// A vector-valued Bernstein polynomial: its coefficients as the control
/// points of a Bézier curve, so that de Casteljau and the hodograph apply.
using VectorBernstein = BezierCurve<Point3>;

/// One coordinate of a vector polynomial's coefficients.
std::vector<double> coordinate(const VectorBernstein& c, int axis) {
    std::vector<double> out(c.cp.size());
    for (std::size_t i = 0; i < c.cp.size(); ++i) out[i] = c.cp[i][axis];
    return out;
}

/// The vector polynomial a times the scalar one s.
VectorBernstein times(const VectorBernstein& a, const std::vector<double>& s) {
    const std::vector<double> x = bernsteinProduct(coordinate(a, 0), s), y = bernsteinProduct(coordinate(a, 1), s),
                              z = bernsteinProduct(coordinate(a, 2), s);
    VectorBernstein out;
    out.cp.resize(x.size());
    for (std::size_t k = 0; k < x.size(); ++k) out.cp[k] = Point3(x[k], y[k], z[k]);
    return out;
}

/// |a|^2, a Bernstein polynomial of twice a's degree.
std::vector<double> squaredLength(const VectorBernstein& a) {
    std::vector<double> sum;
    for (int axis = 0; axis < 3; ++axis) {
        const std::vector<double> x = coordinate(a, axis);
        const std::vector<double> xx = bernsteinProduct(x, x);
        if (sum.empty()) sum.assign(xx.size(), 0.0);
        for (std::size_t k = 0; k < xx.size(); ++k) sum[k] += xx[k];
    }
    return sum;
}

/// |a × b|^2, for vector polynomials a and b.
std::vector<double> squaredCross(const VectorBernstein& a, const VectorBernstein& b) {
    std::vector<double> sum;
    for (int axis = 0; axis < 3; ++axis) {
        const int i = (axis + 1) % 3, j = (axis + 2) % 3;
        const std::vector<double> c = bernsteinDifference(bernsteinProduct(coordinate(a, i), coordinate(b, j)),
                                                          bernsteinProduct(coordinate(a, j), coordinate(b, i)));
        const std::vector<double> cc = bernsteinProduct(c, c);
        if (sum.empty()) sum.assign(cc.size(), 0.0);
        for (std::size_t k = 0; k < cc.size(); ++k) sum[k] += cc[k];
    }
    return sum;
}

/// A piece of degree n >= 2, polynomial or rational, in its own parameter
/// t in [0, 1], with what its arc length and curvature need formed once as
/// Bernstein polynomials. Its derivative is C' = A / w^2 with
///     A = H' w - H w'   (H = sum B_i w_i P_i, w = sum B_i w_i),
/// so A = B' and w = 1 for a polynomial piece; then
///     |C'| = |A| / w^2,   κ = |A × A'| w^2 / |A|^3
/// (the terms in A × A vanish from C' × C''). Both measures are invariant
/// under the piece's affine change of parameter, so the chain's breaks do
/// not enter.
///
/// The piece is first moved to its control box's centre and divided by
/// half the box's largest edge (`scale`), and the weights by the largest,
/// so that the products forming |A|^2 and |A × A'|^2 stay near 1 whatever
/// the model's magnitude (a coordinate of 1e300 raised to the fourth power
/// would overflow): lengths of the piece are `scale` times those of the
/// normalised one, curvatures 1/scale times.
struct ExactPiece {
    double scale = 1.0;
    double size = 0.0;  ///< the diagonal of the normalised control box
    bool rational = false;
    VectorBernstein a, da;             ///< A and A'
    std::vector<double> w, dw;         ///< w and w' (rational pieces only)
    std::vector<double> speedSquared;  ///< P = |A|^2

    explicit ExactPiece(const BezierPiece& piece) : rational(piece.rational()) {
        Box3 box;
        for (const Point3& q : piece.cp) box.include(q);
        // Halves first: hi - lo may overflow where both are finite.
        const Point3 half = 0.5 * box.hi - 0.5 * box.lo;
        const double s = std::max({half.x, half.y, half.z});
        scale = s > 0.0 && std::isfinite(s) ? s : 1.0;
        const Point3 centre = (0.5 * box.lo + 0.5 * box.hi) / scale;
        VectorBernstein c{piece.cp};
        Box3 normal;
        for (Point3& q : c.cp) {
            q = q / scale - centre;
            normal.include(q);
        }
        size = glm::length(normal.extent());
        if (rational) {
            const double largest = *std::max_element(piece.weights.begin(), piece.weights.end());
            w = piece.weights;
            for (double& x : w) x /= largest;
            VectorBernstein h = c;
            for (std::size_t i = 0; i < h.cp.size(); ++i) h.cp[i] *= w[i];
            dw = bernsteinDerivative(w);
            a = times(hodograph(h), w);
            const VectorBernstein hdw = times(h, dw);
            for (std::size_t k = 0; k < a.cp.size(); ++k) a.cp[k] -= hdw.cp[k];
        } else {
            a = hodograph(c);
        }
        da = hodograph(a);
        speedSquared = squaredLength(a);
    }

    /// Speed and curvature of the normalised piece.
    [[nodiscard]] double speed(double t) const {
        const double v = rational ? bernsteinAt(w, t) : 1.0;
        return glm::length(evalDeCasteljau(a, t)) / (v * v);
    }
    [[nodiscard]] double curvature(double t) const {
        const double k = swept::curvature(evalDeCasteljau(a, t), evalDeCasteljau(da, t));
        if (!rational) return k;
        const double v = bernsteinAt(w, t);
        return k * v * v;
    }
    /// Where the speed is stationary: the roots in (0, 1) of
    /// (P / w^4)' w^5 = P' w - 4 P w'.
    [[nodiscard]] std::vector<double> speedCritical() const {
        const std::vector<double> dp = bernsteinDerivative(speedSquared);
        if (!rational) return bernsteinRoots(dp);
        std::vector<double> slope = bernsteinProduct(speedSquared, dw);
        for (double& x : slope) x *= 4.0;
        return bernsteinRoots(bernsteinDifference(bernsteinProduct(dp, w), slope));
    }
    /// Where the curvature may be stationary: with N = |A × A'|^2,
    /// κ^2 = N w^4 / P^3, and (κ^2)' P^4 / w^3 = (N' w + 4 N w') P - 3 N w P',
    /// N' P - 3 N P' for a polynomial piece; its roots in (0, 1).
    [[nodiscard]] std::vector<double> curvatureCritical() const {
        const std::vector<double> n = squaredCross(a, da);
        const std::vector<double> dn = bernsteinDerivative(n), dp = bernsteinDerivative(speedSquared);
        if (!rational) {
            std::vector<double> slope = bernsteinProduct(n, dp);
            for (double& x : slope) x *= 3.0;
            return bernsteinRoots(bernsteinDifference(bernsteinProduct(dn, speedSquared), slope));
        }
        std::vector<double> top = bernsteinProduct(dn, w);
        const std::vector<double> rise = bernsteinProduct(n, dw);
        for (std::size_t k = 0; k < top.size(); ++k) top[k] += 4.0 * rise[k];
        top = bernsteinProduct(top, speedSquared);
        std::vector<double> slope = bernsteinProduct(bernsteinProduct(n, w), dp);
        for (double& x : slope) x *= 3.0;
        return bernsteinRoots(bernsteinDifference(top, slope));
    }
};

/// Largest over smallest weight up to which a rational piece takes the
/// exact path: the curvature's numerator holds the weights to the eighth
/// power, which must not underflow (1e-240 at this ratio); beyond, the
/// generic path, which divides the homogeneous point by its weight at
/// every sample, is the one that can.
constexpr double kExactWeightRatio = 1e30;

/// Whether a piece takes the exact path (ExactPiece): degree 2 or more,
/// and, if rational, weights within kExactWeightRatio of each other and a
/// degree of at most 5 (so that the curvature's polynomial, of degree
/// 13n - 9, stays small). Lines and the rest take the generic path of any
/// curve.
bool exactPath(const BezierPiece& piece) {
    if (piece.degree() < 2) return false;
    if (!piece.rational()) return true;
    if (piece.degree() > kMaxExactRationalDegree) return false;
    const auto [lo, hi] = std::minmax_element(piece.weights.begin(), piece.weights.end());
    return *lo > 0.0 && *hi <= kExactWeightRatio * *lo;
}

/// Subdivision steps one piece's arc length may take on the exact path: a
/// smooth piece needs a few dozen, and a piece whose speed changes by many
/// orders of magnitude (extreme weights) that fails to converge stops here,
/// 4 times sooner than the generic bound (detail::kArcLengthMaxSteps).
constexpr long kExactArcLengthSteps = 1L << 14;

/// Pieces of [0, 1] a piece's arc length is integrated on, 8 as in
/// arcLength (curve/arc_length.h), so that the halves-against-whole estimate
/// starts from intervals where it is trustworthy.
constexpr int kArcLengthParts = 8;

/// The arc length of a piece within tol: as arcLength does for any curve,
/// but cut at the exact stationary points of the speed (the roots of a
/// Bernstein polynomial, where arcLength samples C'·C'' and bisects), and
/// with the speed |A(t)| / w(t)^2 from two de Casteljau evaluations of low
/// degree, where the generic path evaluates a full jet of the chain.
ArcLengthEstimate exactArcLength(const ExactPiece& p, double tol) {
    std::vector<double> cuts = p.speedCritical();
    for (int k = 0; k <= kArcLengthParts; ++k) cuts.push_back(static_cast<double>(k) / kArcLengthParts);
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    const auto speed = [&p](double t) { return p.speed(t); };
    const double normalTol = tol / p.scale;
    detail::ArcLengthWork work{kExactArcLengthSteps};
    double length = 0.0;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        const double a = cuts[k], b = cuts[k + 1];
        length += detail::adaptiveArcLength(speed, a, b, detail::gaussSpeedIntegral(speed, a, b), normalTol * (b - a),
                                            0, work);
    }
    length *= p.scale;
    return {length, work.converged && std::isfinite(length)};
}

/// Relative difference within which two curvatures count as equal, so that
/// the first place reaching the largest is reported.
constexpr double kCurvatureTie = 1e-12;

/// Where a piece's curvature peaks, in its own parameter.
struct PieceCurvatureMax {
    double t = 0.0;
    double curvature = 0.0;
    bool cusp = false;
};

/// The largest curvature of a piece, exactly: at one of the roots of
/// curvatureCritical (found by bernsteinRoots) or at an end. Where the
/// speed falls to 1e-6 of the piece's size (the diagonal of its control
/// box) κ is only large, not measured: the slowest such point, a
/// stationary point of the speed or an end, is returned as a cusp.
PieceCurvatureMax exactMaxCurvature(const ExactPiece& p) {
    PieceCurvatureMax best;
    std::vector<double> ends = p.speedCritical();
    ends.push_back(0.0);
    ends.push_back(1.0);
    double slowest = 0.0;
    for (double t : ends) {
        const double v = p.speed(t);
        if (v <= 1e-6 * p.size && (!best.cusp || v < slowest)) {
            best = {t, p.curvature(t) / p.scale, true};
            slowest = v;
        }
    }
    if (best.cusp) return best;

    std::vector<double> candidates = p.curvatureCritical();
    candidates.push_back(0.0);
    candidates.push_back(1.0);
    std::sort(candidates.begin(), candidates.end());
    // The first candidate that reaches the largest value: where the
    // curvature is constant (a circle) the polynomial is rounding noise and
    // its roots are anywhere, and the start is the answer to give.
    best.curvature = -1.0;
    for (double t : candidates) {
        const double k = p.curvature(t);
        if (k > best.curvature * (1 + kCurvatureTie)) best = {t, k, false};
    }
    best.curvature /= p.scale;
    return best;
}

}  // namespace

JointJets jointJets(const BezierChain& chain, std::size_t k) noexcept {
    const std::size_t last = chain.pieceCount() - 1;
    if (k >= chain.pieceCount()) return {pieceJet(chain, last, 1.0), pieceJet(chain, 0, 0.0)};
    return {pieceJet(chain, k - 1, 1.0), pieceJet(chain, k, 0.0)};
}

std::vector<ChainJoint> analyzeJoints(const BezierChain& chain, double tol) {
    std::vector<ChainJoint> out;
    if (chain.pieces.empty()) return out;
    const double scale = controlExtent(chain);
    for (std::size_t k = 1; k < chain.pieceCount(); ++k) {
        const JointJets j = jointJets(chain, k);
        out.push_back({chain.breaks[k], false, classifyJoint(j.left, j.right, tol, scale)});
    }
    const JointJets closing = jointJets(chain, chain.pieceCount());
    if (glm::length(closing.left.position - closing.right.position) <= tol * scale)
        out.push_back({chain.breaks.back(), true, classifyJoint(closing.left, closing.right, tol, scale)});
    return out;
}

double chainArcLength(const BezierChain& chain, double tol) { return chainArcLengthEstimate(chain, tol).length; }

ArcLengthEstimate chainArcLengthEstimate(const BezierChain& chain, double tol) {
    ArcLengthEstimate total;
    const double share = tol / static_cast<double>(std::max<std::size_t>(chain.pieceCount(), 1));
    for (std::size_t k = 0; k < chain.pieceCount(); ++k) {
        // Once a piece has failed the total cannot be claimed, and the rest
        // get one 8-point rule each: a chain of many pieces that each spend
        // the work bound would take as many times as long.
        const double a = chain.breaks[k], b = chain.breaks[k + 1];
        if (!total.converged) {
            total.length +=
                detail::gaussSpeedIntegral([&](double t) { return glm::length(derivativeAt(chain, t)); }, a, b);
            continue;
        }
        const ArcLengthEstimate piece = exactPath(chain.pieces[k]) ? exactArcLength(ExactPiece(chain.pieces[k]), share)
                                                                   : arcLengthEstimate(chain, a, b, share);
        total.length += piece.length;
        total.converged = total.converged && piece.converged;
    }
    return total;
}

Box3 chainBoundingBox(const BezierChain& chain) {
    Box3 box;
    for (std::size_t k = 0; k < chain.pieceCount(); ++k) {
        const BezierPiece& piece = chain.pieces[k];
        box.include(pieceJet(chain, k, 0.0).position);
        box.include(pieceJet(chain, k, 1.0).position);
        for (int axis = 0; axis < 3; ++axis)
            for (double t : criticalParams(piece, axis)) box.include(pieceJet(chain, k, t).position);
    }
    return box;
}

ChainCurvatureMax chainMaxCurvature(const BezierChain& chain) {
    ChainCurvatureMax best;
    bool first = true;
    for (std::size_t k = 0; k < chain.pieceCount(); ++k) {
        PieceCurvatureMax m;
        if (exactPath(chain.pieces[k])) {
            m = exactMaxCurvature(ExactPiece(chain.pieces[k]));
        } else {
            const BezierChain one = single(chain.pieces[k]);
            const double size = std::max(controlExtent(one), 1e-300);
            const CurvatureMax sampled = maxCurvature(one);
            // Where the speed is tiny against the piece's size the curvature
            // is only large, not measured: a cusp.
            m = {sampled.t, sampled.curvature, glm::length(derivativeAt(one, sampled.t)) <= 1e-6 * size};
        }
        const Jet3 at = pieceJet(chain, k, m.t);
        const bool cusp = m.cusp;
        if (first || (cusp && !best.cusp) ||
            (cusp == best.cusp && m.curvature > best.curvature * (1 + kCurvatureTie))) {
            best = {chain.breaks[k] + m.t * (chain.breaks[k + 1] - chain.breaks[k]), at.position, m.curvature, cusp};
            first = false;
        }
    }
    return best;
}

}  // namespace swept
