// The vectorized batch evaluation of piecewise cubics (curve/batch.h):
// one kernel written once with Highway's portable vectors, compiled here for
// each x86 instruction set (hwy/foreach_target.h includes this file once per
// target) and picked at run time by HWY_DYNAMIC_DISPATCH, so that a build
// without -march runs on any x86-64 and uses AVX-512 where the CPU has it.
//
// Exactness: every value is the same IEEE multiplications and additions, in
// the same order, as CubicPolynomial's scalar Horner code. This file is
// compiled with -ffp-contract=off (CMakeLists.txt), since GCC otherwise
// fuses a vector multiply and add into an FMA on the AVX2 and AVX-512
// targets, and the kernel never calls MulAdd.

// Targets: Highway's x86 set: the portable baseline (SCALAR, one lane, with
// GCC before 12.3, for GCC bug 106322; EMU128 with later compilers), SSSE3
// (128-bit vectors: what SSE2-class CPUs get), SSE4, AVX2 and AVX3
// (AVX-512F/VL/DQ/BW); on other machines NEON and the baseline. AVX3_DL
// adds nothing for doubles; the scalable SVE and RVV vectors cannot be
// members of the structs used below.
#ifndef HWY_DISABLED_TARGETS
#define HWY_DISABLED_TARGETS (HWY_AVX3_DL | HWY_SVE | HWY_SVE2 | HWY_SVE_256 | HWY_SVE2_128 | HWY_RVV)
#endif

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "swept/curve/batch.h"
#include "swept/curve/bezier_chain.h"
#include "swept/curve/bspline.h"
#include "swept/curve/cubic_polynomial.h"
#include "swept/curve/nurbs.h"
#include "swept/math/binomial.h"
#include "swept/math/interval.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "curve/batch_simd.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#ifndef SWEPT_CURVE_BATCH_SIMD_ONCE
#define SWEPT_CURVE_BATCH_SIMD_ONCE
namespace swept::batch_simd {

/// One call of the kernel: the power form's coefficients (kStride doubles a
/// piece), the parameters and the output.
struct Job {
    const double* coefficients = nullptr;
    std::size_t pieceCount = 0;
    const double* u = nullptr;
    std::size_t n = 0;
    double* out = nullptr;
};

constexpr std::size_t kStride = PiecewisePowerForm::kStride;

/// Parameters a B-spline group holds at most: consecutive parameters on
/// one knot span, evaluated together.
constexpr std::size_t kGroup = 64;

/// One group of a B-spline batch: `count` parameters (clamped to the
/// domain) on the knot span `span`, and where their jets go: value of
/// derivative k (0..2), coordinate j of parameter l at jets[(3 k + j) kGroup + l].
struct SpanGroup {
    const double* knots = nullptr;
    const double* points = nullptr;   // x, y, z of each control point
    const double* weights = nullptr;  // of each control point (NURBS), or null
    int degree = 0;
    std::size_t span = 0;
    const double* u = nullptr;
    std::size_t count = 0;
    double* jets = nullptr;
};

/// Control points a Bézier piece has at most for the vector kernel (degree
/// 15); longer pieces go through pieceJet one parameter at a time.
constexpr std::size_t kMostPiecePoints = 16;

/// One group of a Bézier chain batch: `count` local parameters t of one
/// piece, whose homogeneous control points (w x, w y, w z, w) are h[4 i ..],
/// and where their jets go, as SpanGroup's.
struct PieceGroup {
    const double* h = nullptr;
    std::size_t points = 0;
    bool rational = false;
    double inverseLength = 1.0;  ///< 1 / the piece's parameter length
    const double* t = nullptr;
    std::size_t count = 0;
    double* jets = nullptr;
};

}  // namespace swept::batch_simd
#endif  // SWEPT_CURVE_BATCH_SIMD_ONCE

HWY_BEFORE_NAMESPACE();
namespace swept::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
using batch_simd::Job;
using batch_simd::kStride;
using batch_simd::PieceGroup;
using batch_simd::SpanGroup;
/// Lanes of this target's widest vector of doubles.
constexpr std::size_t kMaxLanes = HWY_MAX_BYTES / sizeof(double);

/// The six power-form coefficients of one coordinate (c0, c1, c2, c3,
/// 2 c2, 3 c3), one lane per sample.
template <class D>
struct Coefficients {
    hn::Vec<D> c0, c1, c2, c3, c2x2, c3x3;
};

/// Position, first and second derivative of one coordinate.
template <class D>
struct Values {
    hn::Vec<D> p, d1, d2;
};

