// Planar caps (surface/cap.h) and capped sweeps (SweepParams::caps): the
// fill covers exactly the region its contours bound, by either winding
// rule, with holes and crossings, against mapbox's earcut as an independent
// triangulator; a capped tube is closed, with the exact volume and area of
// its polyhedron, whichever way its profile runs.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "surface_test_helpers.h"
#include "swept/surface/cap.h"

namespace swept::test {
namespace {

double turn(const Point2& a, const Point2& b, const Point2& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

/// Sum of the triangles' areas; every triangle counter-clockwise (or flat)
/// and its indices in range.
double filledArea(const PlanarFill& fill) {
    double area = 0.0;
    for (std::size_t c = 0; c < fill.triangles.size(); c += 3) {
        for (std::size_t k = 0; k < 3; ++k) EXPECT_LT(fill.triangles[c + k], fill.points.size());
        const double t = turn(fill.points[fill.triangles[c]], fill.points[fill.triangles[c + 1]],
                              fill.points[fill.triangles[c + 2]]);
        EXPECT_GE(t, 0.0);
        area += 0.5 * t;
    }
    return area;
}

/// A star-shaped polygon of n >= 3 points about c, counter-clockwise: angle
/// k within 0.4 of a step of 2πk/n (so no gap reaches half a turn and c is
/// inside), radius in [0.3, 1] r.
std::vector<Point2> randomStar(Rng& rng, std::size_t n, const Point2& c, double r) {
    std::vector<Point2> p;
    for (std::size_t k = 0; k < n; ++k) {
        const double a = 2.0 * M_PI * (static_cast<double>(k) + rng.uniform(0.0, 0.4)) / static_cast<double>(n);
        p.push_back(c + r * rng.uniform(0.3, 1.0) * Point2(std::cos(a), std::sin(a)));
    }
    return p;
}

TEST(FillContours, ASquareWithAHoleByEitherRule) {
    const std::vector<Point2> outer{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
    const std::vector<Point2> innerCw{{1, 1}, {1, 3}, {3, 3}, {3, 1}};
    const std::vector<Point2> innerCcw{{1, 1}, {3, 1}, {3, 3}, {1, 3}};
    struct Case {
        const std::vector<Point2>* inner;
        FillRule rule;
        double area;
    };
    // The hole is a hole when it winds the other way (non-zero) or at all
    // (even-odd); winding the same way, non-zero fills it.
    for (const Case& c : {Case{&innerCw, FillRule::NonZero, 12.0}, Case{&innerCcw, FillRule::EvenOdd, 12.0},
                          Case{&innerCw, FillRule::EvenOdd, 12.0}, Case{&innerCcw, FillRule::NonZero, 16.0}}) {
        const std::vector<std::vector<Point2>> contours{outer, *c.inner};
        const auto fill = fillContours(contours, c.rule);
        ASSERT_TRUE(fill);
        EXPECT_EQ(fill->points.size(), 8u);  // no point added
        EXPECT_NEAR(filledArea(*fill), c.area, 1e-12);
    }
    EXPECT_DOUBLE_EQ(signedArea(outer), 16.0);
    EXPECT_DOUBLE_EQ(signedArea(innerCw), -4.0);
}

TEST(FillContours, EveryPolygonIsCoveredOnceByItsOwnPoints) {
    // A simple polygon of n points, either way round: n - 2 triangles on its
    // own points whose areas sum to its area, each polygon edge in one
    // triangle and every other edge in two (no gap, no overlap).
    Rng rng(1301);
    for (int trial = 0; trial < 200; ++trial) {
        const std::size_t n = static_cast<std::size_t>(rng.integer(3, 60));
        std::vector<Point2> p = randomStar(rng, n, {rng.uniform(-5, 5), rng.uniform(-5, 5)}, rng.uniform(0.1, 10));
        if (rng.integer(0, 1) == 1) std::reverse(p.begin(), p.end());
        const std::vector<std::vector<Point2>> contours{p};
        const auto fill = fillContours(contours);
        ASSERT_TRUE(fill);
        ASSERT_EQ(fill->points.size(), n);
        EXPECT_EQ(fill->triangles.size(), 3 * (n - 2));
        const double area = std::abs(signedArea(p));
        EXPECT_NEAR(filledArea(*fill), area, 1e-12 * area);
        std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
        for (std::size_t c = 0; c < fill->triangles.size(); c += 3)
            for (std::size_t k = 0; k < 3; ++k) {
                const std::uint32_t a = fill->triangles[c + k], b = fill->triangles[c + (k + 1) % 3];
                ++uses[{std::min(a, b), std::max(a, b)}];
            }
        for (const auto& [edge, count] : uses) {
            const bool boundary = edge.second == edge.first + 1 || (edge.first == 0 && edge.second == n - 1);
            EXPECT_EQ(count, boundary ? 1 : 2) << "trial " << trial;
        }
    }
}

/// Each edge of the fill: how many triangles use it.
std::map<std::pair<std::uint32_t, std::uint32_t>, int> edgeUses(const PlanarFill& fill) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
    for (std::size_t c = 0; c < fill.triangles.size(); c += 3)
        for (std::size_t k = 0; k < 3; ++k) {
            const std::uint32_t a = fill.triangles[c + k], b = fill.triangles[c + (k + 1) % 3];
            ++uses[{std::min(a, b), std::max(a, b)}];
        }
    return uses;
}

TEST(FillContours, CollinearCornersGiveNoFlatTriangles) {
    // An "H" (its stems' inner sides run on through the bar's ends, where
    // libtess joins three points of one line) and a comb of k teeth (its
    // back's corners all on y = 0), either way round: n - 2 triangles, none
    // flat, covering the polygon once.
    std::vector<std::vector<Point2>> polygons{
        {{0, 0}, {1, 0}, {1, 2}, {3, 2}, {3, 0}, {4, 0}, {4, 5}, {3, 5}, {3, 3}, {1, 3}, {1, 5}, {0, 5}}};
    for (int teeth = 2; teeth <= 12; ++teeth) {
        // A back from x = 0 to 2 teeth - 1 under y = 0, tooth k on
        // [2k, 2k + 1] up to y = 3 on its left and 3 + k/10 on its right;
        // the gaps' floors all lie on y = 0 and the teeth's left tops on y = 3.
        std::vector<Point2> comb{{0, -1}, {2.0 * teeth - 1, -1}};
        for (int k = teeth - 1; k >= 0; --k) {
            comb.insert(comb.end(), {{2.0 * k + 1, 3 + 0.1 * k}, {2.0 * k, 3}});
            if (k > 0) comb.insert(comb.end(), {{2.0 * k, 0}, {2.0 * k - 1, 0}});
        }
        polygons.push_back(comb);
    }
    for (std::vector<Point2> p : polygons)
        for (const bool reversed : {false, true}) {
            if (reversed) std::reverse(p.begin(), p.end());
            const std::vector<std::vector<Point2>> contours{p};
            const auto fill = fillContours(contours);
            ASSERT_TRUE(fill);
            const std::size_t n = p.size();
            ASSERT_EQ(fill->points.size(), n);
            EXPECT_EQ(fill->triangles.size(), 3 * (n - 2));
            const double area = std::abs(signedArea(p));
            EXPECT_NEAR(filledArea(*fill), area, 1e-12 * area);
            for (std::size_t c = 0; c < fill->triangles.size(); c += 3) {
                const Point2 &a = fill->points[fill->triangles[c]], &b = fill->points[fill->triangles[c + 1]],
                             &d = fill->points[fill->triangles[c + 2]];
                EXPECT_GT(turn(a, b, d), 1e-9) << n << " points, triangle " << c / 3;
            }
            for (const auto& [edge, count] : edgeUses(*fill)) {
                const bool boundary = edge.second == edge.first + 1 || (edge.first == 0 && edge.second == n - 1);
                EXPECT_EQ(count, boundary ? 1 : 2) << n << " points";
            }
        }
}

TEST(FillContours, ACrossingBecomesAPoint) {
    // A bow tie: its two halves meet at (1, 1), which the fill adds.
    const std::vector<std::vector<Point2>> bowTie{{{0, 0}, {2, 2}, {2, 0}, {0, 2}}};
    const auto fill = fillContours(bowTie);
    ASSERT_TRUE(fill);
    ASSERT_EQ(fill->points.size(), 5u);
    EXPECT_NEAR(fill->points[4].x, 1.0, 1e-15);
    EXPECT_NEAR(fill->points[4].y, 1.0, 1e-15);
    EXPECT_NEAR(filledArea(*fill), 2.0, 1e-15);
}

TEST(FillContours, RefusesNonFinitePoints) {
    const std::vector<std::vector<Point2>> bad{{{0, 0}, {1, 0}, {0, NAN}}};
    EXPECT_FALSE(fillContours(bad));
    const std::vector<std::vector<Point2>> none;
    const auto empty = fillContours(none);
    ASSERT_TRUE(empty);
    EXPECT_TRUE(empty->triangles.empty());
}

/// The triangles earcut (mapbox's, Python binding) makes of each case (an
/// outer ring with holes), in one run of Python; nothing where it is not
/// installed.
std::optional<std::vector<std::vector<std::uint32_t>>> earcut(
    const std::vector<std::vector<std::vector<Point2>>>& cases) {
    const std::string dir = makeTempDir();
    const std::string in = dir + "/rings.txt", out = dir + "/triangles.txt";
    {
        std::ofstream f(in);
        f.precision(17);
        for (const auto& rings : cases) {
            f << rings.size() << '\n';
            for (const auto& ring : rings) {
                f << ring.size() << '\n';
                for (const Point2& p : ring) f << p.x << ' ' << p.y << '\n';
            }
        }
    }
    const std::string script =
        "import sys, numpy, mapbox_earcut as e\n"
        "w = iter(open(sys.argv[1]).read().split())\n"
        "out = open(sys.argv[2], 'w')\n"
        "for rings in w:\n"
        "    pts, ends = [], []\n"
        "    for r in range(int(rings)):\n"
        "        for k in range(int(next(w))): pts.append((float(next(w)), float(next(w))))\n"
        "        ends.append(len(pts))\n"
        "    t = e.triangulate_float64(numpy.array(pts, dtype=numpy.float64).reshape(-1, 2), "
        "numpy.array(ends, dtype=numpy.uint32))\n"
        "    out.write(' '.join(str(int(x)) for x in t) + '\\n')\n";
    {
        std::ofstream f(dir + "/earcut.py");
        f << script;
    }
    const std::string command = "/usr/bin/python3 " + dir + "/earcut.py " + in + " " + out + " 2> /dev/null";
    if (std::system(command.c_str()) != 0) return std::nullopt;
    std::ifstream f(out);
    std::vector<std::vector<std::uint32_t>> all;
    for (std::string line; std::getline(f, line);) {
        std::istringstream words(line);
        all.emplace_back();
        for (std::uint32_t k; words >> k;) all.back().push_back(k);
    }
    if (all.size() != cases.size()) return std::nullopt;
    return all;
}

TEST(FillContours, CoversWhatEarcutCovers) {
    // Random polygons with a random star hole inside (winding the other
    // way): both triangulations cover the same area, the outer's less the
    // hole's, with as many triangles.
    Rng rng(1302);
    std::vector<std::vector<std::vector<Point2>>> cases;
    for (int trial = 0; trial < 40; ++trial) {
        const Point2 c{rng.uniform(-3, 3), rng.uniform(-3, 3)};
        const double r = rng.uniform(0.5, 5.0);
        std::vector<Point2> outer;
        for (int k = 0; k < 40; ++k) {
            const double a = 2.0 * M_PI * k / 40.0;
            outer.push_back(c + r * rng.uniform(0.8, 1.0) * Point2(std::cos(a), std::sin(a)));
        }
        std::vector<Point2> hole = randomStar(rng, static_cast<std::size_t>(rng.integer(3, 20)), c, 0.7 * r);
        std::reverse(hole.begin(), hole.end());
        cases.push_back({outer, hole});
    }
    const auto theirs = earcut(cases);
    if (!theirs) {
        if (std::getenv("SWEPT_REQUIRE_ORACLES")) FAIL() << "python3-mapbox-earcut is needed";
        GTEST_SKIP() << "python3-mapbox-earcut is not installed";
    }
    for (std::size_t trial = 0; trial < cases.size(); ++trial) {
        const auto& rings = cases[trial];
        const auto ours = fillContours(rings);
        ASSERT_TRUE(ours);
        const std::vector<std::uint32_t>& t = (*theirs)[trial];
        ASSERT_EQ(t.size() % 3, 0u);
        std::vector<Point2> all = rings[0];
        all.insert(all.end(), rings[1].begin(), rings[1].end());
        PlanarFill earcutFill{all, {}};
        for (std::size_t k = 0; k < t.size(); k += 3) {
            const bool ccw = turn(all[t[k]], all[t[k + 1]], all[t[k + 2]]) >= 0.0;
            earcutFill.triangles.insert(earcutFill.triangles.end(),
                                        {t[k], ccw ? t[k + 1] : t[k + 2], ccw ? t[k + 2] : t[k + 1]});
        }
        const double expected = signedArea(rings[0]) + signedArea(rings[1]);
        EXPECT_NEAR(filledArea(*ours), expected, 1e-12 * expected) << "trial " << trial;
        EXPECT_NEAR(filledArea(earcutFill), expected, 1e-12 * expected) << "trial " << trial;
        EXPECT_EQ(ours->triangles.size(), earcutFill.triangles.size()) << "trial " << trial;
    }
}

/// Frames along the z-axis from 0 to h in `rings` rings.
std::vector<Frame> straightFrames(double h, int rings) {
    std::vector<Frame> f(static_cast<std::size_t>(rings));
    for (int j = 0; j < rings; ++j) {
        Frame& k = f[static_cast<std::size_t>(j)];
        k.origin = {0.0, 0.0, h * j / (rings - 1)};
        k.tangent = {0, 0, 1};
        k.normal = {1, 0, 0};
        k.binormal = {0, 1, 0};
    }
    return f;
}

TEST(CappedSweep, ACylinderIsClosedWithThePrismsVolumeAndArea) {
    // A regular m-gon of circumradius r swept straight up h: a prism of
    // volume (m/2) r² sin(2π/m) h and area m·2r sin(π/m)·h + 2 of its base,
    // converging to π r² h and 2π r h + 2π r² at second order.
    const double r = 0.7, h = 2.5;
    double previousError = 0.0;
    for (const int m : {8, 16, 32, 64, 128}) {
        SweepParams params;
        params.caps = true;
        for (const bool reverse : {false, true}) {
            const auto circle = sampleCircle(Circle{{0.0, 0.0}, r}, static_cast<std::uint32_t>(m));
            const auto s = sweepAlong<double>(reverse ? reversed(circle) : circle, straightFrames(h, 5), params);
            EXPECT_TRUE(s.closed);
            const MeshCheck c = checkMesh(s.mesh);
            EXPECT_TRUE(c.watertight());
            EXPECT_EQ(c.misorientedEdges, 0u);
            EXPECT_EQ(c.invertedFaces, 0u);
            EXPECT_EQ(c.nonManifoldEdges, 0u);
            EXPECT_TRUE(judge(c, true).ok);
            const double base = 0.5 * m * r * r * std::sin(2.0 * M_PI / m);
            EXPECT_NEAR(c.signedVolume, base * h, 1e-12 * base * h);
            const double area = m * 2.0 * r * std::sin(M_PI / m) * h + 2.0 * base;
            EXPECT_NEAR(c.area, area, 1e-12 * area);
            EXPECT_EQ(c.triangles, 2u * m * 4u + 2u * (m - 2u));
        }
        const double error = std::abs(0.5 * m * r * r * std::sin(2.0 * M_PI / m) * h - M_PI * r * r * h);
        if (previousError > 0.0) {
            EXPECT_NEAR(previousError / error, 4.0, 0.1);
        }
        previousError = error;
    }
}

TEST(CappedSweep, AnyOpenPathWithAnyProfileIsClosedAndOutward) {
    // Random stars along random B-spline paths: closed, oriented, volume
    // positive; without caps the same tube is open at both ends.
    Rng rng(1303);
    for (int trial = 0; trial < 30; ++trial) {
        std::vector<Point3> cp;
        for (int i = 0; i < 6; ++i)
            cp.push_back({static_cast<double>(i), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)});
        const auto path = sampleUniform(*uniformCubicBSpline(cp), 10);
        const RmfFrames frames = rotationMinimizingFrames(path);
        std::vector<Point2> star = randomStar(rng, static_cast<std::size_t>(rng.integer(3, 16)), {0, 0}, 0.1);
        if (rng.integer(0, 1) == 1) std::reverse(star.begin(), star.end());
        std::vector<Point3> loop;
        for (const Point2& p : star) loop.push_back({p, 0.0});
        loop.push_back(loop.front());
        std::vector<CurveSample> profile;
        for (std::size_t k = 0; k + 1 < loop.size(); ++k) {
            const Vec3 d = glm::normalize(loop[k + 1] - loop[k]);
            const Vec3 in = glm::normalize(loop[k] - loop[(k + loop.size() - 2) % (loop.size() - 1)]);
            CurveSample s;
            s.position = loop[k];
            s.tangent = d;
            s.tangentIn = in;
            profile.push_back(s);
        }
        CurveSample last = profile.front();
        profile.push_back(last);
        SweepParams params;
        params.caps = true;
        const auto capped = sweepAlong<double>(profile, frames.frames, params);
        EXPECT_TRUE(capped.closed);
        const MeshCheck c = checkMesh(capped.mesh);
        EXPECT_TRUE(c.watertight()) << "trial " << trial;
        EXPECT_EQ(c.misorientedEdges, 0u);
        EXPECT_EQ(c.invertedFaces, 0u);
        EXPECT_GT(c.signedVolume, 0.0);
        const auto open = sweepAlong<double>(profile, frames.frames, SweepParams{});
        EXPECT_FALSE(open.closed);
        EXPECT_EQ(checkMesh(open.mesh).boundaryEdges, 2 * star.size());
    }
}

/// The capped mesh is the uncapped one with the caps' triangles after it:
/// the side's corners take their normals by position, as without caps, and
/// only the caps' corners index normals of their own (normalIndices then
/// holds the caps' corners alone), unless creases index every corner.
template <class Real>
void expectOnlyCapsIndexNormals(const BasicMesh<Real>& capped, const BasicMesh<Real>& open, bool creased,
                                const char* what) {
    SCOPED_TRACE(what);
    const std::size_t side = open.indices.size();
    ASSERT_GT(capped.indices.size(), side);
    const std::size_t caps = capped.indices.size() - side;
    EXPECT_EQ(capped.normalIndices.size(), creased ? side + caps : caps);
    EXPECT_EQ(open.normalIndices.empty(), !creased);
    for (std::size_t c = 0; c < side; ++c) {
        ASSERT_EQ(capped.indices[c], open.indices[c]) << c;
        ASSERT_EQ(capped.normals[capped.normalIndex(c)], open.normals[open.normalIndex(c)]) << c;
    }
    // Each cap is flat: all of its corners have the one normal of its plane.
    for (std::size_t c = side; c < capped.indices.size(); ++c) {
        const std::uint32_t n = capped.normalIndex(c);
        EXPECT_GE(n, open.normals.size()) << c;
    }
    // A smooth side carries no index a corner: the caps add their own
    // corners, vertices, uvs and two normals, and nothing for the side.
    const std::size_t added = capped.byteSize() - open.byteSize();
    const std::size_t capArrays = (capped.positions.size() - open.positions.size()) * sizeof(capped.positions[0]) +
                                  2 * sizeof(capped.normals[0]) +
                                  (capped.uvs.size() - open.uvs.size()) * sizeof(capped.uvs[0]) +
                                  caps * sizeof(std::uint32_t) * (open.uvIndices.empty() ? 2 : 3);
    EXPECT_EQ(added, capArrays);
    const MeshCheck check = checkMesh(capped);
    EXPECT_EQ(check.badIndices, 0u);
    EXPECT_EQ(check.invertedFaces, 0u);
    EXPECT_TRUE(check.watertight());
}

TEST(CappedSweep, OnlyTheCapsIndexNormalsOfTheirOwn) {
    const auto frames = straightFrames(2.0, 7);
    const auto circle = sampleCircle(Circle{{0.0, 0.0}, 0.5}, 24);
    // A square: four corners, each with two normals (creases).
    std::vector<CurveSample> square;
    const Point2 corner[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int k = 0; k <= 4; ++k) {
        CurveSample s;
        s.position = Point3(corner[k % 4], 0.0);
        s.tangent = Vec3(glm::normalize(corner[(k + 1) % 4] - corner[k % 4]), 0.0);
        s.tangentIn = Vec3(glm::normalize(corner[k % 4] - corner[(k + 3) % 4]), 0.0);
        square.push_back(s);
    }
    for (const bool uvs : {true, false}) {
        SweepParams params;
        params.uvs = uvs;
        const SurfaceMesh<float> open = sweepAlong<float>(circle, frames, params);
        params.caps = true;
        expectOnlyCapsIndexNormals(sweepAlong<float>(circle, frames, params).mesh, open.mesh, false, "tube");
        params.caps = false;
        const SurfaceMesh<double> openBar = sweepAlong<double>(square, frames, params);
        params.caps = true;
        expectOnlyCapsIndexNormals(sweepAlong<double>(square, frames, params).mesh, openBar.mesh, true, "bar");

        RevolveParams turn;
        turn.steps = 24;
        turn.turns = 0.375;
        turn.uvs = uvs;
        const auto ring = sampleCircle(Circle{{2.0, 0.0}, 0.5}, 16);
        const SurfaceMesh<float> wedge = revolveProfile<float>(ring, turn);
        turn.caps = true;
        expectOnlyCapsIndexNormals(revolveProfile<float>(ring, turn).mesh, wedge.mesh, false, "wedge");
        turn.pitch = 1.5;
        turn.turns = 2.5;
        turn.caps = false;
        const SurfaceMesh<float> screw = revolveProfile<float>(ring, turn);
        turn.caps = true;
        expectOnlyCapsIndexNormals(revolveProfile<float>(ring, turn).mesh, screw.mesh, false, "screw");
    }
}

}  // namespace
}  // namespace swept::test

