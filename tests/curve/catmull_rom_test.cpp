// Properties of Catmull–Rom splines (curve/catmull_rom.h): interpolation of
// every point, agreement with the Barry–Goldman pyramid and the textbook
// matrix form written out here, C1 continuity in the spline's own parameter,
// and the centripetal guarantee of Yuksel, Schaefer & Keyser (2011): no cusp
// or self-intersection inside a segment, where uniform Catmull–Rom has them.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "swept/curve/catmull_rom.h"
#include "swept/curve/piecewise_cubic.h"
#include "test_support.h"

namespace swept::test {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

constexpr std::array<CatmullRomParam, 3> kParams{CatmullRomParam::Uniform, CatmullRomParam::Chordal,
                                                 CatmullRomParam::Centripetal};

std::vector<Point3> randomPoints(Rng& rng, std::size_t n, bool planar = false) {
    std::vector<Point3> p(n);
    for (Point3& q : p) {
        q = rng.point(-1.0, 1.0);
        if (planar) q.z = 0.0;
    }
    return p;
}

/// Calls check(p, param, closed) on `trials` random polygons p of minPoints
/// to maxPoints points (the count drawn first) from the seed, for every
/// parameterization, open then closed.
template <class Check>
void forEachRandomSpline(std::uint64_t seed, int trials, int minPoints, int maxPoints, const Check& check) {
    Rng rng(seed);
    for (int trial = 0; trial < trials; ++trial) {
        const auto p = randomPoints(rng, static_cast<std::size_t>(rng.integer(minPoints, maxPoints)));
        for (const CatmullRomParam param : kParams)
            for (const bool closed : {false, true}) check(p, param, closed);
    }
}

/// The Barry–Goldman pyramid over P0..P3 with knots t0..t3 at t in [t1, t2]:
/// three levels of blends, written out from the 1988 paper.
Point3 barryGoldman(const std::array<Point3, 4>& P, const std::array<double, 4>& t, double x) {
    auto lerp = [x](const Point3& a, const Point3& b, double ta, double tb) {
        return ((tb - x) * a + (x - ta) * b) / (tb - ta);
    };
    const Point3 a1 = lerp(P[0], P[1], t[0], t[1]);
    const Point3 a2 = lerp(P[1], P[2], t[1], t[2]);
    const Point3 a3 = lerp(P[2], P[3], t[2], t[3]);
    const Point3 b1 = lerp(a1, a2, t[0], t[2]);
    const Point3 b2 = lerp(a2, a3, t[1], t[3]);
    return lerp(b1, b2, t[1], t[2]);
}

/// The same pyramid on local knots -h0, 0, h1, h1 + h2 at t = s h1, each
/// blend written with the intervals themselves, from the end nearer the
/// piece, as a + f (b - a): summed knots would lose a short interval beside
/// a long one (1e29 + 1.5 == 1e29), a far point would swamp a near one, and
/// products of a far point and a long interval would overflow.
Point3 barryGoldmanLocal(const std::array<Point3, 4>& P, double h0, double h1, double h2, double s) {
    const double x = s * h1;
    const Point3 a1 = P[1] + (x / h0) * (P[1] - P[0]);
    const Point3 a2 = P[1] + s * (P[2] - P[1]);
    const Point3 a3 = P[2] + (((s - 1.0) * h1) / h2) * (P[3] - P[2]);
    const Point3 b1 = a2 + ((h1 - x) / (h0 + h1)) * (a1 - a2);
    const Point3 b2 = a2 + (x / (h1 + h2)) * (a3 - a2);
    return b1 + s * (b2 - b1);
}

/// Textbook uniform Catmull–Rom, C(s) = [1 s s^2 s^3] M [P0 P1 P2 P3]^T.
Point3 uniformMatrixForm(const std::array<Point3, 4>& P, double s) {
    constexpr double M[4][4] = {{0, 2, 0, 0}, {-1, 0, 1, 0}, {2, -5, 4, -1}, {-1, 3, -3, 1}};
    const double S[4] = {1.0, s, s * s, s * s * s};
    Point3 r{0.0};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r += 0.5 * S[i] * M[i][j] * P[static_cast<std::size_t>(j)];
    return r;
}

double alphaPower(double d, CatmullRomParam param) { return std::pow(d, alphaOf(param)); }

/// True if two segments ab and cd of the plane cross at an interior point of
/// both (strict orientation changes on both).
bool properlyCross(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
    auto orient = [](const Point3& p, const Point3& q, const Point3& r) {
        return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
    };
    const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
    return ((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0));
}

/// Whether a planar Bézier piece crosses itself, by a dense polyline.
bool selfIntersects(const CubicBezier<Point3>& b, int samples = 200) {
    std::vector<Point3> q(static_cast<std::size_t>(samples) + 1);
    for (int i = 0; i <= samples; ++i) q[static_cast<std::size_t>(i)] = b.eval(i / static_cast<double>(samples));
    for (std::size_t i = 0; i + 1 < q.size(); ++i)
        for (std::size_t j = i + 2; j + 1 < q.size(); ++j)
            if (properlyCross(q[i], q[i + 1], q[j], q[j + 1])) return true;
    return false;
}

/// The smallest interior local minimum of the speed |B'(s)| on a dense grid,
/// relative to the chord |b3 - b0| (infinity if the speed has none inside).
/// A cusp inside the segment is an interior zero of the speed; a slow start
/// or end (a small tangent at a joint where the polygon folds back) is not.
double minInteriorRelativeSpeed(const CubicBezier<Point3>& b, int samples = 2000) {
    const auto d = b.derivative();
    std::vector<double> v(static_cast<std::size_t>(samples) + 1);
    for (int i = 0; i <= samples; ++i)
        v[static_cast<std::size_t>(i)] = glm::length(d.eval(i / static_cast<double>(samples)));
    double m = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i + 1 < v.size(); ++i)
        if (v[i] <= v[i - 1] && v[i] <= v[i + 1]) m = std::min(m, v[i]);
    return m / glm::length(b.cp[3] - b.cp[0]);
}