/// One coordinate's coefficients: broadcast from the one piece at `p`, or
/// (kGather) gathered from p + index for each lane.
template <bool kGather, class D, class VI>
HWY_INLINE Coefficients<D> coefficientsAt(D d, const double* HWY_RESTRICT p, VI index) {
    if constexpr (kGather) {
        return {hn::GatherIndex(d, p + 0, index), hn::GatherIndex(d, p + 1, index), hn::GatherIndex(d, p + 2, index),
                hn::GatherIndex(d, p + 3, index), hn::GatherIndex(d, p + 4, index), hn::GatherIndex(d, p + 5, index)};
    } else {
        (void)index;
        return {hn::Set(d, p[0]), hn::Set(d, p[1]), hn::Set(d, p[2]),
                hn::Set(d, p[3]), hn::Set(d, p[4]), hn::Set(d, p[5])};
    }
}

/// Horner's rule on one coordinate, as CubicPolynomial writes it:
/// c0 + t (c1 + t (c2 + t c3)), c1 + t (2 c2 + t (3 c3)), 2 c2 + (6 t) c3.
template <int kOrder, class D>
HWY_INLINE Values<D> valuesOf(hn::Vec<D> t, hn::Vec<D> sixT, const Coefficients<D>& c) {
    Values<D> v;
    v.p = hn::Add(c.c0, hn::Mul(t, hn::Add(c.c1, hn::Mul(t, hn::Add(c.c2, hn::Mul(t, c.c3))))));
    v.d1 = kOrder >= 1 ? hn::Add(c.c1, hn::Mul(t, hn::Add(c.c2x2, hn::Mul(t, c.c3x3)))) : v.p;
    v.d2 = kOrder >= 2 ? hn::Add(c.c2x2, hn::Mul(sixT, c.c3)) : v.p;
    return v;
}

/// Stores derivative `o` of a vector of samples, the first being sample `at`
/// of an output of `count` samples.
template <int kDims, bool kInterleaved, class D>
HWY_INLINE void storeDerivative(D d, hn::Vec<D> x, hn::Vec<D> y, hn::Vec<D> z, int o, double* HWY_RESTRICT dst,
                                std::size_t count, std::size_t at) {
    const std::size_t od = static_cast<std::size_t>(o);
    if constexpr (kInterleaved) {
        double* p = dst + (od * count + at) * kDims;
        if constexpr (kDims == 3) {
            hn::StoreInterleaved3(x, y, z, d, p);
        } else {
            (void)z;
            hn::StoreInterleaved2(x, y, d, p);
        }
    } else {
        hn::StoreU(x, d, dst + (od * kDims + 0) * count + at);
        hn::StoreU(y, d, dst + (od * kDims + 1) * count + at);
        if constexpr (kDims == 3) hn::StoreU(z, d, dst + (od * kDims + 2) * count + at);
    }
}

/// A vector of samples with local parameters t and the coefficients of each
/// coordinate (cz unused in 2D), written as sample `at` of an output of
/// `count` samples.
template <int kDims, int kOrder, bool kInterleaved, class D>
HWY_INLINE void evaluateVector(D d, hn::Vec<D> t, const Coefficients<D>& cx, const Coefficients<D>& cy,
                               const Coefficients<D>& cz, double* HWY_RESTRICT dst, std::size_t count, std::size_t at) {
    const hn::Vec<D> sixT = hn::Mul(hn::Set(d, 6.0), t);
    const Values<D> x = valuesOf<kOrder>(t, sixT, cx);
    const Values<D> y = valuesOf<kOrder>(t, sixT, cy);
    Values<D> z = y;
    if constexpr (kDims == 3) z = valuesOf<kOrder>(t, sixT, cz);
    storeDerivative<kDims, kInterleaved>(d, x.p, y.p, z.p, 0, dst, count, at);
    if constexpr (kOrder >= 1) storeDerivative<kDims, kInterleaved>(d, x.d1, y.d1, z.d1, 1, dst, count, at);
    if constexpr (kOrder >= 2) storeDerivative<kDims, kInterleaved>(d, x.d2, y.d2, z.d2, 2, dst, count, at);
}

/// The local parameter of PiecewiseCubic::locate for each lane: t = u - k
/// with k = floor(u) inside, t = 0 for u <= 0 or NaN, t = 1 at or past the
/// end `hi`; `piece` gets the piece index (as a double) when wanted.
template <class D>
HWY_INLINE hn::Vec<D> localParameter(D d, hn::Vec<D> uv, hn::Vec<D> hi, hn::Vec<D>* piece) {
    const hn::Vec<D> zero = hn::Zero(d);
    const hn::Vec<D> k = hn::Floor(uv);
    const auto below = hn::Not(hn::Gt(uv, zero));
    const auto above = hn::Ge(uv, hi);
    if (piece) *piece = hn::IfThenElse(above, hn::Sub(hi, hn::Set(d, 1.0)), hn::IfThenElse(below, zero, k));
    return hn::IfThenElse(above, hn::Set(d, 1.0), hn::IfThenElse(below, zero, hn::Sub(uv, k)));
}

