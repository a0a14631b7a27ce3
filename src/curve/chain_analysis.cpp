#include "swept/curve/chain_analysis.h"

#include <algorithm>
#include <cmath>

#include "swept/curve/arc_length.h"
#include "swept/curve/bezier_curve.h"
#include "swept/curve/differential.h"
#include "swept/math/binomial.h"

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
        const ArcLengthEstimate piece = arcLengthEstimate(chain, chain.breaks[k], chain.breaks[k + 1], share);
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
        const BezierChain one = single(chain.pieces[k]);
        const CurvatureMax m = maxCurvature(one);
        const Jet3 at = pieceJet(chain, k, m.t);
        // Where the speed is tiny against the piece's size the curvature is
        // only large, not measured: a cusp.
        const double size = std::max(controlExtent(one), 1e-300);
        const double speed = glm::length(at.d1) * (chain.breaks[k + 1] - chain.breaks[k]);
        const bool cusp = speed <= 1e-6 * size;
        if (first || (cusp && !best.cusp) || (cusp == best.cusp && m.curvature > best.curvature)) {
            best = {chain.breaks[k] + m.t * (chain.breaks[k + 1] - chain.breaks[k]), at.position, m.curvature, cusp};
            first = false;
        }
    }
    return best;
}

}  // namespace swept
