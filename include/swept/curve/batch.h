// A curve and its derivatives at many parameters in one call: what a
// caller with an array of parameters (the Python module, a benchmark)
// hands over at once instead of calling evalAt per sample.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "swept/curve/bezier_chain.h"
#include "swept/curve/bspline.h"
#include "swept/curve/curve.h"
#include "swept/curve/nurbs.h"
#include "swept/curve/piecewise_cubic.h"
#include "swept/math/span.h"
#include "swept/math/vec.h"

namespace swept {

/// Writes C(u_i) and, up to `order` (0, 1 or 2), C'(u_i) and C''(u_i) for
/// every parameter, each vector as `dims` (2 or 3) doubles: derivative k of
/// sample i starts at out[(k n + i) dims], n = u.size(), so `out` holds
/// (order + 1) n dims doubles. A 2D caller takes x and y and leaves out z.
/// Parameters are clamped to the domain as evalAt does (the caller checks
/// them if it must refuse those outside). B-splines and NURBS find the knot
/// span once per parameter for all orders (evalWithDerivatives); a BSpline,
/// a Nurbs, a BezierChain and a PiecewiseCubic take the vectorized overloads below instead; other
/// curves use the protocol's evalAt, derivativeAt and secondDerivativeAt.
template <class C>
void evaluateBatch(const C& c, Span<const double> u, int order, int dims, double* out) noexcept {
    const std::size_t n = u.size();
    const std::size_t d = static_cast<std::size_t>(dims);
    auto put = [&](int k, std::size_t i, const Vec3& v) {
        double* p = out + (static_cast<std::size_t>(k) * n + i) * d;
        for (std::size_t j = 0; j < d; ++j) p[j] = v[static_cast<int>(j)];
    };
    for (std::size_t i = 0; i < n; ++i) {
        if constexpr (std::is_same_v<C, BSpline> || std::is_same_v<C, Nurbs>) {
            if (order > 0) {
                const Jet jet = evalWithDerivatives(c, u[i]);  // clamps u itself
                put(0, i, jet.position);
                put(1, i, jet.d1);
                if (order > 1) put(2, i, jet.d2);
                continue;
            }
        }
        put(0, i, evalAt(c, u[i]));
        if (order > 0) put(1, i, derivativeAt(c, u[i]));
        if (order > 1) put(2, i, secondDerivativeAt(c, u[i]));
    }
}

// ---------------------------------------------------------------------------
// The vectorized path for piecewise cubics (uniformCubicBSpline,
// piecewiseBezier, Catmull-Rom and natural splines), compiled for the x86
// instruction sets Highway has (SSSE3, SSE4, AVX2, AVX-512) and a one-lane
// baseline that any x86-64 runs, and picked at run time.

/// Where a batch writes its results, for n = u.size() parameters, `dims`
/// coordinates (2 or 3) and derivatives k = 0 .. order:
enum class BatchLayout {
    /// evaluateBatch's layout: coordinate j of derivative k of sample i at
    /// out[(k n + i) dims + j] (one vector after another).
    Interleaved,
    /// Structure of arrays: coordinate j of derivative k of sample i at
    /// out[(k dims + j) n + i] (one array per coordinate and derivative).
    Planar,
};

/// What a batch computes and how it is laid out.
struct BatchOptions {
    int order = 0;  ///< highest derivative written: 0, 1 or 2
    int dims = 3;   ///< coordinates per vector: 2 (x, y) or 3
    BatchLayout layout = BatchLayout::Interleaved;
    /// The parameters are sorted ascending (NaN nowhere): the piece is found
    /// by walking forward, and a run of vectors of samples on one piece is
    /// evaluated with its coefficients broadcast once. Without it each
    /// vector of samples is located alone: one piece for all its lanes is
    /// broadcast, else the coefficients are gathered lane by lane. With
    /// unsorted parameters and this set, the values are unspecified (memory
    /// is still safe).
    bool ascending = false;
};

/// The power form (curve/cubic_polynomial.h) of every piece of a
/// PiecewiseCubic with the products its derivatives use, in the layout the
/// batch kernel reads: built once, evaluated in as many batches as wanted.
struct PiecewisePowerForm {
    /// Doubles per piece: 3 coordinates times c0, c1, c2, c3, 2 c2, 3 c3.
    static constexpr std::size_t kStride = 18;
    std::size_t pieceCount = 0;
    /// Coefficient m (0..5, in the order above) of coordinate j of piece k at
    /// coefficients[k kStride + 6 j + m], where c = toPolynomial(pieces[k]).
    std::vector<double> coefficients;
};

/// The power form of every piece of `c` (toPolynomial), with 2 c2 and 3 c3.
[[nodiscard]] PiecewisePowerForm powerFormOf(const PiecewiseCubic& c);

/// For every parameter u_i, with the piece k and local t of
/// PiecewiseCubic::locate(u_i) (u clamped to [0, pieceCount], an interior
/// joint taking the following piece, NaN taken as 0) and the power form
/// c = toPolynomial(piece k):
///   order 0:  C(u_i)   = c0 + t (c1 + t (c2 + t c3)),
///   order 1:  C'(u_i)  = c1 + t (2 c2 + t (3 c3)),
///   order 2:  C''(u_i) = 2 c2 + (6 t) c3,
/// written as `options.layout` says. Each value is bit for bit what
/// CubicPolynomial::eval, derivative and secondDerivative return for that
/// piece and t, on every instruction set: the kernel does the same IEEE
/// multiplications and additions in the same order, never contracted into
/// fused multiply-adds. `out` holds (order + 1) dims n doubles; `c` must
/// have at least one piece.
void evaluateBatch(const PiecewisePowerForm& c, Span<const double> u, const BatchOptions& options,
                   double* out) noexcept;

/// evaluateBatch's contract (interleaved output, parameters in any order)
/// for a PiecewiseCubic, through the vectorized power form above: the values
/// are CubicPolynomial's, which agree with evalAt's de Casteljau evaluation
/// to rounding, not bit for bit. Builds the power form on each call; a
/// caller with many batches builds it once with powerFormOf.
void evaluateBatch(const PiecewiseCubic& c, Span<const double> u, int order, int dims, double* out) noexcept;

/// evaluateBatch's contract for a BSpline, vectorized for orders 1 and 2:
/// consecutive parameters on one knot span (up to 64; sorted parameters
/// make long runs, found by walking forward from span to span) are
/// evaluated together, the basis function derivatives (The NURBS Book,
/// A2.3) computed across them a vector of parameters at a time. Every value
/// is bit for bit evalWithDerivatives' (the same operations in the same
/// order, no fused multiply-adds); order 0 is evalAt's, as before.
void evaluateBatch(const BSpline& c, Span<const double> u, int order, int dims, double* out) noexcept;

/// The same for a NURBS: the homogeneous sums A^(k) and w^(k) and the
/// quotient rule (The NURBS Book, eq. 4.8) across a vector of parameters,
/// bit for bit the NURBS evalWithDerivatives.
void evaluateBatch(const Nurbs& c, Span<const double> u, int order, int dims, double* out) noexcept;

/// The same for a chain of (rational) Bézier pieces: consecutive
/// parameters on one piece (up to 64) through de Casteljau's levels a
/// vector of parameters at a time, bit for bit pieceJet's position and
/// first two derivatives (what eval, derivative and secondDerivative
/// return), for pieces of up to 16 control points; longer ones one
/// parameter at a time through pieceJet.
void evaluateBatch(const BezierChain& c, Span<const double> u, int order, int dims, double* out) noexcept;

/// The instruction sets the batch kernel was compiled for that this CPU
/// runs, best first, by Highway's names: "AVX3" (AVX-512), "AVX2" (with
/// FMA, unused here), "SSE4", "SSSE3" (SSE2-class 128-bit vectors), and
/// last the portable baseline any x86-64 runs: "SCALAR" (one lane), or
/// "EMU128" (portable 128-bit vectors) where the compiler allows it.
[[nodiscard]] std::vector<std::string> batchTargets();

/// The instruction set the batch kernel runs on now (the best one unless
/// useBatchTarget chose another).
[[nodiscard]] std::string batchTarget();

/// For tests and benchmarks: runs the batch kernel on `name`, one of
/// batchTargets(), until the next call; an empty name restores the best.
/// Returns false, changing nothing, for any other name. Process-wide (it
/// sets Highway's supported targets, shared by every Highway user in the
/// process) and not thread-safe.
bool useBatchTarget(std::string_view name);

}  // namespace swept