/// Locates the vector of samples at uu[0 .. lanes) and evaluates it: with
/// the coefficients broadcast when every lane lies on the first lane's
/// piece, else gathered lane by lane.
template <int kDims, int kOrder, bool kInterleaved, class D>
HWY_INLINE void locateAndEvaluate(D d, const Job& job, const double* HWY_RESTRICT uu, double* HWY_RESTRICT dst,
                                  std::size_t count, std::size_t at) {
    using V = hn::Vec<D>;
    const hn::RebindToSigned<D> di;
    V piece;
    const V t = localParameter(d, hn::LoadU(d, uu), hn::Set(d, static_cast<double>(job.pieceCount)), &piece);
    const double first = hn::GetLane(piece);
    if (hn::AllTrue(d, hn::Eq(piece, hn::Set(d, first)))) {
        const double* p = job.coefficients + static_cast<std::size_t>(first) * kStride;
        const auto none = hn::Zero(di);
        evaluateVector<kDims, kOrder, kInterleaved>(d, t, coefficientsAt<false>(d, p, none),
                                                    coefficientsAt<false>(d, p + 6, none),
                                                    coefficientsAt<false>(d, p + 12, none), dst, count, at);
        return;
    }
    const auto index = hn::ConvertTo(di, hn::Mul(piece, hn::Set(d, static_cast<double>(kStride))));  // exact
    const double* p = job.coefficients;
    evaluateVector<kDims, kOrder, kInterleaved>(d, t, coefficientsAt<true>(d, p, index),
                                                coefficientsAt<true>(d, p + 6, index),
                                                coefficientsAt<true>(d, p + 12, index), dst, count, at);
}

/// The piece of sorted parameter u, as a double: floor(u) clamped to
/// [0, pieceCount - 1] by min and max, without branches (a NaN, which the
/// precondition rules out, fails every comparison with it).
HWY_INLINE double sortedPiece(double u, double last) { return std::min(std::max(std::floor(u), 0.0), last); }

/// Sorted parameters: the vectors from sample i on that lie on one piece
/// (their last lane is still on the piece of the first vector's first lane)
/// are evaluated with that piece's coefficients broadcast once; returns the
/// first sample after them (i itself when the vector at i spans pieces).
template <int kDims, int kOrder, bool kInterleaved, class D>
HWY_INLINE std::size_t evaluateRun(D d, const Job& job, std::size_t i) {
    const std::size_t lanes = hn::Lanes(d), n = job.n;
    const double last = static_cast<double>(job.pieceCount - 1);
    const double piece = sortedPiece(job.u[i], last);
    std::size_t end = i;
    while (end + lanes <= n && sortedPiece(job.u[end + lanes - 1], last) == piece) end += lanes;
    if (end == i) return i;
    const double* p = job.coefficients + static_cast<std::size_t>(piece) * kStride;
    const auto none = hn::Zero(hn::RebindToSigned<D>());
    const Coefficients<D> cx = coefficientsAt<false>(d, p, none), cy = coefficientsAt<false>(d, p + 6, none),
                          cz = kDims == 3 ? coefficientsAt<false>(d, p + 12, none) : cy;
    const hn::Vec<D> hi = hn::Set(d, static_cast<double>(job.pieceCount));
    for (; i < end; i += lanes) {
        const hn::Vec<D> t = localParameter(d, hn::LoadU(d, job.u + i), hi, static_cast<hn::Vec<D>*>(nullptr));
        evaluateVector<kDims, kOrder, kInterleaved>(d, t, cx, cy, cz, job.out, n, i);
    }
    return end;
}

