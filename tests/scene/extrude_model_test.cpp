// The extrude kind of the model: parsed with located errors, written back
// as it was read, built into a closed solid of volume area × depth (even-
// odd: a curve inside another is a hole, whichever way it runs), its STEP
// form each curve ruled to its copy at the depth, its memory estimated.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "swept/io.h"
#include "swept/mesh/check.h"
#include "swept/scene/budget.h"
#include "swept/scene/exact_form.h"
#include "test_support.h"

namespace swept::test {
namespace {

constexpr const char* kWasher = R"(circ rim 64 2
circ bore 64 1
bezier2 tab 8 1 5 [3 -0.5] [4 -0.5] [4 0.5] [3 0.5] [3 -0.5]
extrude washer 32 0.5 2 rim bore
extrude tag 8 0.25 1 tab caps=no tolerance=0.001
)";

SwpModel parsed(const std::string& text) {
    ParseResult r = parseSwp(text, "extrude.swp");
    for (const Diagnostic& d : r.errors) ADD_FAILURE() << formatDiagnostic(d);
    return r.model.value_or(SwpModel{});
}

std::string firstError(const std::string& text) {
    const ParseResult r = parseSwp(text, "bad.swp");
    return r.errors.empty() ? std::string() : formatDiagnostic(r.errors.front());
}

TEST(ExtrudeModel, BuildsAClosedWasherOfAreaTimesDepth) {
    const SwpModel model = parsed(kWasher);
    const std::size_t k = model.find("washer").value();
    const SurfaceMesh<double> s = buildSurface<double>(model, k, {});
    const MeshCheck c = checkMesh(s.mesh);
    EXPECT_TRUE(s.closed);
    EXPECT_TRUE(c.watertight());
    EXPECT_EQ(c.nonManifoldEdges + c.misorientedEdges + c.invertedFaces + c.degenerate, 0u);
    // Both circles sampled 32 times a turn: the regular 32-gons' area.
    const double polygon = 0.5 * 32 * std::sin(2 * M_PI / 32);
    EXPECT_NEAR(c.signedVolume, polygon * (4.0 - 1.0) * 0.5, 1e-12);
    EXPECT_EQ(s.mesh.positions.size(), 2u * (32 + 32));
}

TEST(ExtrudeModel, WithoutCapsOnlyTheWallsWithinTheTolerance) {
    const SwpModel model = parsed(kWasher);
    const SurfaceMesh<double> s = buildSurface<double>(model, model.find("tag").value(), {});
    EXPECT_FALSE(s.closed);
    // A square's four straight pieces: 32 samples, of which only the corners
    // make walls (the others lie on the lines between them).
    EXPECT_EQ(checkMesh(s.mesh).boundaryEdges, 2u * 4);
}

TEST(ExtrudeModel, WritesBackAsItWasRead) {
    const SwpModel model = parsed(kWasher);
    const std::string text = formatSwp(model);
    EXPECT_NE(text.find("extrude washer 32 0.5 2 rim bore"), std::string::npos) << text;
    EXPECT_NE(text.find("extrude tag 8 0.25 1 tab"), std::string::npos) << text;
    const SwpModel again = parsed(text);
    ASSERT_EQ(again.objects.size(), model.objects.size());
    EXPECT_EQ(formatSwp(again), text);
}

TEST(ExtrudeModel, ErrorsNameTheirPlace) {
    const std::string curves =
        "circ a 16 1\nbezier2 open 4 1 3 [0 0] [1 0] [1 1]\nbezier3 space 4 1 2 [0 0 0] [1 1 1]\n";
    EXPECT_EQ(firstError(curves + "extrude e 8 0 1 a\n"),
              "bad.swp:4:13: error: the DEPTH of extrude 'e' must be greater than 0 (it extrudes along +z)");
    EXPECT_EQ(firstError(curves + "extrude e 8 1 0\n"),
              "bad.swp:4:15: error: extrude 'e' has no contour; an extrusion needs at least 1 closed curve");
    EXPECT_EQ(firstError(curves + "extrude e 8 1 1 open\n"),
              "bad.swp:4:17: error: the contour bezier2 'open' of extrude 'e' ends away from where it starts; an "
              "extrusion's contours must be closed curves");
    EXPECT_NE(firstError(curves + "extrude e 8 1 1 space\n").find("bad.swp:4:17: error: the contour of extrude 'e'"),
              std::string::npos)
        << firstError(curves + "extrude e 8 1 1 space\n");
    EXPECT_EQ(firstError(curves + "extrude e 8 1 2 a\n"),
              "bad.swp:5:1: error: unexpected end of file: expected contour 2 of 2 of extrude 'e'");
    EXPECT_NE(
        firstError(curves + "extrude e 8 1 1 b\n").find("refers to 'b', which is not defined (did you mean 'a'?)"),
        std::string::npos);
}

TEST(ExtrudeModel, ItsStepFormRulesEachCurveToItsCopyAtTheDepth) {
    const SwpModel model = parsed(kWasher);
    const ExactForm form = exactFormOf(model, model.find("washer").value());
    ASSERT_TRUE(form.exists()) << form.none;
    ASSERT_EQ(form.surfaces.size(), 2u);
    EXPECT_FALSE(form.omitted.empty());
    const Nurbs rim = exactCurveOf(model.objects[0]);
    const NurbsSurface& wall = form.surfaces[0];
    EXPECT_EQ(validate(wall), SurfaceError{});
    for (double u = rim.domain().lo; u <= rim.domain().hi; u += 0.37) {
        const Point3 p = rim.eval(u);
        EXPECT_LE(maxAbs(wall.eval(u, 0.0) - p), 1e-15);
        EXPECT_LE(maxAbs(wall.eval(u, 1.0) - (p + Vec3(0, 0, 0.5))), 1e-15);
        EXPECT_LE(maxAbs(wall.eval(u, 0.4) - (p + Vec3(0, 0, 0.2))), 1e-15);
    }
}

TEST(ExtrudeModel, TheMemoryEstimateHoldsTheMesh) {
    const SwpModel model = parsed(kWasher);
    for (const char* name : {"washer", "tag"}) {
        const std::size_t k = model.find(name).value();
        const SurfaceMemory m = surfaceMemory(model, k, {});
        const SurfaceMesh<float> s = buildSurface<float>(model, k, {});
        EXPECT_GE(m.vertices, s.mesh.positions.size()) << name;
        EXPECT_GE(m.normals, s.mesh.normals.size()) << name;
        EXPECT_GE(m.corners, s.mesh.indices.size()) << name;
        EXPECT_GE(m.mesh, s.mesh.byteSize()) << name;
    }
}

}  // namespace
}  // namespace swept::test
