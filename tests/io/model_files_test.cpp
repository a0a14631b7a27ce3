// The files a model refers to (io/model_files.h): bpt objects read their
// patches from a BPT file beside the model, and every way that can fail is
// an error at a place: the file name in the model, or the line and column
// in the BPT file.
#include <gtest/gtest.h>

#include <string>

#include "swept/io.h"
#include "test_support.h"

namespace swept::test {
namespace {

const char* kTwoPatches = "2\n1 1\n0 0 0  0 1 0\n1 0 0  1 1 0\n1 2\n1 0 0  1 0.5 0  1 1 0\n2 0 0  2 0.5 1  2 1 0\n";

SwpModel parsed(const std::string& text) {
    ParseResult r = parseSwp(text, "m.swp");
    EXPECT_TRUE(r.model) << (r.errors.empty() ? "" : r.errors.front().message);
    return r.model ? *r.model : SwpModel{};
}

TEST(ModelFiles, ABptFileBesideTheModelIsRead) {
    const std::string dir = makeTempDir();
    writeFile(dir, "two.bpt", kTwoPatches);
    const std::string model = writeFile(dir, "m.swp", "bpt t 4 two.bpt\n");
    SwpModel m = parsed("bpt t 4 two.bpt\n");
    const std::vector<Diagnostic> errors = loadModelFiles(m, model);
    ASSERT_TRUE(errors.empty()) << formatDiagnostic(errors.front());
    ASSERT_EQ(m.objects[0].patches.size(), 2u);
    EXPECT_EQ(m.objects[0].patches[1].degreeV, 2);
    EXPECT_EQ(m.objects[0].patches[1].points[4], Point3(2, 0.5, 1));
    // Built: the two patches share the edge x = 1 (a line, given once with
    // degree 1 and once with degree 2) and weld along it.
    const SurfaceMesh<double> s = buildSurface<double>(m, 0, BuildOptions{});
    const MeshCheck c = checkMesh(s.mesh);
    EXPECT_EQ(c.vertices, 5u * 5u + 5u * 4u);
    EXPECT_EQ(c.nonManifoldEdges, 0u);
    EXPECT_FALSE(s.closed);
}

TEST(ModelFiles, EveryFailureIsAnErrorAtItsPlace) {
    const std::string dir = makeTempDir();
    writeFile(dir, "bad.bpt", "1\n1 1\n0 0 0  0 1 0\n1 0 x  1 1 0\n");
    writeFile(dir, "empty.bpt", "0\n");
    const std::string model = dir + "/m.swp";
    struct Case {
        const char* text;
        std::string file;
        int line, column;
        std::string message;
    } cases[] = {
        {"bpt t 4 missing.bpt\n", model, 1, 9,
         "the BPT file of bpt 't': cannot read '" + dir + "/missing.bpt': No such file or directory"},
        {"bpt t 4 bad.bpt\n", dir + "/bad.bpt", 4, 5, ""},
        {"bpt t 4 empty.bpt\n", model, 1, 9, "the BPT file of bpt 't', '" + dir + "/empty.bpt', has no patches"},
        {"bpt t 4 .\n", model, 1, 9, "the BPT file of bpt 't', '" + dir + "/.', is a folder"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.text);
        SwpModel m = parsed(c.text);
        const std::vector<Diagnostic> errors = loadModelFiles(m, model);
        ASSERT_EQ(errors.size(), 1u);
        EXPECT_EQ(errors[0].file, c.file);
        EXPECT_EQ(errors[0].loc.line, c.line);
        EXPECT_EQ(errors[0].loc.column, c.column);
        if (!c.message.empty()) {
            EXPECT_EQ(errors[0].message, c.message);
        }
        EXPECT_TRUE(m.objects[0].patches.empty());
    }
}

TEST(ModelFiles, TheCommandLineReadsThemAndRefusesABrokenOne) {
    const std::string dir = makeTempDir();
    writeFile(dir, "two.bpt", kTwoPatches);
    writeFile(dir, "bad.bpt", "1\n1 1\n0 0 0\n");
    const std::string good = writeFile(dir, "good.swp", "bpt sheet 4 two.bpt\n");
    const RunResult ok = runSwept({"check", good});
    EXPECT_EQ(ok.status, 0) << ok.err;
    EXPECT_NE(ok.out.find("bpt 'sheet': 45 vertices, 64 triangles, open"), std::string::npos) << ok.out;
    const std::string broken = writeFile(dir, "broken.swp", "bpt sheet 4 bad.bpt\n");
    const std::string out = dir + "/out";
    const RunResult bad = runSwept({"build", broken, "-o", out});
    EXPECT_NE(bad.status, 0);
    EXPECT_NE(bad.err.find(dir + "/bad.bpt:4:1: error:"), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find("nothing written"), std::string::npos) << bad.err;
    EXPECT_FALSE(fileExists(out));
}

}  // namespace
}  // namespace swept::test