/// The jets of one vector of parameters uv on the span of `g`: the NURBS
/// Book's A2.3 (basisDerivativesInto in bspline.cpp) with every lane's own
/// u and the knots broadcast, the same operations in the same order, then
/// C^(k) = sum_j N^(k)_{span-p+j} P_{span-p+j} as evalWithDerivatives adds it;
/// for a NURBS (g.weights) the homogeneous sums A^(k) = sum_j (N^(k)_j w_j) P_j
/// and w^(k) = sum_j N^(k)_j w_j and then C^(k) = (A^(k) - sum_{i=1..k}
/// C(k, i) w^(i) C^(k-i)) / w, as the NURBS evalWithDerivatives does (nurbs.cpp).
template <class D>
HWY_INLINE void spanJets(D d, const SpanGroup& g, hn::Vec<D> uv, double* HWY_RESTRICT jets, std::size_t stride) {
    using V = hn::Vec<D>;
    constexpr int kMax = kMaxBSplineDegree + 1;
    const int p = g.degree;
    const double* U = g.knots;
    const std::size_t span = g.span;
    V ndu[kMax][kMax];
    V left[kMax], right[kMax];
    ndu[0][0] = hn::Set(d, 1.0);
    for (int j = 1; j <= p; ++j) {
        left[j] = hn::Sub(uv, hn::Set(d, U[span + 1 - static_cast<std::size_t>(j)]));
        right[j] = hn::Sub(hn::Set(d, U[span + static_cast<std::size_t>(j)]), uv);
        V saved = hn::Zero(d);
        for (int r = 0; r < j; ++r) {
            ndu[j][r] = hn::Add(right[r + 1], left[j - r]);
            const V temp = hn::Div(ndu[r][j - 1], ndu[j][r]);
            ndu[r][j] = hn::Add(saved, hn::Mul(right[r + 1], temp));
            saved = hn::Mul(left[j - r], temp);
        }
        ndu[j][j] = saved;
    }
    V ders[3][kMax];
    for (int j = 0; j <= p; ++j) {
        ders[0][j] = ndu[j][p];
        ders[1][j] = hn::Zero(d);
        ders[2][j] = hn::Zero(d);
    }
    const int nd = std::min(2, p);
    V a[2][kMax];
    for (int r = 0; r <= p; ++r) {
        int s1 = 0, s2 = 1;
        a[0][0] = hn::Set(d, 1.0);
        for (int k = 1; k <= nd; ++k) {
            V dk = hn::Zero(d);
            const int rk = r - k, pk = p - k;
            if (r >= k) {
                a[s2][0] = hn::Div(a[s1][0], ndu[pk + 1][rk]);
                dk = hn::Mul(a[s2][0], ndu[rk][pk]);
            }
            const int j1 = rk >= -1 ? 1 : -rk;
            const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
            for (int j = j1; j <= j2; ++j) {
                a[s2][j] = hn::Div(hn::Sub(a[s1][j], a[s1][j - 1]), ndu[pk + 1][rk + j]);
                dk = hn::Add(dk, hn::Mul(a[s2][j], ndu[rk + j][pk]));
            }
            if (r <= pk) {
                a[s2][k] = hn::Div(hn::Neg(a[s1][k - 1]), ndu[pk + 1][r]);
                dk = hn::Add(dk, hn::Mul(a[s2][k], ndu[r][pk]));
            }
            ders[k][r] = dk;
            std::swap(s1, s2);
        }
    }
    double factor = p;
    for (int k = 1; k <= nd; ++k) {
        for (int j = 0; j <= p; ++j) ders[k][j] = hn::Mul(ders[k][j], hn::Set(d, factor));
        factor *= (p - k);
    }
    // The sums, from zero as Jet starts.
    const double* P = g.points + (span - static_cast<std::size_t>(p)) * 3;
    if (g.weights) {
        const double* w = g.weights + (span - static_cast<std::size_t>(p));
        V A[3][3], W[3];
        for (int k = 0; k < 3; ++k) {
            for (int c = 0; c < 3; ++c) A[k][c] = hn::Zero(d);
            W[k] = hn::Zero(d);
            for (int j = 0; j <= p; ++j) {
                const V nw = hn::Mul(ders[k][j], hn::Set(d, w[j]));
                for (int c = 0; c < 3; ++c)
                    A[k][c] = hn::Add(A[k][c], hn::Mul(nw, hn::Set(d, P[static_cast<std::size_t>(j) * 3 + c])));
                W[k] = hn::Add(W[k], nw);
            }
        }
        V C[3][3];
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c) {
                V v = A[k][c];
                for (int i = 1; i <= k; ++i)
                    v = hn::Sub(v, hn::Mul(hn::Mul(hn::Set(d, binomial(k, i)), W[i]), C[k - i][c]));
                C[k][c] = hn::Div(v, W[0]);
                hn::StoreU(C[k][c], d, jets + static_cast<std::size_t>(3 * k + c) * stride);
            }
        return;
    }
    for (int k = 0; k < 3; ++k) {
        for (int c = 0; c < 3; ++c) {
            V sum = hn::Zero(d);
            for (int j = 0; j <= p; ++j)
                sum = hn::Add(sum, hn::Mul(ders[k][j], hn::Set(d, P[static_cast<std::size_t>(j) * 3 + c])));
            hn::StoreU(sum, d, jets + static_cast<std::size_t>(3 * k + c) * stride);
        }
    }
}

