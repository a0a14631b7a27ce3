// Conformance with the MIT 6.837 reference solution (reference README §8):
// every reference OBJ is reproduced by `swept build --compat mit6837` with the
// same vertex count and face list, positions within 2e-5 and normals within
// 1e-4, and every frame table by `swept sample --frames mit`.
#include <dirent.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "swept/mesh/check.h"
#include "swept/scene/build.h"
#include "swept/scene/swp_parse.h"
#include "test_support.h"

namespace swept::test {
namespace {

constexpr double kPositionTolerance = 2e-5;
constexpr double kNormalTolerance = 1e-4;

std::vector<std::string> listDir(const std::string& dir, const std::string& suffix) {
    std::vector<std::string> out;
    if (DIR* d = ::opendir(dir.c_str())) {
        while (const dirent* e = ::readdir(d)) {
            const std::string name = e->d_name;
            if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
                out.push_back(name);
        }
        ::closedir(d);
    }
    std::sort(out.begin(), out.end());
    return out;
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

/// Where each reference SWP's outputs live.
struct Case {
    std::string swpFolder;
    std::string objFolder;
    std::string stem;
};

std::vector<Case> referenceCases(const std::string& ref) {
    std::vector<Case> cases;
    auto add = [&](const std::string& swp, const std::string& obj) {
        for (const std::string& f : listDir(ref + "/" + swp, ".swp"))
            cases.push_back({swp, obj, f.substr(0, f.size() - 4)});
    };
    add("swp", "obj");
    add("swp-derived", "obj-derived");
    add("edge", "edge");
    cases.push_back({"swp-student", "obj-student", "mystery"});
    cases.push_back({"swp-student", "obj-student", "pawn"});
    return cases;
}

double maxDifference(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
    double m = 0.0;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
        for (int k = 0; k < 3; ++k) m = std::max(m, std::abs(a[i][k] - b[i][k]));
    return m;
}

bool allFinite(const std::vector<glm::dvec3>& v) {
    for (const auto& p : v)
        for (int k = 0; k < 3; ++k)
            if (!std::isfinite(p[k])) return false;
    return true;
}

TEST(Conformance, EveryReferenceObjIsReproduced) {
    SWEPT_REQUIRE_REFERENCE(ref);
    const std::string out = makeTempDir();
    std::size_t compared = 0;
    for (const Case& c : referenceCases(ref)) {
        SCOPED_TRACE(c.swpFolder + "/" + c.stem + ".swp");
        const std::string prefix = out + "/" + c.stem;
        const RunResult run = runSwept({"build", "--compat", "mit6837", "-q",
                                        ref + "/" + c.swpFolder + "/" + c.stem + ".swp", "--prefix", prefix});
        for (const std::string& objName : listDir(ref + "/" + c.objFolder, ".obj")) {
            if (!startsWith(objName, c.stem + "_")) continue;
            // "closedtest-e" must not claim "closedtest-e-x_..." of another stem.
            const std::string surface = objName.substr(c.stem.size() + 1);
            bool otherStem = false;
            for (const Case& o : referenceCases(ref))
                if (o.stem.size() > c.stem.size() && startsWith(objName, o.stem + "_")) otherStem = true;
            if (otherStem) continue;
            SCOPED_TRACE(objName);
            ASSERT_EQ(run.status, 0) << run.err;
            std::string error;
            const auto expected = readObj(ref + "/" + c.objFolder + "/" + objName, &error);
            ASSERT_TRUE(expected) << error;
            const auto actual = readObj(prefix + "_" + surface, &error);
            ASSERT_TRUE(actual) << "swept did not write " << prefix + "_" + surface << ": " << error;
            ASSERT_EQ(actual->positions.size(), expected->positions.size());
            ASSERT_EQ(actual->normals.size(), expected->normals.size());
            ASSERT_EQ(actual->corners.size(), expected->corners.size());
            for (std::size_t k = 0; k < actual->corners.size(); ++k) {
                ASSERT_EQ(actual->corners[k].v, expected->corners[k].v) << "corner " << k;
                ASSERT_EQ(actual->corners[k].n, expected->corners[k].n) << "corner " << k;
            }
            if (c.stem == "tz-initial-tangent-z") {
                // The one documented difference: the reference has no fallback
                // when the first tangent is along z and writes NaN; swept
                // writes a valid frame there.
                EXPECT_NE(readFile(ref + "/" + c.objFolder + "/" + objName)->find("nan"), std::string::npos);
                EXPECT_TRUE(allFinite(actual->positions));
                EXPECT_TRUE(allFinite(actual->normals));
            } else {
                EXPECT_LE(maxDifference(actual->positions, expected->positions), kPositionTolerance);
                EXPECT_LE(maxDifference(actual->normals, expected->normals), kNormalTolerance);
            }
            ++compared;
        }
    }
    // Every reference mesh was compared: 7 course, 32 derived, 2 student, 15 edge-case.
    std::size_t total = 0;
    for (const char* folder : {"obj", "obj-derived", "obj-student", "edge"})
        total += listDir(ref + "/" + folder, ".obj").size();
    EXPECT_EQ(compared, total);
    EXPECT_EQ(total, 56u);
}

/// counts.tsv: v, f and bounding boxes of the two large student files that
/// are not stored (chess, cup), checked without writing them.
TEST(Conformance, LargeStudentModelsMatchCountsAndBounds) {
    SWEPT_REQUIRE_REFERENCE(ref);
    struct Expect {
        const char* stem;
        std::size_t v, f;
        glm::dvec3 lo, hi;
    };
    const Expect expects[] = {
        {"chess", 315090, 630000, {-2.03958, -1.35, -2.03834}, {2.03958, 4, 2.03834}},
        {"cup", 270090, 540000, {-0.733333, -1.71, -0.732887}, {0.733333, 1.41925, 0.732887}},
    };
    for (const Expect& e : expects) {
        SCOPED_TRACE(e.stem);
        const auto text = readFile(ref + "/swp-student/" + e.stem + ".swp");
        ASSERT_TRUE(text);
        const ParseResult parsed = parseSwp(*text, e.stem);
        ASSERT_TRUE(parsed.model);
        const auto index = parsed.model->find(e.stem);
        ASSERT_TRUE(index);
        BuildOptions options;
        options.convention = Convention::Mit6837;
        const SurfaceMesh<float> s = buildSurface<float>(*parsed.model, *index, options);
        EXPECT_EQ(s.mesh.vertexCount(), e.v);
        EXPECT_EQ(s.mesh.triangleCount(), e.f);
        glm::dvec3 lo(INFINITY), hi(-INFINITY);
        for (const auto& p : s.mesh.positions) {
            lo = glm::min(lo, glm::dvec3(p));
            hi = glm::max(hi, glm::dvec3(p));
        }
        // The table prints 6 significant digits.
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(lo[k], e.lo[k], 1e-5);
            EXPECT_NEAR(hi[k], e.hi[k], 1e-5);
        }
    }
}

/// Frames recovered from the reference's probe meshes (frames/*.csv).
TEST(Conformance, FrameTablesAreReproducedBySampleFramesMit) {
    SWEPT_REQUIRE_REFERENCE(ref);
    struct Table {
        const char* csv;
        const char* swp;
        const char* curve;
    };
    const Table tables[] = {
        {"core_bez2c", "swp-derived/core-probe.swp", "bez2c"},
        {"core_bsp2c", "swp-derived/core-probe.swp", "bsp2c"},
        {"core_bez3c", "swp-derived/core-probe.swp", "bez3c"},
        {"core_bsp3c", "swp-derived/core-probe.swp", "bsp3c"},
        {"circles_c30", "swp-derived/circles-probe.swp", "c30"},
        {"circles_c50", "swp-derived/circles-probe.swp", "c50"},
        {"flircle_sweep", "swp/flircle.swp", "sweep"},
        {"florus_sweep", "swp/florus.swp", "sweep"},
        {"gentorus_sweep", "swp/gentorus.swp", "sweep"},
        {"tor_sweep", "swp/tor.swp", "sweep"},
        {"weird_sweep", "swp/weird.swp", "sweep"},
        {"weirder_sweep", "swp/weirder.swp", "sweep"},
    };
    auto parseCsv = [](const std::string& text) {
        std::vector<std::vector<double>> rows;
        std::istringstream in(text);
        std::string line;
        std::getline(in, line);  // header
        while (std::getline(in, line)) {
            if (line.empty()) continue;
            std::vector<double> row;
            std::istringstream cells(line);
            std::string cell;
            while (std::getline(cells, cell, ',')) row.push_back(std::strtod(cell.c_str(), nullptr));
            rows.push_back(row);
        }
        return rows;
    };
    for (const Table& t : tables) {
        SCOPED_TRACE(t.csv);
        const auto expectedText = readFile(ref + "/frames/" + t.csv + ".csv");
        ASSERT_TRUE(expectedText);
        // reference columns: i,Vx,Vy,Vz,Nx,Ny,Nz,Bx,By,Bz,Tx,Ty,Tz
        const auto expected = parseCsv(*expectedText);
        const RunResult run = runSwept({"sample", "--frames", "mit", ref + "/" + t.swp, "--curve", t.curve});
        ASSERT_EQ(run.status, 0) << run.err;
        ASSERT_TRUE(startsWith(run.out, "i,x,y,z,tx,ty,tz,nx,ny,nz,bx,by,bz\n"));
        // ours: i,x,y,z,tx,ty,tz,nx,ny,nz,bx,by,bz
        const auto actual = parseCsv(run.out);
        ASSERT_EQ(actual.size(), expected.size());
        for (std::size_t i = 0; i < actual.size(); ++i) {
            ASSERT_EQ(actual[i].size(), 13u);
            ASSERT_EQ(expected[i].size(), 13u);
            for (int k = 0; k < 3; ++k) {
                EXPECT_NEAR(actual[i][1 + k], expected[i][1 + k], kPositionTolerance) << "V, sample " << i;
                EXPECT_NEAR(actual[i][7 + k], expected[i][4 + k], kNormalTolerance) << "N, sample " << i;
                EXPECT_NEAR(actual[i][10 + k], expected[i][7 + k], kNormalTolerance) << "B, sample " << i;
                EXPECT_NEAR(actual[i][4 + k], expected[i][10 + k], 2 * kNormalTolerance) << "T, sample " << i;
            }
        }
    }
}

/// Reference README §6.5: what the course's program does on bad input, and
/// what swept does instead.
TEST(Conformance, EdgeCasesGiveLocatedErrorsInsteadOfSilence) {
    SWEPT_REQUIRE_REFERENCE(ref);
    struct Edge {
        const char* file;
        const char* location;  // file:line:column prefix of the first error
        const char* words;     // part of the message
    };
    // The course exits 0 and writes nothing for the first three (it even
    // reports success for the comma), and 255 for the others.
    const Edge edges[] = {
        {"bad-comma-separated", ":2:3: error: ", "numbers are separated by blanks, not commas"},
        {"err-bez-not-3n1", ":1:11: error: ", "has 5 control points; a piecewise cubic Bezier needs 3k+1"},
        {"err-bsp-too-few", ":1:11: error: ", "has 3 control points; a cubic B-spline needs at least 4"},
        {"err-duplicate-name", ":6:6: error: ", "name 'a' is already used by the bez2 at 1:6"},
        {"err-missing-profile", ":1:11: error: ", "refers to 'nosuch', which is not defined"},
        {"err-srev-3d-profile", ":6:11: error: ", "must be a 2D curve (bez2, bsp2, circ, bezier2, "},
    };
    const std::string out = makeTempDir();
    for (const Edge& e : edges) {
        SCOPED_TRACE(e.file);
        const std::string path = ref + "/edge/" + e.file + ".swp";
        const RunResult run = runSwept({"build", path, "-o", out + "/" + e.file + ".obj"});
        EXPECT_EQ(run.status, 1);
        EXPECT_NE(run.err.find(path + e.location), std::string::npos) << run.err;
        EXPECT_NE(run.err.find(e.words), std::string::npos) << run.err;
        EXPECT_FALSE(readFile(out + "/" + e.file + ".obj")) << "nothing may be written";
    }
    // Comments and capitalised keywords are swept extensions: accepted, and
    // in --compat mode pointed out as something the course rejects.
    for (const char* file : {"err-comment", "err-uppercase-keyword"}) {
        SCOPED_TRACE(file);
        const RunResult run =
            runSwept({"sample", "--compat", "mit6837", ref + "/edge/" + file + ".swp", "--curve", "a"});
        EXPECT_EQ(run.status, 0) << run.err;
        EXPECT_NE(run.err.find("the course's program rejects"), std::string::npos) << run.err;
    }
}

/// The reference's own meshes measured by swept's checks: the README counts
/// 1762 inverted faces in flircle and zero-area triangles on the axis.
TEST(Conformance, MeshChecksFindTheKnownFlawsOfReferenceMeshes) {
    SWEPT_REQUIRE_REFERENCE(ref);
    auto load = [&](const std::string& rel) {
        std::string error;
        const auto obj = readObj(ref + "/" + rel, &error);
        EXPECT_TRUE(obj) << error;
        Mesh64 m;
        if (!obj) return m;
        m.positions.assign(obj->positions.begin(), obj->positions.end());
        m.normals.assign(obj->normals.begin(), obj->normals.end());
        for (const auto& c : obj->corners) {
            m.indices.push_back(static_cast<std::uint32_t>(c.v));
            m.normalIndices.push_back(static_cast<std::uint32_t>(c.n));
        }
        return m;
    };
    EXPECT_EQ(checkMesh(load("obj/flircle_flircle.obj")).invertedFaces, 1762u);
    // The wineglass profile starts exactly on the axis (90 collapsed
    // triangles) and ends within float rounding of it (x = 7.45e-09: 90
    // slivers 5e-10 wide).
    const MeshCheck wineglass = checkMesh(load("obj/wineglass_wineglass.obj"));
    EXPECT_EQ(wineglass.degenerate, 90u);
    EXPECT_EQ(wineglass.slivers, 90u);
    EXPECT_EQ(checkMesh(load("obj-derived/dragonfly-named_thoraxrev.obj")).degenerate, 180u);
    EXPECT_EQ(checkMesh(load("obj/tor_fbf.obj")).invertedFaces, 0u);
}

}  // namespace
}  // namespace swept::test
