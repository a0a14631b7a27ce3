// The README's pictures tell the truth: the models they are rendered from
// (examples/) are what their captions say.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "swept/io.h"
#include "test_support.h"

namespace swept::test {
namespace {

/// The model of examples/NAME, parsed without errors.
SwpModel example(const std::string& name) {
    const std::optional<std::string> text = readFile(std::string(SWEPT_SOURCE_DIR) + "/examples/" + name);
    EXPECT_TRUE(text.has_value()) << name;
    ParseResult r = parseSwp(text.value_or(""), name);
    EXPECT_TRUE(r.model.has_value()) << name;
    return r.model.value_or(SwpModel{});
}

const SwpObject* objectNamed(const SwpModel& model, const std::string& name) {
    for (const SwpObject& o : model.objects)
        if (o.name == name) return &o;
    return nullptr;
}

TEST(DocGalleryModels, TheDeCasteljauPictureIsTheConstructionAtOneHalf) {
    const SwpModel m = example("de-casteljau.swp");
    const SwpObject* curve = objectNamed(m, "curve");
    const SwpObject* level1 = objectNamed(m, "level1");
    const SwpObject* level2 = objectNamed(m, "level2");
    const SwpObject* point = objectNamed(m, "point");
    ASSERT_TRUE(curve && level1 && level2 && point);
    ASSERT_EQ(curve->kind, ObjectKind::Bez2);
    ASSERT_EQ(curve->points.size(), 4u);
    // Each level: the midpoints of the one above (t = 1/2; the model's
    // numbers are exact binary fractions, so equality is exact).
    const std::vector<Point3>* levels[] = {&curve->points, &level1->points, &level2->points};
    for (std::size_t k = 1; k < 3; ++k) {
        const std::vector<Point3>& above = *levels[k - 1];
        ASSERT_EQ(levels[k]->size(), above.size() - 1) << "level " << k;
        for (std::size_t i = 0; i + 1 < above.size(); ++i)
            EXPECT_EQ((*levels[k])[i], 0.5 * (above[i] + above[i + 1])) << "level " << k << ", point " << i;
    }
    // The last level is the curve's point at 1/2 in Bernstein form,
    // (P0 + 3 P1 + 3 P2 + P3) / 8, where the small circle is centred.
    const std::vector<Point3>& p = curve->points;
    const Point3 half = (p[0] + 3.0 * p[1] + 3.0 * p[2] + p[3]) / 8.0;
    EXPECT_EQ(0.5 * (level2->points[0] + level2->points[1]), half);
    ASSERT_EQ(point->kind, ObjectKind::Circ);
    EXPECT_EQ(point->center, Point2(half.x, half.y));
}

TEST(DocGalleryModels, TheKnotIsTheTrefoilThroughItsTwelvePoints) {
    // (sin t + 2 sin 2t, cos t - 2 cos 2t, -sin 3t) at t = 2 pi k / 12, to
    // the three decimals the model gives.
    const SwpModel m = example("knot.swp");
    const SwpObject* path = objectNamed(m, "trefoil");
    ASSERT_TRUE(path);
    EXPECT_TRUE(path->closed);
    ASSERT_EQ(path->points.size(), 12u);
    for (std::size_t k = 0; k < 12; ++k) {
        const double t = 2 * M_PI * static_cast<double>(k) / 12;
        const Point3 expected{std::sin(t) + 2 * std::sin(2 * t), std::cos(t) - 2 * std::cos(2 * t), -std::sin(3 * t)};
        EXPECT_LE(maxAbs(path->points[k] - expected), 5e-4 + 1e-12) << "point " << k;
    }
}

}  // namespace
}  // namespace swept::test