/// A group's `count` parameters through `jetsOf(d, v, jets, stride)` a
/// vector at a time into jets (kGroup apart per value); the rest, padded
/// with the group's first parameter, through a vector's worth of output.
template <class JetsOf>
HWY_INLINE void groupJets(const double* params, std::size_t count, double* jets, const JetsOf& jetsOf) {
    const hn::ScalableTag<double> d;
    const std::size_t lanes = hn::Lanes(d);
    std::size_t l = 0;
    for (; l + lanes <= count; l += lanes) jetsOf(d, hn::LoadU(d, params + l), jets + l, batch_simd::kGroup);
    if (l == count) return;
    HWY_ALIGN double tail[kMaxLanes];
    HWY_ALIGN double jetTail[9 * kMaxLanes];
    for (std::size_t i = 0; i < lanes; ++i) tail[i] = params[l + i < count ? l + i : 0];
    jetsOf(d, hn::Load(d, tail), jetTail, lanes);
    for (std::size_t r = 0; r < 9; ++r)
        std::memcpy(jets + r * batch_simd::kGroup + l, jetTail + r * lanes, (count - l) * sizeof(double));
}

/// The entry point of each target for a B-spline group (SpanGroup).
void evaluateSpanGroup(const SpanGroup& g) {
    groupJets(g.u, g.count, g.jets,
              [&](auto d, auto v, double* jets, std::size_t stride) { spanJets(d, g, v, jets, stride); });
}

/// A vector of local parameters t of one Bézier piece: pieceJet's de
/// Casteljau levels on the homogeneous points, the same operations in the
/// same order (s = 1 - t; s q_i + t q_{i+1}; A' = n Δb, A'' = n (n - 1) Δ²b;
/// C = A / w and Leibniz's rule; then the derivatives by 1/h, 1/h²).
template <class D>
HWY_INLINE void pieceJets(D d, const PieceGroup& g, hn::Vec<D> tv, double* HWY_RESTRICT jets, std::size_t stride) {
    using V = hn::Vec<D>;
    const std::size_t n = g.points - 1;
    V q[batch_simd::kMostPiecePoints][4];
    for (std::size_t i = 0; i <= n; ++i)
        for (int c = 0; c < 4; ++c) q[i][c] = hn::Set(d, g.h[4 * i + static_cast<std::size_t>(c)]);
    V level1[2][4], level2[3][4];
    for (int c = 0; c < 4; ++c) {
        for (auto& l : level1) l[c] = hn::Zero(d);
        for (auto& l : level2) l[c] = hn::Zero(d);
    }
    const auto snapshot = [&](std::size_t level) {
        const std::size_t j = n - level;
        for (int c = 0; c < 4; ++c) {
            if (j == 2)
                for (std::size_t i = 0; i < 3; ++i) level2[i][c] = q[i][c];
            if (j == 1)
                for (std::size_t i = 0; i < 2; ++i) level1[i][c] = q[i][c];
        }
    };
    if (n <= 3) snapshot(0);
    const V s = hn::Sub(hn::Set(d, 1.0), tv);
    for (std::size_t r = 1; r <= n; ++r) {
        for (std::size_t i = 0; i + r <= n; ++i)
            for (int c = 0; c < 4; ++c) q[i][c] = hn::Add(hn::Mul(s, q[i][c]), hn::Mul(tv, q[i + 1][c]));
        if (n - r <= 3 && n - r >= 1) snapshot(r);
    }
    const double dn = static_cast<double>(n);
    V a[3][4];
    for (int c = 0; c < 4; ++c) {
        a[0][c] = q[0][c];
        a[1][c] = n >= 1 ? hn::Mul(hn::Set(d, dn), hn::Sub(level1[1][c], level1[0][c])) : hn::Zero(d);
        a[2][c] = n >= 2 ? hn::Mul(hn::Set(d, dn * (dn - 1.0)),
                                   hn::Add(hn::Sub(level2[2][c], hn::Mul(hn::Set(d, 2.0), level2[1][c])), level2[0][c]))
                         : hn::Zero(d);
    }
    V C[3][3];
    for (int c = 0; c < 3; ++c) {
        if (!g.rational) {
            C[0][c] = a[0][c];
            C[1][c] = a[1][c];
            C[2][c] = a[2][c];
            continue;
        }
        const V w = a[0][3];
        C[0][c] = hn::Div(a[0][c], w);
        C[1][c] = hn::Div(hn::Sub(a[1][c], hn::Mul(a[1][3], C[0][c])), w);
        C[2][c] = hn::Div(
            hn::Sub(hn::Sub(a[2][c], hn::Mul(hn::Mul(hn::Set(d, 2.0), a[1][3]), C[1][c])), hn::Mul(a[2][3], C[0][c])),
            w);
    }
    const V inv = hn::Set(d, g.inverseLength), inv2 = hn::Set(d, g.inverseLength * g.inverseLength);
    for (int c = 0; c < 3; ++c) {
        hn::StoreU(C[0][c], d, jets + static_cast<std::size_t>(c) * stride);
        hn::StoreU(hn::Mul(C[1][c], inv), d, jets + static_cast<std::size_t>(3 + c) * stride);
        hn::StoreU(hn::Mul(C[2][c], inv2), d, jets + static_cast<std::size_t>(6 + c) * stride);
    }
}