TEST(CatmullRom, KnotsFollowTheParameterization) {
    forEachRandomSpline(1201, 200, 2, 9, [](const std::vector<Point3>& p, CatmullRomParam param, bool closed) {
        const auto t = catmullRomKnots(p, param, closed);
        ASSERT_EQ(t.size(), p.size() + (closed ? 1 : 0));
        EXPECT_EQ(t[0], 0.0);
        for (std::size_t i = 0; i + 1 < t.size(); ++i) {
            const double chord = glm::length(p[(i + 1) % p.size()] - p[i]);
            EXPECT_NEAR(t[i + 1] - t[i], alphaPower(chord, param), 1e-14);
        }
    });
    EXPECT_EQ(alphaOf(CatmullRomParam::Uniform), 0.0);
    EXPECT_EQ(alphaOf(CatmullRomParam::Chordal), 1.0);
    EXPECT_EQ(alphaOf(CatmullRomParam::Centripetal), 0.5);
    EXPECT_TRUE(catmullRomKnots(std::vector<Point3>{{1, 2, 3}, {1, 2, 3}}).empty());
}

TEST(CatmullRom, InterpolatesEveryPointAndSkipsRepeats) {
    Rng rng(1202);
    for (int trial = 0; trial < 300; ++trial) {
        const std::size_t n = static_cast<std::size_t>(rng.integer(3, 9));
        const auto distinct = randomPoints(rng, n);
        // The same points with random repeats (and sometimes the first point
        // again at the end).
        std::vector<Point3> withRepeats;
        for (const Point3& q : distinct) {
            const int copies = rng.integer(1, 3);
            for (int c = 0; c < copies; ++c) withRepeats.push_back(q);
        }
        const bool closeWithFirst = rng.integer(0, 1) == 1;
        for (const CatmullRomParam param : kParams)
            for (const bool closed : {false, true}) {
                std::vector<Point3> input = withRepeats;
                if (closed && closeWithFirst) input.push_back(distinct.front());
                const auto curve = catmullRomSpline(input, param, closed);
                const auto reference = catmullRomSpline(distinct, param, closed);
                ASSERT_TRUE(curve && reference);
                ASSERT_EQ(curve->pieceCount(), closed ? n : n - 1);
                for (std::size_t k = 0; k < curve->pieceCount(); ++k) {
                    for (std::size_t i = 0; i < 4; ++i) {
                        EXPECT_TRUE(std::isfinite(curve->pieces[k].cp[i].x));
                        EXPECT_EQ(curve->pieces[k].cp[i], reference->pieces[k].cp[i]);
                    }
                    // Piece k starts on the k-th distinct point and ends on the next.
                    EXPECT_EQ(curve->pieces[k].cp[0], distinct[k]);
                    EXPECT_EQ(curve->pieces[k].cp[3], distinct[(k + 1) % n]);
                    EXPECT_LE(maxAbs(curve->eval(static_cast<double>(k)) - distinct[k]), 8.0 * kEps);
                }
            }
    }
    EXPECT_FALSE(catmullRomSpline(std::vector<Point3>{{1, 2, 3}, {1, 2, 3}}));
    EXPECT_FALSE(catmullRomSpline(std::vector<Point3>{}));
    EXPECT_TRUE(catmullRomSpline(std::vector<Point3>{{0, 0, 0}, {1, 0, 0}}));
    EXPECT_FALSE(
        catmullRomSpline(std::vector<Point3>{{0, 0, 0}, {1, 0, 0}, {0, 0, 0}}, CatmullRomParam::Chordal, true));
}

