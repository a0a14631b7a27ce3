// The figure kinds of the model (text, svg): parsed with located errors,
// written back as they were read, read from their font or file when the
// model is loaded, and built wherever a profile stands: extruded into
// solids of genus and volume the outlines decide, revolved with their holes
// as cavities, swept as profiles with holes, and followed as sweep paths.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "font_support.h"
#include "swept/io.h"
#include "swept/io/model_files.h"
#include "swept/mesh/check.h"
#include "swept/mesh/intersections.h"
#include "swept/scene/budget.h"
#include "swept/scene/exact_form.h"
#include "swept/scene/swp_format.h"
#include "test_support.h"

namespace swept::test {
namespace {

const std::string kFigures = std::string(SWEPT_SOURCE_DIR) + "/tests/data/figures";

/// The model parsed and its files read (relative to tests/data/figures),
/// failing the test on any error.
SwpModel loaded(const std::string& text, std::vector<Diagnostic>* warnings = nullptr) {
    ParseResult r = parseSwp(text, kFigures + "/model.swp");
    for (const Diagnostic& d : r.errors) ADD_FAILURE() << formatDiagnostic(d);
    SwpModel model = r.model.value_or(SwpModel{});
    const ModelFileMessages files = loadModelFileMessages(model, kFigures + "/model.swp");
    for (const Diagnostic& d : files.errors) ADD_FAILURE() << formatDiagnostic(d);
    if (warnings) *warnings = files.warnings;
    return model;
}

std::string firstParseError(const std::string& text) {
    const ParseResult r = parseSwp(text, "bad.swp");
    return r.errors.empty() ? std::string() : formatDiagnostic(r.errors.front());
}

std::string firstLoadError(const std::string& text) {
    ParseResult r = parseSwp(text, kFigures + "/bad.swp");
    if (!r.model) return r.errors.empty() ? "no model" : formatDiagnostic(r.errors.front());
    const std::vector<Diagnostic> errors = loadModelFiles(*r.model, kFigures + "/bad.swp");
    return errors.empty() ? std::string() : formatDiagnostic(errors.front());
}

/// The polygon of a closed path's samples (the closing sample, which
/// repeats the first, left out).
std::vector<Point2> polygonOf(const SampledPath& path) {
    std::vector<Point2> polygon;
    for (const CurveSample& c : path.samples) polygon.emplace_back(c.position.x, c.position.y);
    polygon.pop_back();
    return polygon;
}

/// The area the rule fills, from the sampled closed paths' polygons: under
/// nonzero with the font's consistent winding, the sum of signed areas up
/// to the outlines' sign.
double filledArea(const SwpObject& figure, const BuildOptions& options) {
    double area = 0.0;
    for (const SampledPath& path : sampleFigure(figure, options)) {
        const std::vector<Point2> polygon = polygonOf(path);
        area += signedArea(Span<const Point2>(polygon.data(), polygon.size()));
    }
    return std::abs(area);
}

void expectClosedSolid(const SurfaceMesh<double>& s, const std::string& what) {
    const MeshCheck c = checkMesh(s.mesh);
    EXPECT_TRUE(s.closed) << what;
    EXPECT_TRUE(c.watertight()) << what;
    EXPECT_EQ(c.nonManifoldEdges + c.misorientedEdges + c.invertedFaces + c.degenerate, 0u) << what;
    EXPECT_GT(c.signedVolume, 0.0) << what;
}

Mesh asFloat(const BasicMesh<double>& m) {
    Mesh out;
    for (const auto& p : m.positions) out.positions.emplace_back(p);
    out.indices = m.indices;
    return out;
}

TEST(FigureModel, ExtrudedLettersHaveTheGenusOfTheirHolesAndVolumeAreaTimesDepth) {
    SWEPT_REQUIRE_DEJAVU();
    // o: one hole (genus 1, Euler characteristic 0); B: two (genus 2, -2);
    // 8, g and & (one counter in DejaVu Sans): the same rule. z= lifts it;
    // the text's own tolerance= samples it, the extrusion giving none.
    for (const auto& [letters, euler] : {std::pair("o", 0L), std::pair("B", -2L), std::pair("8", -2L),
                                         std::pair("g", 0L), std::pair("&", 0L), std::pair("oB", -2L)}) {
        const SwpModel model = loaded(std::string("text t 4 \"") + letters + "\" font=" + kDejaVuSans +
                                      " size=10 tolerance=0.001\nextrude e 1 2 1 t z=0.5\n");
        const std::size_t k = model.find("e").value();
        const SurfaceMesh<double> s = buildSurface<double>(model, k, {});
        expectClosedSolid(s, letters);
        EXPECT_EQ(eulerCharacteristic(asFloat(s.mesh)), euler) << letters;
        SwpObject contours = model.objects[model.find("t").value()];
        contours.steps = 1;
        const double area = filledArea(contours, {});
        EXPECT_NEAR(checkMesh(s.mesh).signedVolume, 2.0 * area, 1e-9 * area) << letters;
        double lowest = 1e300, highest = -1e300;
        for (const auto& p : s.mesh.positions) lowest = std::min(lowest, p.z), highest = std::max(highest, p.z);
        EXPECT_EQ(lowest, 0.5);
        EXPECT_EQ(highest, 2.5);
    }
}

TEST(FigureModel, CffLettersWindTheOtherWayAndExtrudeAlike) {
    // FreeSerif's CFF outlines run counter-clockwise round their outsides,
    // TrueType's clockwise: the nonzero rule fills both alike.
    SWEPT_REQUIRE_FREESERIF();
    // FreeSerif's g has two bowls: genus 2.
    for (const auto& [letters, euler] : {std::pair("o", 0L), std::pair("B", -2L), std::pair("g", -2L)}) {
        const SwpModel model = loaded(std::string("text t 4 \"") + letters + "\" font=" + kFreeSerif +
                                      " size=10 tolerance=0.001\nextrude e 1 2 1 t\n");
        const SwpObject& t = model.objects[0];
        double outer = 0.0;  // the signed area of the largest contour
        for (const SampledPath& path : sampleFigure(t, {})) {
            const std::vector<Point2> polygon = polygonOf(path);
            const double a = signedArea(Span<const Point2>(polygon.data(), polygon.size()));
            if (std::abs(a) > std::abs(outer)) outer = a;
        }
        EXPECT_GT(outer, 0.0) << letters;
        const SurfaceMesh<double> s = buildSurface<double>(model, 1, {});
        expectClosedSolid(s, letters);
        EXPECT_EQ(eulerCharacteristic(asFloat(s.mesh)), euler) << letters;
        SwpObject contours = t;
        contours.steps = 1;  // as the extrusion samples it
        const double area = filledArea(contours, {});
        EXPECT_NEAR(checkMesh(s.mesh).signedVolume, 2.0 * area, 1e-9 * area) << letters;
    }
}

TEST(FigureModel, BevelledLettersStayClosedSolidsOfTheirGenus) {
    SWEPT_REQUIRE_DEJAVU();
    for (const auto& [letters, euler] : {std::pair("o", 0L), std::pair("B", -2L), std::pair("swept", 6L)}) {
        const SwpModel model =
            loaded(std::string("text t 4 \"") + letters + "\" font=" + kDejaVuSans +
                   " size=10 tolerance=0.001\nextrude plain 1 2 1 t\nextrude e 1 2 1 t bevel=0.15\n");
        const SurfaceMesh<double> s = buildSurface<double>(model, 2, {});
        expectClosedSolid(s, letters);
        EXPECT_EQ(eulerCharacteristic(asFloat(s.mesh)), euler) << letters;
        // The chamfer takes a little off the top edge: less volume than
        // without it, and no more than the outline's perimeter times b^2/2.
        const double plain = checkMesh(buildSurface<double>(model, 1, {}).mesh).signedVolume;
        const double bevelled = checkMesh(s.mesh).signedVolume;
        EXPECT_LT(bevelled, plain) << letters;
        EXPECT_GT(bevelled, 0.9 * plain) << letters;
    }
    // Every letter and digit of DejaVu Sans takes a bevel of 0.8% of the em
    // (moved points that fold near corners merged): a clean solid each.
    const SwpModel alphabet = loaded(
        "text t 4 \"abcdefghijklmnopqrstuvwxyz\\nABCDEFGHIJKLMNOPQRSTUVWXYZ\\n0123456789&@%?!\" font=" + kDejaVuSans +
        " size=10 tolerance=0.001\nextrude e 1 2 1 t bevel=0.08\n");
    expectClosedSolid(buildSurface<double>(alphabet, 1, {}), "alphabet");
    EXPECT_EQ(firstParseError("circ c 8 1\nextrude e 4 1 1 c bevel=1\n"),
              "bad.swp:2:25: error: bevel= of extrude 'e' is 1, not less than its DEPTH 1; the chamfer must leave "
              "some wall below it");
}

TEST(FigureModel, KernedLettersThatOverlapAreOneSolid) {
    SWEPT_REQUIRE_DEJAVU();
    // DejaVu Sans kerns these pairs into each other (f's hook over T's bar,
    // the two T bars end to end, an arm of Y on the other's): their outlines
    // cross or touch, and the extrusion takes their union.
    for (const char* pair : {"fT", "TT", "YY", "TY", "KT", "KA", "fY", "fV"}) {
        const SwpModel model = loaded(std::string("text t 4 \"") + pair + "\" font=" + kDejaVuSans +
                                      " size=13.889 tolerance=0.013889\nextrude e 1 2 1 t\n");
        const SurfaceMesh<double> s = buildSurface<double>(model, 1, {});
        expectClosedSolid(s, pair);
        EXPECT_FALSE(findSelfIntersections(asFloat(s.mesh)).intersects()) << pair;
    }
}

TEST(FigureModel, ExtrudedTextIsWithinTheToleranceOfItsGlyphs) {
    SWEPT_REQUIRE_DEJAVU();
    // Every wall vertex lies on the polyline of the glyphs' samples, and
    // every sample is within the tolerance of the exact outline: the volume
    // converges to the exact area times depth as the tolerance shrinks.
    double previous = 0.0;
    for (const double tolerance : {1e-2, 1e-3, 1e-4, 1e-5}) {
        const SwpModel model = loaded("text t 1 \"Sg\" font=" + kDejaVuSans +
                                      " size=10 tolerance=" + std::to_string(tolerance) + "\nextrude e 1 1 1 t\n");
        const double volume = checkMesh(buildSurface<double>(model, 1, {}).mesh).signedVolume;
        if (previous > 0.0) {
            EXPECT_LT(std::abs(volume - previous), 200.0 * tolerance) << tolerance;
        }
        previous = volume;
    }
}

TEST(FigureModel, ARevolvedGlyphKeepsItsHoleAsACavity) {
    SWEPT_REQUIRE_DEJAVU();
    const SwpModel model =
        loaded("text o 8 \"o\" font=" + kDejaVuSans + " size=4\nsrev ring 64 o\nsrev outer 64 o caps=no\n");
    const SurfaceMesh<double> s = buildSurface<double>(model, 1, {});
    expectClosedSolid(s, "revolved o");
    // Two closed surfaces (the outline's torus and the hole's), Euler 0 each.
    EXPECT_EQ(eulerCharacteristic(asFloat(s.mesh)), 0);
    // The cavity is turned inward: the volume is the outline's torus less
    // the hole's, both positive by Pappus, so less than the outline's alone.
    const SwpObject& o = model.objects[0];
    std::vector<SampledPath> paths = sampleFigure(o, {});
    ASSERT_EQ(paths.size(), 2u);
    double volumes[2];
    for (int k = 0; k < 2; ++k) {
        SurfaceMesh<double> alone =
            revolveProfile<double>(paths[std::size_t(k)].samples, revolveParamsOf(model, 1, {}));
        volumes[k] = checkMesh(alone.mesh).signedVolume;
        EXPECT_GT(volumes[k], 0.0);
    }
    EXPECT_NEAR(checkMesh(s.mesh).signedVolume, std::abs(volumes[0] - volumes[1]), 1e-9 * volumes[0]);
}

TEST(FigureModel, APartTurnOfAGlyphIsCappedWithItsHoles) {
    SWEPT_REQUIRE_DEJAVU();
    // Each end is one cap: the outline with the hole in it, facing back
    // along the turn and forward. With the full turn's angle per band, the
    // wedges are three quarters of the whole, exactly, and a B's two holes
    // are capped as one with its outline.
    const SwpModel model =
        loaded("text o 8 \"o\" font=" + kDejaVuSans +
               " size=4\nsrev whole 48 o\nsrev part 48 o angle=270\ntext b 8 \"B\" font=" + kDejaVuSans +
               " size=4\nsrev bpart 48 b angle=-120\n");
    const SurfaceMesh<double> whole = buildSurface<double>(model, 1, {});
    const SurfaceMesh<double> part = buildSurface<double>(model, 2, {});
    expectClosedSolid(part, "o turned 270 degrees");
    EXPECT_NEAR(checkMesh(part.mesh).signedVolume, 0.75 * checkMesh(whole.mesh).signedVolume,
                1e-9 * checkMesh(whole.mesh).signedVolume);
    // A solid of genus 1 now (the hole's tunnel is cut open at the ends).
    EXPECT_EQ(eulerCharacteristic(asFloat(part.mesh)), 0);
    const SurfaceMesh<float> b = buildSurface<float>(model, 4, {});
    const MeshCheck c = checkMesh(b.mesh);
    EXPECT_TRUE(b.closed);
    EXPECT_TRUE(c.watertight());
    EXPECT_EQ(c.invertedFaces + c.misorientedEdges + c.degenerate, 0u);
    EXPECT_GT(c.signedVolume, 0.0);
}

TEST(FigureModel, SweptTextIsOneClosedTubePerOutlineWithItsHoles) {
    SWEPT_REQUIRE_DEJAVU();
    // "Bi": B's outline with its two holes, i's stem and dot: three solids.
    const SwpModel model = loaded("text t 4 \"Bi\" font=" + kDejaVuSans +
                                  " size=1\nbez3 path 8 4 [0 0 0] [0 0 1] [0 1 2] [0 0 3]\ngcyl g t path\n");
    const SurfaceMesh<double> s = buildSurface<double>(model, 2, {});
    expectClosedSolid(s, "swept Bi");
    EXPECT_EQ(eulerCharacteristic(asFloat(s.mesh)), 2 * 3 - 2 * 2);
}

TEST(FigureModel, AFigureIsASweepPathForEachOfItsPaths) {
    // A small circle swept along the SVG's round circle (r = 30 user units,
    // scale 0.01: 0.3): a torus, volume 2 pi^2 R r^2 in the limit.
    const SwpModel model = loaded(
        "svg round 64 shapes.svg id=round scale=0.01\ncirc tube 64 0.02\n"
        "gcyl torus tube round\n");
    const SurfaceMesh<double> s = buildSurface<double>(model, 2, {});
    expectClosedSolid(s, "torus");
    const double exact = 2 * M_PI * M_PI * 0.3 * 0.02 * 0.02;
    EXPECT_NEAR(checkMesh(s.mesh).signedVolume, exact, 0.01 * exact);
}

TEST(FigureModel, AnSvgElementIsPickedByIdAndScaled) {
    std::vector<Diagnostic> warnings;
    const SwpModel model = loaded(
        "svg star 8 shapes.svg id=star scale=0.1\nsvg all 8 shapes.svg\n"
        "extrude coin 4 0.2 1 star\nextrude every 4 0.1 1 all\n",
        &warnings);
    const SwpObject& star = model.objects[0];
    ASSERT_EQ(star.figure.paths.size(), 2u);
    EXPECT_EQ(star.figure.rule, FillRule::EvenOdd);
    // The viewBox alone: user units as they are, y up; the top point (0, -40) at 0.1.
    double top = -1e300;
    for (const BezierPiece& piece : star.figure.paths[0].chain.pieces)
        for (const Point3& p : piece.cp) top = std::max(top, p.y);
    EXPECT_DOUBLE_EQ(top, 4.0);
    expectClosedSolid(buildSurface<double>(model, 2, {}), "coin");
    // Every element: the star's two paths, the circle and the open arc,
    // which an extrusion leaves out with a warning.
    EXPECT_EQ(model.objects[1].figure.paths.size(), 4u);
    ASSERT_FALSE(warnings.empty());
    EXPECT_NE(warnings.back().message.find("leaves out the 1 open path"), std::string::npos) << warnings.back().message;
}

TEST(FigureModel, WritesBackAsItWasRead) {
    const std::string text =
        "text sign 4 \"Say \\\"hi\\\"\\n\\\\ there\" tolerance=0.01 font=\"DejaVu Sans:bold\" size=2 spacing=0.1 "
        "line=1.5 align=center\n\nsvg logo 8 \"my logo.svg\" scale=0.5 id=star\n\nextrude e 4 1 2 sign logo z=-1\n";
    const ParseResult r = parseSwp(text, "f.swp");
    ASSERT_TRUE(r.model) << (r.errors.empty() ? "" : formatDiagnostic(r.errors.front()));
    const SwpObject& sign = r.model->objects[0];
    EXPECT_EQ(sign.text, "Say \"hi\"\n\\ there");
    EXPECT_EQ(sign.font, "DejaVu Sans:bold");
    EXPECT_EQ(sign.align, TextAlign::Center);
    EXPECT_EQ(sign.lineSpacing, 1.5);
    EXPECT_EQ(r.model->objects[1].file, "my logo.svg");
    EXPECT_EQ(r.model->objects[2].base, -1.0);
    EXPECT_EQ(formatSwp(*r.model), text);
}

TEST(FigureModel, ErrorsAreLocated) {
    EXPECT_EQ(firstParseError("text t 4 \"open\nextrude e 1 1 1 t\n"),
              "bad.swp:1:10: error: the text of text 't' has no closing quote on its line (write \\n for a line "
              "break, \\\" for a quote)");
    EXPECT_EQ(firstParseError("text t 4 hello\n"),
              "bad.swp:1:10: error: expected the text of text 't' in double quotes, like \"Hello\", found 'hello'");
    EXPECT_EQ(firstParseError("text t 4 \"a\\qb\"\n"),
              "bad.swp:1:12: error: the text of text 't' has an unknown escape '\\q'; write \\\" for a quote, \\\\ "
              "for a backslash, \\n for a line break, \\t for a tab");
    EXPECT_EQ(firstParseError("text t 4 \"\"\n"),
              "bad.swp:1:10: error: the text of text 't' is empty; there is nothing to outline");
    EXPECT_EQ(firstParseError("text t 4 \"a\" size=0\n"),
              "bad.swp:1:19: error: size= of text 't' must be greater than 0, found '0'");
    EXPECT_EQ(firstParseError("text t 4 \"a\" align=middle\n"),
              "bad.swp:1:20: error: align= of text 't' must be left, center or right, found 'middle'");
    EXPECT_NE(firstParseError("text t 4 \"ab\"\ntext u 4 \"cd\"\nloft l 4 1 2 t u\n")
                  .find("bad.swp:3:14: error: the section of loft 'l' refers to 't', the text at 1:6, which is a "
                        "figure of several paths"),
              std::string::npos);
    EXPECT_EQ(firstLoadError("svg s 4 shapes.svg id=stra\n"),
              kFigures + "/bad.swp:1:9: error: the SVG file of svg 's', '" + kFigures +
                  "/shapes.svg', draws no element with id 'stra' (did you mean 'star'?)");
    EXPECT_EQ(
        firstLoadError("svg s 4 missing.svg\n").rfind(kFigures + "/bad.swp:1:9: error: the SVG file of svg 's'", 0),
        0u);
    EXPECT_NE(firstLoadError("svg s 4 shapes.svg id=arc\nextrude e 4 1 1 s\n")
                  .find("bad.swp:2:17: error: the contour svg 's' of extrude 'e' has no closed path"),
              std::string::npos);
    EXPECT_NE(
        firstLoadError("text t 4 \"a\" font=/no/such/font.ttf\n").find("bad.swp:1:10: error: the font of text 't'"),
        std::string::npos);
}

TEST(FigureModel, AMissingGlyphIsAWarningAndBlanksAloneAnError) {
    SWEPT_REQUIRE_DEJAVU();
    std::vector<Diagnostic> warnings;
    (void)loaded("text t 4 \"a\xe4\xb8\xad\" font=" + kDejaVuSans + "\n", &warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].message.find("has no glyph for U+4E2D"), std::string::npos) << warnings[0].message;
    EXPECT_NE(firstLoadError("text t 4 \"   \" font=" + kDejaVuSans + "\n").find("has no outline"), std::string::npos);
}

TEST(FigureModel, ExactFormsAndMemoryEstimates) {
    SWEPT_REQUIRE_DEJAVU();
    const SwpModel model = loaded("text t 4 \"oB\" font=" + kDejaVuSans +
                                  " size=10\nextrude e 4 1 1 t\nsrev r 32 t\nbez3 p 4 4 [0 0 0] [0 0 1] [0 1 2] [0 0 "
                                  "3]\ngcyl g t p\n");
    // Extruded: one ruled wall per contour (o 2, B 3); revolved: one
    // surface of revolution per contour; a figure itself: its curves.
    EXPECT_EQ(exactFormOf(model, 1, {}, 0.0).surfaces.size(), 5u);
    EXPECT_EQ(exactFormOf(model, 2, {}, 0.0).surfaces.size(), 5u);
    EXPECT_EQ(exactFormOf(model, 0, {}, 0.0).curves.size(), 5u);
    EXPECT_FALSE(exactFormOf(model, 4, {}, 1e-3).exists());
    // Each estimate bounds what building takes: the mesh it makes.
    for (const std::size_t k : {std::size_t(1), std::size_t(2), std::size_t(4)}) {
        const SurfaceMemory m = surfaceMemory(model, k, {});
        const SurfaceMesh<float> s = buildSurface<float>(model, k, {});
        EXPECT_GE(m.vertices, s.mesh.positions.size()) << k;
        EXPECT_GE(m.corners, s.mesh.indices.size()) << k;
        EXPECT_GE(m.mesh, s.mesh.byteSize()) << k;
    }
}

}  // namespace
}  // namespace swept::test