/// The entry point of each target for a Bézier piece's group (PieceGroup).
void evaluatePieceGroup(const PieceGroup& g) {
    groupJets(g.t, g.count, g.jets,
              [&](auto d, auto v, double* jets, std::size_t stride) { pieceJets(d, g, v, jets, stride); });
}

/// Every sample of `job`, a vector of samples at a time; the output layout,
/// the dimension, the highest derivative and whether the parameters are
/// sorted are template arguments, so that the loop has no branch on them.
template <int kDims, int kOrder, bool kInterleaved, bool kAscending>
HWY_NOINLINE void evaluateBlocks(const Job& request) {
    const Job job = request;  // a local copy, which the stores through job.out cannot alias
    const hn::ScalableTag<double> d;
    const std::size_t lanes = hn::Lanes(d);
    assert(lanes <= kMaxLanes);
    const std::size_t n = job.n;
    std::size_t i = 0;
    while (i + lanes <= n) {
        if constexpr (kAscending) {
            // Walk forward: a run of vectors on one piece, else the one
            // vector that spans two.
            const std::size_t next = evaluateRun<kDims, kOrder, kInterleaved>(d, job, i);
            if (next != i) {
                i = next;
                continue;
            }
        }
        locateAndEvaluate<kDims, kOrder, kInterleaved>(d, job, job.u + i, job.out, n, i);
        i += lanes;
    }
    if (i == n) return;

    // The tail: the last parameters, padded with the last one (so that they
    // stay sorted), into a vector's worth of output, then copied.
    const std::size_t rest = n - i;
    HWY_ALIGN double uTail[kMaxLanes];
    HWY_ALIGN double outTail[3 * 3 * kMaxLanes];
    for (std::size_t l = 0; l < lanes; ++l) uTail[l] = job.u[l < rest ? i + l : n - 1];
    locateAndEvaluate<kDims, kOrder, kInterleaved>(d, job, uTail, outTail, lanes, 0);
    for (int o = 0; o <= kOrder; ++o) {
        if constexpr (kInterleaved) {
            std::memcpy(job.out + (static_cast<std::size_t>(o) * n + i) * kDims,
                        outTail + static_cast<std::size_t>(o) * lanes * kDims, rest * kDims * sizeof(double));
        } else {
            for (int j = 0; j < kDims; ++j)
                std::memcpy(job.out + static_cast<std::size_t>(o * kDims + j) * n + i,
                            outTail + static_cast<std::size_t>(o * kDims + j) * lanes, rest * sizeof(double));
        }
    }
}

template <int kDims, int kOrder>
void evaluateWithOrder(const Job& job, bool interleaved, bool ascending) {
    if (interleaved) {
        if (ascending) return evaluateBlocks<kDims, kOrder, true, true>(job);
        return evaluateBlocks<kDims, kOrder, true, false>(job);
    }
    if (ascending) return evaluateBlocks<kDims, kOrder, false, true>(job);
    return evaluateBlocks<kDims, kOrder, false, false>(job);
}

template <int kDims>
void evaluateWithDims(const Job& job, int order, bool interleaved, bool ascending) {
    switch (order) {
        case 0:
            return evaluateWithOrder<kDims, 0>(job, interleaved, ascending);
        case 1:
            return evaluateWithOrder<kDims, 1>(job, interleaved, ascending);
        default:
            return evaluateWithOrder<kDims, 2>(job, interleaved, ascending);
    }
}

/// The entry point of each target: order 0..2, dims 2 or 3.
void evaluatePowerForm(const Job& job, int order, int dims, bool interleaved, bool ascending) {
    if (dims == 2) return evaluateWithDims<2>(job, order, interleaved, ascending);
    return evaluateWithDims<3>(job, order, interleaved, ascending);
}

}  // namespace swept::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swept {

HWY_EXPORT(evaluatePowerForm);

PiecewisePowerForm powerFormOf(const PiecewiseCubic& c) {
    PiecewisePowerForm form;
    form.pieceCount = c.pieceCount();
    form.coefficients.resize(form.pieceCount * PiecewisePowerForm::kStride);
    double* p = form.coefficients.data();
    for (const auto& piece : c.pieces) {
        const CubicPolynomial poly = toPolynomial(piece);
        for (int j = 0; j < 3; ++j, p += 6) {
            p[0] = poly.c0[j];
            p[1] = poly.c1[j];
            p[2] = poly.c2[j];
            p[3] = poly.c3[j];
            p[4] = 2.0 * poly.c2[j];  // the products CubicPolynomial forms in derivative()
            p[5] = 3.0 * poly.c3[j];
        }
    }
    return form;
}