TEST(CatmullRom, PiecesAreTheBarryGoldmanPyramidWithReflectedEnds) {
    // Each piece k, at u = k + s, equals the pyramid over P_{k-1}..P_{k+2} at
    // t = t_k + s Δ_k; open ends use the phantom points 2P_0 - P_1 and
    // 2P_{n-1} - P_{n-2} with knot gaps equal to the end intervals.
    forEachRandomSpline(1203, 300, 2, 8, [](const std::vector<Point3>& p, CatmullRomParam param, bool closed) {
        const std::size_t n = p.size();
        if (closed && n < 3) return;
        const auto curve = *catmullRomSpline(p, param, closed);
        const auto t = catmullRomKnots(p, param, closed);
        const double period = t.back();
        for (std::size_t k = 0; k < curve.pieceCount(); ++k) {
            std::array<Point3, 4> P;
            std::array<double, 4> T;
            for (int j = -1; j <= 2; ++j) {
                const long i = static_cast<long>(k) + j;
                const std::size_t slot = static_cast<std::size_t>(j + 1);
                if (closed) {
                    const long wrapped = (i + static_cast<long>(n)) % static_cast<long>(n);
                    P[slot] = p[static_cast<std::size_t>(wrapped)];
                    // Knots continue periodically past either end.
                    T[slot] = i < 0                      ? t[static_cast<std::size_t>(wrapped)] - period
                              : i > static_cast<long>(n) ? t[static_cast<std::size_t>(wrapped)] + period
                                                         : t[static_cast<std::size_t>(i)];
                } else if (i < 0) {
                    P[slot] = 2.0 * p[0] - p[1];
                    T[slot] = t[0] - (t[1] - t[0]);
                } else if (i >= static_cast<long>(n)) {
                    P[slot] = 2.0 * p[n - 1] - p[n - 2];
                    T[slot] = t[n - 1] + (t[n - 1] - t[n - 2]);
                } else {
                    P[slot] = p[static_cast<std::size_t>(i)];
                    T[slot] = t[static_cast<std::size_t>(i)];
                }
            }
            for (int j = 0; j <= 10; ++j) {
                const double s = j / 10.0;
                const Point3 expected = barryGoldman(P, T, T[1] + s * (T[2] - T[1]));
                EXPECT_LE(maxAbs(curve.pieces[k].eval(s) - expected), 1e-13)
                    << "param " << static_cast<int>(param) << " closed " << closed << " piece " << k;
            }
        }
    });
}

