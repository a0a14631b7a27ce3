// The swept program as a user runs it: exit statuses, outputs, and files.
#include <dirent.h>

#include <fstream>

#include <gtest/gtest.h>

#include "swept/scene/swp_parse.h"
#include "test_support.h"

namespace swept::test {
namespace {

const char* kTorus =
    "circ profile 16 0.5\n"
    "circ path 32 2\n"
    "gcyl torus profile path\n";

const char* kVase =
    "bsp2 vase-profile 6 8\n"
    "[0 -1] [0 -1] [-0.8 -1] [-1 -0.5] [-0.4 0.3] [-0.7 1] [-0.7 1] [-0.7 1]\n"
    "srev vase 24 vase-profile\n";

TEST(Cli, HelpOnEverySubcommandExitsZero) {
    for (const char* sub : {"build", "sample", "check", "demo"}) {
        SCOPED_TRACE(sub);
        const RunResult r = runSwept({sub, "--help"});
        EXPECT_EQ(r.status, 0);
        EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
    }
    EXPECT_EQ(runSwept({"--help"}).status, 0);
    EXPECT_EQ(runSwept({"--version"}).status, 0);
}

TEST(Cli, BadUsageExitsTwo) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "t.swp", kTorus);
    EXPECT_EQ(runSwept({}).status, 2);
    EXPECT_EQ(runSwept({"frobnicate"}).status, 2);
    EXPECT_EQ(runSwept({"build"}).status, 2);         // no model
    EXPECT_EQ(runSwept({"build", model}).status, 2);  // nowhere to write
    EXPECT_EQ(runSwept({"build", model, "-o", dir + "/a.obj", "--prefix", "p"}).status, 2);
    EXPECT_EQ(runSwept({"build", model, "-o", dir + "/a.obj", "--frames", "wobbly"}).status, 2);
    EXPECT_EQ(runSwept({"build", model, "-o", dir + "/a.obj", "--compat", "nasa"}).status, 2);
    EXPECT_EQ(runSwept({"build", model, "-o", dir + "/a.obj", "--max-memory", "lots"}).status, 2);
    EXPECT_EQ(runSwept({"sample", model, "--curve", "nosuch"}).status, 2);
    EXPECT_FALSE(fileExists(dir + "/a.obj"));
}