namespace swept::test {
namespace {

/// examples/NAME read as the command line reads it (its files beside it),
/// and the mesh of its surface `surface`.
SurfaceMesh<double> exampleSurface(const std::string& name, const std::string& surface, SwpModel& model) {
    const std::string path = std::string(SWEPT_SOURCE_DIR) + "/examples/" + name;
    model = example(name);
    const std::vector<Diagnostic> errors = loadModelFiles(model, path);
    EXPECT_TRUE(errors.empty()) << (errors.empty() ? "" : formatDiagnostic(errors.front()));
    const std::optional<std::size_t> index = model.find(surface);
    EXPECT_TRUE(index.has_value()) << surface;
    return index ? buildSurface<double>(model, *index, BuildOptions{}) : SurfaceMesh<double>{};
}

/// A closed solid of positive volume that passes the checks and passes
/// through nothing, itself included.
void expectCleanSolid(const SurfaceMesh<double>& s) {
    const MeshCheck c = checkMesh(s.mesh);
    EXPECT_TRUE(s.closed);
    EXPECT_TRUE(judge(c, true).ok);
    EXPECT_GT(c.signedVolume, 0.0);
    EXPECT_FALSE(findSelfIntersections(s.mesh).intersects());
}

TEST(DocGalleryModels, TheSurfacesOfThisReleaseAreWhatTheirCommentsSay) {
    SwpModel m;
    // The ribbon and the screw's thread are capped: closed solids.
    for (const auto& [name, surface] : {std::pair("ribbon.swp", "ribbon"), std::pair("screw.swp", "thread-helix"),
                                        std::pair("screw.swp", "core-and-head"), std::pair("demo.swp", "straw")}) {
        SCOPED_TRACE(surface);
        expectCleanSolid(exampleSurface(name, surface, m));
    }
    // The ribbon turns half a turn: its first and last cross-sections are
    // the same rectangle turned by 180 degrees about the path.
    const SwpObject* ribbon = m.find("ribbon") ? &m.objects[*m.find("ribbon")] : nullptr;
    if (ribbon) {
        EXPECT_EQ(ribbon->twist, 180.0);
        EXPECT_EQ(ribbon->scale, (std::vector<double>{1.0, 0.5, 1.0}));
    }
    // The screw climbs 0.5 a turn six times.
    exampleSurface("screw.swp", "thread-helix", m);
    EXPECT_EQ(m.objects[*m.find("thread-helix")].turns, 6.0);
    EXPECT_EQ(m.objects[*m.find("thread-helix")].pitch, 0.5);
    // The teapot: its 32 patches, open, the spout and handle through the
    // body, and within the tolerance every patch meshes finer than STEPS.
    const SurfaceMesh<double> teapot = exampleSurface("teapot.swp", "teapot", m);
    EXPECT_EQ(m.objects[0].patches.size(), 32u);
    const MeshCheck c = checkMesh(teapot.mesh);
    EXPECT_FALSE(teapot.closed);
    EXPECT_TRUE(judge(c, false).ok);
    EXPECT_TRUE(findSelfIntersections(teapot.mesh).intersects());
    EXPECT_GT(c.triangles, 32u * 2u * 4u * 4u);
    // The bottle starts at its foot and ends at its lip: its first and last
    // rows of vertices lie on those sections (z = 0 and 4, on the circles
    // of radius 1 and 0.36), capped there into a closed solid.
    const SurfaceMesh<double> bottle = exampleSurface("bottle.swp", "bottle", m);
    EXPECT_EQ(m.objects.back().sections.size(), 6u);
    EXPECT_TRUE(bottle.closed);
    EXPECT_TRUE(judge(checkMesh(bottle.mesh), true).ok);
    EXPECT_FALSE(findSelfIntersections(bottle.mesh).intersects());
    std::size_t foot = 0, lip = 0;
    for (const auto& p : bottle.mesh.positions) {
        const double r = std::hypot(p.x, p.y);
        if (std::abs(p.z) < 1e-12 && std::abs(r - 1.0) < 1e-12) ++foot;
        if (std::abs(p.z - 4.0) < 1e-12 && std::abs(r - 0.36) < 1e-12) ++lip;
    }
    EXPECT_GE(foot, 4u * 12u);
    EXPECT_GE(lip, 4u * 12u);
}

TEST(DocGalleryModels, TheTypeAndVectorArtIsWhatItsCommentsSay) {
    // Each part of the name plate, the coin, the cookie cutter and the
    // revolved S is a closed solid that passes through nothing, itself
    // included.
    SwpModel m;
    for (const auto& [name, surface] :
         {std::pair("nameplate.swp", "base"), std::pair("nameplate.swp", "letters"), std::pair("coin.swp", "disc"),
          std::pair("coin.swp", "rim"), std::pair("coin.swp", "relief"), std::pair("cookie-cutter.swp", "blade"),
          std::pair("cookie-cutter.swp", "lip"), std::pair("glyph.swp", "vase")}) {
        SCOPED_TRACE(std::string(name) + " " + surface);
        expectCleanSolid(exampleSurface(name, surface, m));
    }
    // The letters stand on the plate's top; the coin's relief and rim on
    // the disc's face.
    const auto lowest = [](const SurfaceMesh<double>& s) {
        double z = 1e300;
        for (const auto& p : s.mesh.positions) z = std::min(z, p.z);
        return z;
    };
    const auto highest = [](const SurfaceMesh<double>& s) {
        double z = -1e300;
        for (const auto& p : s.mesh.positions) z = std::max(z, p.z);
        return z;
    };
    EXPECT_EQ(lowest(exampleSurface("nameplate.swp", "letters", m)),
              highest(exampleSurface("nameplate.swp", "base", m)));
    EXPECT_EQ(lowest(exampleSurface("coin.swp", "relief", m)), highest(exampleSurface("coin.swp", "disc", m)));
    EXPECT_EQ(lowest(exampleSurface("coin.swp", "rim", m)), highest(exampleSurface("coin.swp", "disc", m)));
    // The text is the word, in DejaVu Sans Bold: five glyphs.
    EXPECT_EQ(m.objects.empty() ? 0u : example("nameplate.swp").objects[0].text.size(), 5u);
}

}  // namespace
}  // namespace swept::test