namespace swept::test {
namespace {

TEST(SweepWithHoles, APipeIsClosedWithTheWashersVolume) {
    // An m-gon of circumradius 1 with a hole of radius 0.6 (k-gon, off the
    // centre or not, either way round) swept straight up h: closed,
    // outward, the volume (area of the m-gon - area of the k-gon) h
    // exactly, the hole's normals pointing into the hole.
    const double h = 2.0;
    for (const Point2 centre : {Point2{0.0, 0.0}, Point2{0.2, -0.1}})
        for (const bool reverseHole : {false, true}) {
            const auto outer = sampleCircle(Circle{{0.0, 0.0}, 1.0}, 32);
            auto inner = sampleCircle(Circle{centre, 0.6}, 20);
            if (reverseHole) inner = reversed(inner);
            SweepParams params;
            params.caps = true;
            const std::vector<std::vector<CurveSample>> holes{inner};
            const auto s = sweepWithHoles<double>(outer, holes, straightFrames(h, 6), params);
            EXPECT_TRUE(s.closed);
            expectWatertightOutward(s.mesh, "pipe");
            const double outerArea = 0.5 * 32 * std::sin(2 * M_PI / 32);
            const double innerArea = 0.5 * 20 * 0.36 * std::sin(2 * M_PI / 20);
            EXPECT_NEAR(checkMesh(s.mesh).signedVolume, (outerArea - innerArea) * h, 1e-12);
            // The inner wall's normals point towards the hole's axis.
            const std::size_t outerVertices = 32 * 6;
            for (std::size_t k = 0; k < s.mesh.indices.size(); ++k) {
                const std::uint32_t v = s.mesh.indices[k];
                if (v < outerVertices || v >= outerVertices + 20 * 6) continue;
                const glm::dvec3 p = s.mesh.positions[v];
                const glm::dvec3 n = s.mesh.normals[s.mesh.normalIndex(k)];
                const glm::dvec3 towards = glm::dvec3(centre.x, centre.y, p.z) - p;
                if (std::abs(n.z) < 0.5) {
                    EXPECT_GT(glm::dot(n, towards), 0.0);
                }
            }
        }
}

TEST(SweepWithHoles, TwoWindowsInATwistedBeam) {
    // A square with two round holes, twisted along a curved path: closed and
    // outward, with two more tubes than the square alone.
    std::vector<Point3> corners = {{0.5, -0.5, 0}, {0.5, 0.5, 0}, {-0.5, 0.5, 0}, {-0.5, -0.5, 0}, {0.5, -0.5, 0}};
    const auto square = sampleUniform(*piecewiseBezier(piecewiseLinePoints(corners)), 1);
    const std::vector<std::vector<CurveSample>> holes{sampleCircle(Circle{{-0.2, -0.2}, 0.2}, 16),
                                                      sampleCircle(Circle{{0.25, 0.25}, 0.1}, 12)};
    std::vector<Point3> cp;
    for (int i = 0; i < 6; ++i) cp.push_back({static_cast<double>(i), 0.3 * std::sin(i), 0.2 * i});
    const auto path = sampleUniform(*uniformCubicBSpline(cp), 10);
    const RmfFrames frames = rotationMinimizingFrames(path);
    std::vector<SweepShape> shape;
    for (std::size_t j = 0; j < path.size(); ++j)
        shape.push_back({1.0, 0.0, 1.5 * static_cast<double>(j) / static_cast<double>(path.size() - 1), 0.0});
    SweepParams params;
    params.caps = true;
    params.shape = shape;
    const auto s = sweepWithHoles<double>(square, holes, frames.frames, params);
    EXPECT_TRUE(s.closed);
    expectWatertightOutward(s.mesh, "beam");
    EXPECT_EQ(s.mesh.positions.size(), path.size() * (4 + 16 + 12));
    params.caps = false;
    EXPECT_EQ(checkMesh(sweepWithHoles<double>(square, holes, frames.frames, params).mesh).boundaryEdges,
              2u * (4 + 16 + 12));
}

}  // namespace
}  // namespace swept::test