void evaluateBatch(const PiecewisePowerForm& c, Span<const double> u, const BatchOptions& options,
                   double* out) noexcept {
    assert(c.pieceCount > 0 && c.coefficients.size() == c.pieceCount * PiecewisePowerForm::kStride);
    assert(options.order >= 0 && options.order <= 2 && (options.dims == 2 || options.dims == 3));
    if (u.empty()) return;
    const batch_simd::Job job{c.coefficients.data(), c.pieceCount, u.data(), u.size(), out};
    HWY_DYNAMIC_DISPATCH(evaluatePowerForm)
    (job, options.order, options.dims, options.layout == BatchLayout::Interleaved, options.ascending);
}

void evaluateBatch(const PiecewiseCubic& c, Span<const double> u, int order, int dims, double* out) noexcept {
    if (u.empty()) return;
    BatchOptions options;
    options.order = order;
    options.dims = dims;
    evaluateBatch(powerFormOf(c), u, options, out);
}

HWY_EXPORT(evaluateSpanGroup);

namespace {

/// evaluateBatch's output: derivative k of sample i of n at out[(k n + i) dims].
struct BatchOut {
    double* out;
    std::size_t n, dims;
    void put(int k, std::size_t i, const double* v) const {
        double* o = out + (static_cast<std::size_t>(k) * n + i) * dims;
        for (std::size_t j = 0; j < dims; ++j) o[j] = v[j];
    }
    /// Sample i's derivatives 0 to `order` from a scalar jet.
    void put(std::size_t i, const Jet& jet, int order) const {
        const double v[3][3] = {{jet.position.x, jet.position.y, jet.position.z},
                                {jet.d1.x, jet.d1.y, jet.d1.z},
                                {jet.d2.x, jet.d2.y, jet.d2.z}};
        for (int k = 0; k <= order; ++k) put(k, i, v[k]);
    }
};

/// A group's jets (value k, coordinate j of member l at jets[(3 k + j)
/// kGroup + l]) for derivatives 0 to `order` of samples first, first + 1,
/// ...; `fix(l, v)` may change a member's position before it is written.
template <class Fix>
void scatter(const double* jets, std::size_t count, int order, const BatchOut& out, std::size_t first, const Fix& fix) {
    for (std::size_t l = 0; l < count; ++l) {
        double v[3];
        for (int k = 0; k <= order; ++k) {
            for (std::size_t j = 0; j < 3; ++j)
                v[j] = jets[(3 * static_cast<std::size_t>(k) + j) * batch_simd::kGroup + l];
            if (k == 0) fix(l, v);
            out.put(k, first + l, v);
        }
    }
}

/// evaluateBatch of a B-spline or (with its weights) a NURBS: the
/// parameters grouped by knot span, each group through the vector kernel.
template <class Spline>
void evaluateSpline(const Spline& c, const double* weights, Span<const double> u, int order, int dims,
                    double* out) noexcept {
    const std::size_t n = u.size(), d = static_cast<std::size_t>(dims);
    if (order == 0) {
        // Positions alone come from evalAt, as for every curve (a different
        // evaluation from evalWithDerivatives'; kept so that the values do
        // not change).
        for (std::size_t i = 0; i < n; ++i) {
            const Point3 v = evalAt(c, u[i]);
            for (std::size_t j = 0; j < d; ++j) out[i * d + j] = v[static_cast<int>(j)];
        }
        return;
    }
    assert(order <= 2 && (dims == 2 || dims == 3));
    const Interval domain = c.domain();
    const Span<const double> U(c.knots.data(), c.knots.size());
    const std::size_t last = c.points.size() - 1, p = static_cast<std::size_t>(c.degree), m = c.knots.size() - 1;
    const bool clampedLo = c.knots[0] == c.knots[p], clampedHi = c.knots[m] == c.knots[m - p];
    const BatchOut result{out, n, d};
    double group[batch_simd::kGroup];
    double jets[9 * batch_simd::kGroup];
    batch_simd::SpanGroup g{c.knots.data(), &c.points[0].x, weights, c.degree, 0, group, 0, jets};
    for (std::size_t i = 0; i < n;) {
        const double first = std::clamp(u[i], domain.lo, domain.hi);
        if (std::isnan(first)) {  // as evalWithDerivatives does with it, whatever that is
            result.put(i, evalWithDerivatives(c, u[i]), order);
            ++i;
            continue;
        }
        // A group: the parameters from i on that lie on the first one's span
        // [U[s], U[s+1]) (findSpan's answer for them too; the domain's end,
        // which findSpan puts on the last span, starts groups of its own).
        g.span = findSpan(c.degree, U, last, first);
        const double lo = c.knots[g.span], hi = c.knots[g.span + 1];
        std::size_t count = 0;
        group[count++] = first;
        while (count < batch_simd::kGroup && i + count < n) {
            const double v = std::clamp(u[i + count], domain.lo, domain.hi);
            if (!(lo <= v && v < hi)) break;
            group[count++] = v;
        }
        g.count = count;
        HWY_DYNAMIC_DISPATCH(evaluateSpanGroup)(g);
        scatter(jets, count, order, result, i, [&](std::size_t l, double* v) {
            if ((group[l] == domain.lo && clampedLo) || (group[l] == domain.hi && clampedHi)) {
                const Point3& end = group[l] == domain.lo && clampedLo ? c.points.front() : c.points.back();
                v[0] = end.x, v[1] = end.y, v[2] = end.z;  // exactClampedEnd
            }
        });
        i += count;
    }
}

}  // namespace