TEST(Cli, BuildWritesOneObjWithAnObjectPerSurface) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "m.swp", std::string(kTorus) + kVase);
    const RunResult r = runSwept({"build", model, "-o", dir + "/all.obj"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("gcyl 'torus'"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("srev 'vase'"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("wrote " + dir + "/all.obj"), std::string::npos) << r.out;
    const auto obj = readObj(dir + "/all.obj");
    ASSERT_TRUE(obj);
    ASSERT_EQ(obj->shapeNames.size(), 2u);
    EXPECT_EQ(obj->shapeNames[0], "torus");
    EXPECT_EQ(obj->shapeNames[1], "vase");
    // The torus of 16 x 32 welded samples: 512 vertices, 1024 triangles.
    EXPECT_NE(r.out.find("512 vertices, 1024 triangles, closed"), std::string::npos) << r.out;
}

TEST(Cli, BuildIntoADirectoryWritesOneFilePerSurface) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "m.swp", std::string(kTorus) + kVase);
    const RunResult r = runSwept({"build", model, "-o", dir + "/meshes/"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(readObj(dir + "/meshes/torus.obj"));
    EXPECT_TRUE(readObj(dir + "/meshes/vase.obj"));
}

TEST(Cli, ObjToStandardOutputKeepsReportsOnStandardError) {
    const RunResult r = runSwept({"build", "-", "-o", "-"}, kTorus);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.substr(0, 2), "# ");
    EXPECT_NE(r.out.find("\no torus\nv "), std::string::npos);
    EXPECT_EQ(r.out.find("vertices"), std::string::npos) << "the report belongs on standard error";
    EXPECT_NE(r.err.find("gcyl 'torus': 512 vertices"), std::string::npos) << r.err;
    const std::string dir = makeTempDir();
    std::ofstream(dir + "/piped.obj") << r.out;
    const auto obj = readObj(dir + "/piped.obj");
    ASSERT_TRUE(obj);
    EXPECT_EQ(obj->positions.size(), 512u);
}

TEST(Cli, ModelFromStandardInput) {
    const std::string dir = makeTempDir();
    const RunResult r = runSwept({"build", "-", "-o", dir + "/stdin.obj"}, kTorus);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(readObj(dir + "/stdin.obj"));
    const RunResult bad = runSwept({"check", "-"}, "bez2 a 4 5 [0 0] [1 0] [1 1] [0 1] [0 2]\n");
    EXPECT_EQ(bad.status, 1);
    EXPECT_NE(bad.err.find("<stdin>:1:10: error:"), std::string::npos) << bad.err;
}

TEST(Cli, ErrorsNameFileLineColumnAndLeaveExistingOutputUntouched) {
    const std::string dir = makeTempDir();
    const std::string out = writeFile(dir, "precious.obj", "# an earlier result\n");
    const std::string model = writeFile(dir, "broken.swp",
                                        "circ c 8 1\n"
                                        "bez2 a 4 4\n[0 0]\n[1,0]\n[1 1]\n[0 1]\n"
                                        "srev s 8 nosuch\n");
    const RunResult r = runSwept({"build", model, "-o", out});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find(model + ":4:3: error: expected y coordinate"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(model + ":7:10: error: the profile of srev 's' refers to 'nosuch'"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("nothing written"), std::string::npos);
    EXPECT_EQ(readFile(out).value(), "# an earlier result\n");
    // No temporary files left in the directory.
    std::size_t files = 0;
    DIR* d = ::opendir(dir.c_str());
    while (const dirent* e = ::readdir(d)) files += e->d_name[0] != '.';
    ::closedir(d);
    EXPECT_EQ(files, 2u);
}

TEST(Cli, MissingModelFileIsBadInput) {
    const RunResult r = runSwept({"check", "/nonexistent/model.swp"});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("swept: cannot open '/nonexistent/model.swp': No such file or directory"), std::string::npos)
        << r.err;
}

TEST(Cli, MemoryBudgetRefusesBeforeBuilding) {
    const std::string dir = makeTempDir();
    // 2^20 + 1 profile samples times 4096 rings: about 4 billion vertices.
    const std::string model = writeFile(dir, "huge.swp",
                                        "bez2 p 1048576 4 [-1 0] [-1 1] [-2 1] [-2 2]\n"
                                        "srev huge 4096 p\n"
                                        "bez2 q 20000 4 [-1 0] [-1 1] [-2 1] [-2 2]\n"
                                        "srev big 2000 q\n");
    const RunResult r = runSwept({"build", model, "-o", dir + "/huge.obj"});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find(model + ":2:6: error: srev 'huge' would have"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("more than a mesh can index"), std::string::npos) << r.err;
    EXPECT_FALSE(fileExists(dir + "/huge.obj"));
    // 40 million vertices with their normals, uvs and index arrays: over 2 GiB.
    const std::string big = writeFile(dir, "big.swp",
                                      "bez2 q 20000 4 [-1 0] [-1 1] [-2 1] [-2 2]\n"
                                      "srev big 2000 q\n");
    const RunResult b = runSwept({"build", big, "-o", dir + "/big.obj"});
    EXPECT_EQ(b.status, 1);
    EXPECT_NE(b.err.find(big + ":2:6: error: the run would need about"), std::string::npos) << b.err;
    EXPECT_NE(b.err.find("(srev 'big': "), std::string::npos) << b.err;
    EXPECT_FALSE(fileExists(dir + "/big.obj"));
    const RunResult small = runSwept({"check", writeFile(dir, "v.swp", kVase), "--max-memory", "1k"});
    EXPECT_EQ(small.status, 1);
    EXPECT_NE(small.err.find("more than the memory budget of 1024 bytes (--max-memory)"), std::string::npos)
        << small.err;
}

TEST(Cli, CheckReportsEachSurfaceAndFailsOnABadOne) {
    const std::string dir = makeTempDir();
    const RunResult good = runSwept({"check", writeFile(dir, "good.swp", std::string(kTorus) + kVase)});
    EXPECT_EQ(good.status, 0) << good.out << good.err;
    EXPECT_NE(good.out.find("gcyl 'torus': 512 vertices, 1024 triangles, closed, volume"), std::string::npos)
        << good.out;
    // A tube wider than the bend of its path folds through itself.
    const RunResult bad = runSwept({"check", writeFile(dir, "fold.swp",
                                                       "circ p 16 1.5\n"
                                                       "bez2 s 16 4 [0 0] [2 2] [-2 2] [0 0.001]\n"
                                                       "gcyl fold p s\n")});
    EXPECT_EQ(bad.status, 1);
    EXPECT_NE(bad.out.find("FAIL"), std::string::npos) << bad.out;
    EXPECT_NE(bad.out.find("inverted faces"), std::string::npos) << bad.out;
    EXPECT_NE(bad.out.find("bends tighter than the profile reaches (1.5) for u in ["), std::string::npos) << bad.out;
    EXPECT_NE(bad.out.find("so the tube folds through itself there"), std::string::npos) << bad.out;
}

TEST(Cli, SampleWritesCsvOfSamplesAndFrames) {
    const std::string dir = makeTempDir();
    const std::string model =
        writeFile(dir, "c.swp", "bez2 . 2 4 [0 0] [1 0] [1 1] [0 1]\nbsp3 s 3 4 [0 0 0] [1 0 0] [1 1 0] [1 1 1]\n");
    const RunResult anon = runSwept({"sample", model, "--curve", "@1"});
    ASSERT_EQ(anon.status, 0) << anon.err;
    EXPECT_EQ(anon.out.substr(0, anon.out.find('\n')), "i,x,y,z,tx,ty,tz,nx,ny,nz,bx,by,bz");
    // 2 steps on one piece: 3 samples, the first at (0, 0) heading +x with
    // binormal +z (a curve of the xy-plane) and normal +y.
    EXPECT_NE(anon.out.find("\n0,0,0,0,1,0,0,0,1,0,0,0,1\n"), std::string::npos) << anon.out;
    std::size_t lines = 0;
    for (char c : anon.out) lines += c == '\n';
    EXPECT_EQ(lines, 4u);
    const RunResult named = runSwept({"sample", model, "--curve", "s", "-o", dir + "/s.csv", "-q"});
    ASSERT_EQ(named.status, 0) << named.err;
    EXPECT_EQ(named.out, "");
    ASSERT_TRUE(readFile(dir + "/s.csv"));
    const RunResult wrong = runSwept({"sample", model, "--curve", "@9"});
    EXPECT_EQ(wrong.status, 2);
    EXPECT_NE(wrong.err.find("its curves: @1 s"), std::string::npos) << wrong.err;
}

TEST(Cli, CompatPrefixWritesCourseFiles) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "t.swp", std::string(kTorus) + "gcyl . profile path\n");
    const RunResult r = runSwept({"build", "--compat", "mit6837", model, "--prefix", dir + "/out"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto text = readFile(dir + "/out_torus.obj");
    ASSERT_TRUE(text);
    EXPECT_EQ(text->substr(0, 3), "v  ");
    EXPECT_NE(text->find("\nvt  0 0 0\nf  1/1/1 2/1/2 18/1/18 \n"), std::string::npos);
    // The course's layout keeps the seam copies: 17 x 33 vertices.
    const auto obj = readObj(dir + "/out_torus.obj");
    ASSERT_TRUE(obj);
    EXPECT_EQ(obj->positions.size(), 17u * 33u);
}

TEST(Cli, DemoWritesTheBuiltInModelAndItsSourceAndPassesItsChecks) {
    const std::string dir = makeTempDir();
    const RunResult r = runSwept({"demo", "-o", dir + "/demo"});
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("all checks passed"), std::string::npos) << r.out;
    const auto source = readFile(dir + "/demo/swept-demo.swp");
    ASSERT_TRUE(source);
    const ParseResult parsed = parseSwp(*source, "swept-demo.swp");
    ASSERT_TRUE(parsed.model);
    bool revolution = false, cylinder = false;
    for (const auto& o : parsed.model->objects) {
        revolution = revolution || o.kind == ObjectKind::Srev;
        cylinder = cylinder || o.kind == ObjectKind::Gcyl;
    }
    EXPECT_TRUE(revolution && cylinder);
    const auto obj = readObj(dir + "/demo/swept-demo.obj");
    ASSERT_TRUE(obj);
    EXPECT_GT(obj->corners.size(), 100000u);
    // The demo model is also the examples/ file users start from.
    EXPECT_EQ(*source, readFile(std::string(SWEPT_SOURCE_DIR) + "/examples/demo.swp").value());
}

}  // namespace
}  // namespace swept::test
