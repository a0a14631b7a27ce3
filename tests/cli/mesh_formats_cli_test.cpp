// `swept build` in every mesh format: chosen by the extension or --format,
// refused with a list for one it does not write, turned and scaled for the
// program that reads it, to standard output, and never to a terminal.
#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "process_control.h"
#include "test_support.h"

namespace swept::test {
namespace {

bool contains(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

std::string vaseModel(const std::string& dir) {
    const std::optional<std::string> text = readFile(std::string(SWEPT_SOURCE_DIR) + "/examples/vase.swp");
    EXPECT_TRUE(text);
    return writeFile(dir, "vase.swp", text.value_or(""));
}

/// The triangle count `swept build` printed for the vase ("N triangles").
std::size_t printedTriangles(const std::string& report) {
    const std::size_t at = report.find(" triangles");
    std::size_t start = report.rfind(' ', at - 1) + 1;
    return std::stoul(report.substr(start, at - start));
}

std::uint32_t u32At(const std::string& bytes, std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 4; ++k) v |= std::uint32_t(static_cast<unsigned char>(bytes[at + k])) << (8 * k);
    return v;
}

/// The box of a binary STL's corners: {min x, min y, min z, max x, max y, max z}.
std::array<float, 6> stlBox(const std::string& bytes) {
    std::array<float, 6> box{1e30f, 1e30f, 1e30f, -1e30f, -1e30f, -1e30f};
    const std::uint32_t n = u32At(bytes, 80);
    for (std::uint32_t f = 0; f < n; ++f)
        for (std::size_t k = 0; k < 3; ++k)
            for (std::size_t c = 0; c < 3; ++c) {
                float v;
                const std::uint32_t bits = u32At(bytes, 84 + 50 * f + 12 + 12 * k + 4 * c);
                std::memcpy(&v, &bits, sizeof v);
                box[c] = std::min(box[c], v);
                box[3 + c] = std::max(box[3 + c], v);
            }
    return box;
}

TEST(MeshFormatsCli, TheExtensionPicksTheFormat) {
    const std::string dir = makeTempDir();
    const std::string model = vaseModel(dir);
    struct Case {
        const char* extension;
        std::string magic;
    };
    const std::vector<Case> cases = {{"obj", "# swept"}, {"STL", "binary STL, swept: surfaces of"},
                                     {"ply", "ply\n"},   {"glb", "glTF"},
                                     {"gltf", "{"},      {"3mf", "PK"}};
    for (const Case& c : cases) {
        SCOPED_TRACE(c.extension);
        const std::string path = dir + "/vase." + c.extension;
        const RunResult r = runSwept({"build", model, "-o", path});
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_TRUE(contains(r.out, "wrote " + path)) << r.out;
        const std::string bytes = readFile(path).value_or("");
        EXPECT_EQ(bytes.substr(0, c.magic.size()), c.magic);
        if (std::string(c.extension) == "STL") {
            EXPECT_EQ(bytes.size(), 84 + 50 * printedTriangles(r.out));
        }
    }
}

TEST(MeshFormatsCli, FormatOverridesTheExtension) {
    const std::string dir = makeTempDir();
    const std::string model = vaseModel(dir);
    const RunResult r = runSwept({"build", model, "-o", dir + "/vase.dat", "--format", "ply", "--ascii"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(readFile(dir + "/vase.dat").value_or("").substr(0, 21), "ply\nformat ascii 1.0\n");
}

TEST(MeshFormatsCli, AnExtensionSweptDoesNotWriteIsAnErrorListingThoseItDoes) {
    const std::string dir = makeTempDir();
    const std::string model = vaseModel(dir);
    for (const std::string name : {"vase.jpg", "vase.fbx", "vase.swp2"}) {
        const RunResult r = runSwept({"build", model, "-o", dir + "/" + name});
        EXPECT_EQ(r.status, 2);
        EXPECT_TRUE(contains(r.err, "swept does not write ." + name.substr(5) + " files")) << r.err;
        EXPECT_TRUE(contains(r.err, ".obj, .stl, .ply, .glb, .gltf, .3mf")) << r.err;
        EXPECT_TRUE(contains(r.err, "nothing written")) << r.err;
        EXPECT_FALSE(fileExists(dir + "/" + name));
    }
    const RunResult bad = runSwept({"build", model, "-o", dir + "/v.obj", "--format", "fbx"});
    EXPECT_EQ(bad.status, 2);
    EXPECT_TRUE(contains(bad.err, "obj, stl, ply, glb, gltf, 3mf")) << bad.err;
    // No extension: OBJ, as before formats were chosen.
    const RunResult none = runSwept({"build", model, "-o", dir + "/vase"});
    ASSERT_EQ(none.status, 0) << none.err;
    EXPECT_EQ(readFile(dir + "/vase").value_or("").substr(0, 7), "# swept");
}

TEST(MeshFormatsCli, OptionsThatDoNotApplyAreUsageErrors) {
    const std::string dir = makeTempDir();
    const std::string model = vaseModel(dir);
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"-o", dir + "/v.glb", "--ascii"}, "--ascii is for STL and PLY"},
        {{"-o", dir + "/v.stl", "--unit", "inch"}, "--unit is for 3MF"},
        {{"-o", dir + "/v.3mf", "--unit", "parsec"}, "give micron, mm, cm, inch, foot or m"},
        {{"-o", dir + "/v.stl", "--up", "x"}, "give y or z"},
        {{"-o", dir + "/v.stl", "--scale", "0"}, "above 0"},
        {{"-o", dir + "/v.stl", "--scale", "-2"}, "above 0"},
    };
    for (const auto& [args, message] : cases) {
        std::vector<std::string> command = {"build", model};
        command.insert(command.end(), args.begin(), args.end());
        const RunResult r = runSwept(command);
        EXPECT_EQ(r.status, 2) << message;
        EXPECT_TRUE(contains(r.err, message)) << r.err;
    }
}

TEST(MeshFormatsCli, StlStandsUprightForSlicersUnlessToldOtherwise) {
    // The vase is drawn y-up (revolved about y): by default its STL is
    // turned z-up, its height along z; --up y keeps it as drawn; --scale
    // multiplies every coordinate.
    const std::string dir = makeTempDir();
    const std::string model = vaseModel(dir);
    ASSERT_EQ(runSwept({"build", model, "-o", dir + "/z.stl", "-q"}).status, 0);
    ASSERT_EQ(runSwept({"build", model, "-o", dir + "/y.stl", "--up", "y", "-q"}).status, 0);
    ASSERT_EQ(runSwept({"build", model, "-o", dir + "/mm.stl", "--up", "y", "--scale", "25.4", "-q"}).status, 0);
    const auto z = stlBox(readFile(dir + "/z.stl").value_or(""));
    const auto y = stlBox(readFile(dir + "/y.stl").value_or(""));
    const auto mm = stlBox(readFile(dir + "/mm.stl").value_or(""));
    EXPECT_FLOAT_EQ(z[2], y[1]);   // min z = min y
    EXPECT_FLOAT_EQ(z[5], y[4]);   // max z = max y
    EXPECT_FLOAT_EQ(z[1], -y[5]);  // y = -z
    EXPECT_FLOAT_EQ(z[0], y[0]);
    for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(mm[k], 25.4f * y[k], 1e-5f * 25.4f * (1 + std::abs(y[k])));
}

TEST(MeshFormatsCli, AModelDrawnZUpIsTurnedOnlyWhereTheProgramIsYUp) {
    // --drawn-up z: the STL (z-up by default) is as drawn, the GLB (y-up) turned back.
    const std::string dir = makeTempDir();
    const std::string model = vaseModel(dir);
    ASSERT_EQ(runSwept({"build", model, "-o", dir + "/drawn.stl", "--up", "y", "-q"}).status, 0);
    ASSERT_EQ(runSwept({"build", model, "-o", dir + "/z.stl", "--drawn-up", "z", "-q"}).status, 0);
    EXPECT_EQ(readFile(dir + "/z.stl").value_or("").substr(80), readFile(dir + "/drawn.stl").value_or("").substr(80));
    ASSERT_EQ(runSwept({"build", model, "-o", dir + "/back.stl", "--drawn-up", "z", "--up", "y", "-q"}).status, 0);
    const auto drawn = stlBox(readFile(dir + "/drawn.stl").value_or(""));
    const auto back = stlBox(readFile(dir + "/back.stl").value_or(""));
    EXPECT_FLOAT_EQ(back[1], drawn[2]);   // min y = min z
    EXPECT_FLOAT_EQ(back[5], -drawn[1]);  // max z = -min y
    EXPECT_EQ(runSwept({"build", model, "-o", dir + "/v.stl", "--drawn-up", "x"}).status, 2);
}

TEST(MeshFormatsCli, ThreeMfCarriesItsUnit) {
    const std::string dir = makeTempDir();
    const std::string model = vaseModel(dir);
    ASSERT_EQ(runSwept({"build", model, "-o", dir + "/v.3mf", "--unit", "inch", "-q"}).status, 0);
    // The package's model part, unzipped by Python's zipfile.
    const std::string command =
        "python3 -c \"import sys, zipfile; sys.stdout.write(zipfile.ZipFile(sys.argv[1])"
        ".read('3D/3dmodel.model').decode())\" " +
        dir + "/v.3mf > " + dir + "/model.xml";
    ASSERT_EQ(std::system(command.c_str()), 0);
    const std::string xml = readFile(dir + "/model.xml").value_or("");
    EXPECT_TRUE(contains(xml, "unit=\"inch\"")) << xml.substr(0, 300);
    EXPECT_TRUE(contains(xml, "name=\"vase\" type=\"surface\"")) << xml.substr(0, 300);
}

TEST(MeshFormatsCli, BinaryGoesToAPipeButNeverToATerminal) {
    const std::string dir = makeTempDir();
    const std::string model = vaseModel(dir);
    const RunResult r = runSwept({"build", model, "-o", "-", "--format", "stl"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.size(), 84 + 50 * printedTriangles(r.err));  // the report went to standard error
    // A pseudo-terminal as standard output.
    const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
    ASSERT_GE(master, 0);
    ASSERT_EQ(::grantpt(master), 0);
    ASSERT_EQ(::unlockpt(master), 0);
    const std::string terminal = ::ptsname(master);
    for (const std::vector<std::string>& command :
         {std::vector<std::string>{"build", model, "-o", "-", "--format", "glb"},
          std::vector<std::string>{"render", model, "-o", "-"}}) {
        SpawnOptions options;
        options.stdoutPath = terminal;
        const Ended e = runWith(command, options);
        EXPECT_EQ(e.exitCode, 2) << e.err;
        EXPECT_TRUE(contains(e.err, "standard output is a terminal")) << e.err;
    }
    ::close(master);
}

TEST(MeshFormatsCli, RenderWritesPngOnly) {
    const std::string dir = makeTempDir();
    const std::string model = vaseModel(dir);
    const RunResult r = runSwept({"render", model, "-o", dir + "/v.jpg"});
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(contains(r.err, "swept renders PNG only")) << r.err;
    EXPECT_FALSE(fileExists(dir + "/v.jpg"));
}

TEST(MeshFormatsCli, AFilePerSurfaceTakesTheFormatsExtension) {
    const std::string dir = makeTempDir();
    const std::optional<std::string> text = readFile(std::string(SWEPT_SOURCE_DIR) + "/examples/vase-and-knot.swp");
    ASSERT_TRUE(text);
    const std::string model = writeFile(dir, "two.swp", *text);
    const RunResult r = runSwept({"build", model, "-o", dir + "/out/", "--format", "glb", "-q"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(readFile(dir + "/out/vase.glb").value_or("").substr(0, 4), "glTF");
    EXPECT_EQ(readFile(dir + "/out/tube.glb").value_or("").substr(0, 4), "glTF");
    EXPECT_FALSE(fileExists(dir + "/out/vase.obj"));
}

TEST(MeshFormatsCli, GltfBufferBesideIsNamedByAnEncodedUri) {
    const std::string dir = makeTempDir();
    const std::string model = vaseModel(dir);
    const RunResult r = runSwept({"build", model, "-o", dir + "/my vase.gltf", "--bin"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "wrote " + dir + "/my vase.bin")) << r.out;
    const std::string text = readFile(dir + "/my vase.gltf").value_or("");
    EXPECT_TRUE(contains(text, "\"uri\":\"my%20vase.bin\"")) << text.substr(0, 400);
    EXPECT_GT(readFile(dir + "/my vase.bin").value_or("").size(), 1000u);
    for (const std::vector<std::string>& bad : {std::vector<std::string>{"-o", dir + "/v.glb", "--bin"},
                                                std::vector<std::string>{"-o", "-", "--format", "gltf", "--bin"}}) {
        std::vector<std::string> command = {"build", model};
        command.insert(command.end(), bad.begin(), bad.end());
        const RunResult e = runSwept(command);
        EXPECT_EQ(e.status, 2);
        EXPECT_TRUE(contains(e.err, "--bin")) << e.err;
    }
}

TEST(MeshFormatsCli, AFailedRunLeavesTheOldFile) {
    const std::string dir = makeTempDir();
    const std::string old = writeFile(dir, "v.stl", "the old file");
    const std::string model = writeFile(dir, "bad.swp", "srev vase 30 nothing\n");
    const RunResult r = runSwept({"build", model, "-o", old});
    EXPECT_NE(r.status, 0);
    EXPECT_EQ(readFile(old).value_or(""), "the old file");
}

}  // namespace
}  // namespace swept::test