void evaluateBatch(const BSpline& c, Span<const double> u, int order, int dims, double* out) noexcept {
    assert(validate(c) == BSplineError::None);
    evaluateSpline(c, nullptr, u, order, dims, out);
}

void evaluateBatch(const Nurbs& c, Span<const double> u, int order, int dims, double* out) noexcept {
    assert(validate(c) == NurbsError{});
    evaluateSpline(c, c.weights.data(), u, order, dims, out);
}

HWY_EXPORT(evaluatePieceGroup);

void evaluateBatch(const BezierChain& c, Span<const double> u, int order, int dims, double* out) noexcept {
    const std::size_t n = u.size(), d = static_cast<std::size_t>(dims);
    assert(order >= 0 && order <= 2 && (dims == 2 || dims == 3));
    const BatchOut result{out, n, d};
    if (n == 0 || c.pieces.empty()) return;
    // The homogeneous points of every piece, once.
    std::vector<std::size_t> first(c.pieces.size() + 1, 0);
    for (std::size_t k = 0; k < c.pieces.size(); ++k) first[k + 1] = first[k] + 4 * c.pieces[k].cp.size();
    std::vector<double> h(first.back());
    for (std::size_t k = 0; k < c.pieces.size(); ++k) {
        const BezierPiece& piece = c.pieces[k];
        for (std::size_t i = 0; i < piece.cp.size(); ++i) {
            const double w = piece.rational() ? piece.weights[i] : 1.0;
            const Point3 p = w * piece.cp[i];
            double* o = &h[first[k] + 4 * i];
            o[0] = p.x, o[1] = p.y, o[2] = p.z, o[3] = w;
        }
    }
    double group[batch_simd::kGroup];
    double jets[9 * batch_simd::kGroup];
    for (std::size_t i = 0; i < n;) {
        // A group: the parameters from i on that lie on the first one's piece.
        const ChainParam at = locate(c, u[i]);
        const BezierPiece& piece = c.pieces[at.piece];
        if (piece.cp.size() > batch_simd::kMostPiecePoints || piece.cp.empty()) {
            result.put(i, pieceJet(c, at.piece, at.t), order);
            ++i;
            continue;
        }
        std::size_t count = 0;
        group[count++] = at.t;
        while (count < batch_simd::kGroup && i + count < n) {
            const ChainParam next = locate(c, u[i + count]);
            if (next.piece != at.piece) break;
            group[count++] = next.t;
        }
        batch_simd::PieceGroup g;
        g.h = &h[first[at.piece]];
        g.points = piece.cp.size();
        g.rational = piece.rational();
        g.inverseLength = 1.0 / (c.breaks[at.piece + 1] - c.breaks[at.piece]);
        g.t = group;
        g.count = count;
        g.jets = jets;
        HWY_DYNAMIC_DISPATCH(evaluatePieceGroup)(g);
        scatter(jets, count, order, result, i, [](std::size_t, double*) {});
        i += count;
    }
}

namespace {

/// The targets compiled here that the CPU runs, best first, as found before
/// useBatchTarget first narrowed them.
const std::vector<std::int64_t>& compiledAndSupported() {
    static const std::vector<std::int64_t> targets = hwy::SupportedAndGeneratedTargets();
    return targets;
}

}  // namespace

std::vector<std::string> batchTargets() {
    std::vector<std::string> names;
    for (std::int64_t t : compiledAndSupported()) names.emplace_back(hwy::TargetName(t));
    return names;
}

std::string batchTarget() {
    const std::int64_t targets = hwy::SupportedTargets() & HWY_TARGETS;
    if (targets == 0) return hwy::TargetName(HWY_STATIC_TARGET);
    return hwy::TargetName(targets & -targets);  // the lowest bit is the best target
}

bool useBatchTarget(std::string_view name) {
    const std::vector<std::int64_t>& targets = compiledAndSupported();  // before any narrowing
    if (name.empty()) {
        hwy::SetSupportedTargetsForTest(0);
        return true;
    }
    for (std::int64_t t : targets) {
        if (name == hwy::TargetName(t)) {
            hwy::SetSupportedTargetsForTest(t);
            return true;
        }
    }
    return false;
}

}  // namespace swept
#endif  // HWY_ONCE