TEST(CatmullRom, AShortChordBesideAnyLongOneKeepsItsPiece) {
    // One point moved out by up to 1e200 beside chords of about 1: summed
    // knots would lose the short chords (1e29 + 0.3 == 1e29), so each piece
    // must take its own interval. Every piece, at every magnitude, is the
    // pyramid over its own intervals, to 1e-12 of its own extent; the
    // chords beyond 1e154, whose squares overflow, are measured too.
    Rng rng(1207);
    for (int trial = 0; trial < 40; ++trial) {
        const std::size_t n = static_cast<std::size_t>(rng.integer(3, 7));
        auto p = randomPoints(rng, n);
        const std::size_t far = static_cast<std::size_t>(rng.integer(0, static_cast<int>(n) - 1));
        p[far] *= std::pow(10.0, rng.uniform(10.0, 200.0));
        for (const CatmullRomParam param : kParams)
            for (const bool closed : {false, true}) {
                const auto curve = catmullRomSpline(p, param, closed);
                ASSERT_TRUE(curve);
                ASSERT_EQ(curve->pieceCount(), closed ? n : n - 1);
                const auto h = [&](long i) {  // Δ_i, reflected past an open end
                    if (closed)
                        i = (i + static_cast<long>(n)) % static_cast<long>(n);
                    else
                        i = std::clamp(i, 0L, static_cast<long>(n) - 2);
                    const std::size_t a = static_cast<std::size_t>(i);
                    const Vec3 d = p[(a + 1) % n] - p[a];
                    return alphaPower(maxAbs(d) * glm::length(d / maxAbs(d)), param);
                };
                const auto point = [&](long i) {
                    if (closed) return p[static_cast<std::size_t>((i + static_cast<long>(n)) % static_cast<long>(n))];
                    if (i < 0) return 2.0 * p[0] - p[1];
                    if (i >= static_cast<long>(n)) return 2.0 * p[n - 1] - p[n - 2];
                    return p[static_cast<std::size_t>(i)];
                };
                for (std::size_t k = 0; k < curve->pieceCount(); ++k) {
                    const long i = static_cast<long>(k);
                    const std::array<Point3, 4> P{point(i - 1), point(i), point(i + 1), point(i + 2)};
                    EXPECT_EQ(curve->pieces[k].cp[0], P[1]);
                    EXPECT_EQ(curve->pieces[k].cp[3], P[2]);
                    std::array<Point3, 11> expected;
                    double extent = maxAbs(P[2] - P[1]);
                    for (std::size_t j = 0; j < expected.size(); ++j) {
                        expected[j] = barryGoldmanLocal(P, h(i - 1), h(i), h(i + 1), static_cast<double>(j) / 10.0);
                        extent = std::max(extent, maxAbs(expected[j] - P[1]));
                    }
                    for (std::size_t j = 0; j < expected.size(); ++j)
                        EXPECT_LE(maxAbs(curve->pieces[k].eval(static_cast<double>(j) / 10.0) - expected[j]),
                                  1e-12 * extent)
                            << "trial " << trial << " param " << static_cast<int>(param) << " closed " << closed
                            << " piece " << k;
                }
            }
    }
}

TEST(CatmullRom, UniformEqualsTheMatrixForm) {
    Rng rng(1204);
    for (int trial = 0; trial < 300; ++trial) {
        const std::size_t n = static_cast<std::size_t>(rng.integer(3, 9));
        const auto p = randomPoints(rng, n);
        const auto closed = *catmullRomSpline(p, CatmullRomParam::Uniform, true);
        const auto open = *catmullRomSpline(p, CatmullRomParam::Uniform, false);
        for (std::size_t k = 0; k < n; ++k) {
            const std::array<Point3, 4> P{p[(k + n - 1) % n], p[k], p[(k + 1) % n], p[(k + 2) % n]};
            for (int j = 0; j <= 10; ++j) {
                const double s = j / 10.0;
                EXPECT_LE(maxAbs(closed.pieces[k].eval(s) - uniformMatrixForm(P, s)), 32.0 * kEps);
                // Interior pieces of the open curve are the same windows.
                if (k >= 1 && k + 2 < n) {
                    EXPECT_LE(maxAbs(open.pieces[k].eval(s) - uniformMatrixForm(P, s)), 32.0 * kEps);
                }
            }
        }
    }
}

TEST(CatmullRom, C1InItsOwnParameterAndG1InU) {
    // dC/du = Δ_k dC/dt on piece k, so dividing the one-sided derivatives by
    // their pieces' knot intervals must give equal tangents; in u only the
    // directions agree, with speeds in the ratio Δ_k/Δ_{k-1}.
    forEachRandomSpline(1205, 500, 3, 9, [](const std::vector<Point3>& p, CatmullRomParam param, bool closed) {
        const auto curve = *catmullRomSpline(p, param, closed);
        const auto t = catmullRomKnots(p, param, closed);
        const std::size_t pieces = curve.pieceCount();
        const std::size_t joints = closed ? pieces : pieces - 1;
        for (std::size_t j = 1; j <= joints; ++j) {
            const std::size_t left = j - 1, right = j % pieces;
            const double hl = t[left + 1] - t[left], hr = t[right + 1] - t[right];
            const Vec3 dl = curve.pieces[left].derivative().eval(1.0);
            const Vec3 dr = curve.pieces[right].derivative().eval(0.0);
            const double scale = std::max(glm::length(dl / hl), 1.0);
            EXPECT_LE(glm::length(dl / hl - dr / hr), 1e-13 * scale) << "joint " << j;
            if (param == CatmullRomParam::Uniform) {
                EXPECT_LE(glm::length(dl - dr), 1e-13 * scale);
            }
            // Second derivatives in t differ in general: not C2.
        }
        if (closed) {
            EXPECT_EQ(curve.pieces.back().cp[3], curve.pieces.front().cp[0]);
        }
    });
}

TEST(CatmullRom, CentripetalHasNoCuspOrSelfIntersectionWhereUniformDoes) {
    // The classic configuration: a short chord between two long ones that
    // fold back. Uniform tangents (P2 - P0)/2 are then so long that the
    // segment P1 -> P2 loops; at the boundary case it has an exact cusp.
    const std::vector<Point3> loop{{-8, -9, 0}, {0, 0, 0}, {1, 0, 0}, {9, -9, 0}};
    const std::vector<Point3> cusp{{-5, -6, 0}, {0, 0, 0}, {1, 0, 0}, {6, -6, 0}};
    const auto uniformLoop = *catmullRomSpline(loop, CatmullRomParam::Uniform);
    const auto centripetalLoop = *catmullRomSpline(loop, CatmullRomParam::Centripetal);
    EXPECT_TRUE(selfIntersects(uniformLoop.pieces[1]));
    EXPECT_FALSE(selfIntersects(centripetalLoop.pieces[1]));
    // Uniform: control points (0,0), (1,1), (0,1), (1,0), whose hodograph
    // vanishes at s = 1/2.
    const auto uniformCusp = *catmullRomSpline(cusp, CatmullRomParam::Uniform);
    const auto centripetalCusp = *catmullRomSpline(cusp, CatmullRomParam::Centripetal);
    EXPECT_LE(glm::length(uniformCusp.pieces[1].derivative().eval(0.5)), 1e-14);
    EXPECT_LE(minInteriorRelativeSpeed(uniformCusp.pieces[1]), 1e-6);
    EXPECT_GT(minInteriorRelativeSpeed(centripetalCusp.pieces[1]), 0.1);
    EXPECT_FALSE(selfIntersects(centripetalCusp.pieces[1]));

    // Random planar point sets: centripetal never crosses itself inside a
    // segment and has no interior speed minimum near zero (measured: about
    // 1.3e-2 of the chord at the lowest); uniform crosses itself on some.
    Rng rng(1206);
    int uniformCrossings = 0, segments = 0;
    double minSpeed = std::numeric_limits<double>::infinity();
    for (int trial = 0; trial < 300; ++trial) {
        auto p = randomPoints(rng, static_cast<std::size_t>(rng.integer(4, 7)), true);
        // Spread chord lengths over two orders of magnitude.
        for (std::size_t i = 1; i < p.size(); ++i) {
            p[i] = p[i - 1] + std::pow(10.0, rng.uniform(-1.0, 1.0)) * (p[i] - p[i - 1]);
        }
        const bool closed = rng.integer(0, 1) == 1;
        const auto centripetal = *catmullRomSpline(p, CatmullRomParam::Centripetal, closed);
        const auto uniform = *catmullRomSpline(p, CatmullRomParam::Uniform, closed);
        for (std::size_t k = 0; k < centripetal.pieceCount(); ++k) {
            ++segments;
            EXPECT_FALSE(selfIntersects(centripetal.pieces[k])) << "trial " << trial << " piece " << k;
            const double ms = minInteriorRelativeSpeed(centripetal.pieces[k]);
            minSpeed = std::min(minSpeed, ms);
            if (selfIntersects(uniform.pieces[k])) ++uniformCrossings;
        }
    }
    EXPECT_GT(minSpeed, 1e-3);
    EXPECT_GT(uniformCrossings, 0) << "of " << segments << " segments";
    RecordProperty("uniformCrossings", uniformCrossings);
    RecordProperty("centripetalMinSpeed", scientific(minSpeed));
    RecordProperty("segments", segments);
}

}  // namespace
}  // namespace swept::test
