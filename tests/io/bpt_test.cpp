// The BPT reader and writer (io/bpt.h): every way a file can be broken is
// one located error with its exact message; random patches written and read
// back are the same numbers; the teapot of the shared data reads whole.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "swept/io/bpt.h"
#include "test_support.h"

namespace swept::test {
namespace {

/// The one error of reading `text` as "f.bpt", as formatDiagnostic shows it.
std::string errorOf(const std::string& text) {
    const BptResult r = readBpt(text, "f.bpt");
    EXPECT_TRUE(r.patches.empty());
    if (r.errors.size() != 1) return "expected one error, got " + std::to_string(r.errors.size());
    return formatDiagnostic(r.errors.front());
}

/// A 1 × 1 patch's text after `count` and `degrees`.
const char* const kBilinear = "0 0 0  0 1 0\n1 0 0  1 1 0\n";

TEST(BptRead, OnePatch) {
    const BptResult r = readBpt(std::string("1\n1 1\n") + kBilinear, "f.bpt");
    ASSERT_TRUE(r.errors.empty()) << formatDiagnostic(r.errors.front());
    ASSERT_EQ(r.patches.size(), 1u);
    const BezierPatch& s = r.patches.front();
    EXPECT_EQ(s.degreeU, 1);
    EXPECT_EQ(s.degreeV, 1);
    EXPECT_TRUE(validate(s).ok());
    EXPECT_FALSE(s.rational());
    EXPECT_EQ(s.point(0, 1), Point3(0, 1, 0));
    EXPECT_EQ(s.point(1, 0), Point3(1, 0, 0));
}

TEST(BptRead, DegreesAreRowsThenPointsPerRow) {
    // n = 1, m = 2: two rows of three points; P_ij = row i, column j.
    const BptResult r = readBpt("1 1 2  0 0 0 0 1 0 0 2 0  1 0 0 1 1 0 1 2 0", "f.bpt");
    ASSERT_TRUE(r.errors.empty());
    const BezierPatch& s = r.patches.front();
    EXPECT_EQ(s.degreeU, 1);
    EXPECT_EQ(s.degreeV, 2);
    EXPECT_EQ(s.point(0, 2), Point3(0, 2, 0));
    EXPECT_EQ(s.point(1, 1), Point3(1, 1, 0));
}

TEST(BptRead, ByteOrderMarkIsSkipped) {
    const BptResult r = readBpt(std::string("\xEF\xBB\xBF"
                                            "1\n1 1\n") +
                                    kBilinear,
                                "f.bpt");
    EXPECT_TRUE(r.errors.empty());
    EXPECT_EQ(r.patches.size(), 1u);
    EXPECT_EQ(errorOf("\xEF\xBB\xBF"), "f.bpt:1:1: error: the file is empty: expected the count of patches");
}

TEST(BptRead, NoPatches) {
    const BptResult r = readBpt("0\n", "f.bpt");
    EXPECT_TRUE(r.errors.empty());
    EXPECT_TRUE(r.patches.empty());
}

TEST(BptRead, LocatedErrors) {
    const std::string range =
        "swept takes 0 or a magnitude from 1e-30 to 1e30 (docs/swp-format.md, Numbers swept accepts)";
    const std::vector<std::pair<std::string, std::string>> cases = {
        // An empty file, and one of blanks only.
        {"", "f.bpt:1:1: error: the file is empty: expected the count of patches"},
        {"  \n\t\n", "f.bpt:3:1: error: the file is empty: expected the count of patches"},
        // The count.
        {"x", "f.bpt:1:1: error: expected the count of patches (a whole number), found 'x'"},
        {"1.5", "f.bpt:1:1: error: the count of patches must be a whole number, found '1.5'"},
        {"-2", "f.bpt:1:1: error: the count of patches must be at least 0, found '-2'"},
        {"3000000000", "f.bpt:1:1: error: the count of patches is too large: '3000000000' (at most 2147483647)"},
        {"2e", "f.bpt:1:1: error: malformed number '2e': an exponent needs digits (the count of patches)"},
        // Degrees out of range, or missing.
        {"1\n0 3", "f.bpt:2:1: error: degree n (rows - 1) of patch 1 of 1 must be at least 1, found '0'"},
        {"1\n3 16", "f.bpt:2:3: error: degree m (points per row - 1) of patch 1 of 1 is too large: '16' (at most 15)"},
        {"1\n3 3.0",
         "f.bpt:2:3: error: degree m (points per row - 1) of patch 1 of 1 must be a whole number, found '3.0'"},
        {"2\n",
         "f.bpt:2:1: error: unexpected end of file: expected degree n (rows - 1) of patch 1 of 2 (2 patches "
         "declared, 0 given)"},
        // Points: missing, not numbers, out of range, not finite.
        {"1\n1 1\n0 0 0  0 1 0\n1 0 0  1 1",
         "f.bpt:4:11: error: unexpected end of file: expected the z coordinate of point 4 of 4 (row 2, column 2) "
         "of patch 1 of 1 (3 of its points given)"},
        {"1\n1 1\n0 0 0  0 y 0",
         "f.bpt:3:10: error: expected the y coordinate of point 2 of 4 (row 1, column 2) of patch 1 of 1, found "
         "'y'"},
        {"1\n1 1\n0 0 0  0 1,0",
         "f.bpt:3:10: error: expected the y coordinate of point 2 of 4 (row 1, column 2) of patch 1 of 1, found "
         "'1,0' (numbers are separated by blanks, not commas)"},
        {"1\n1 1\n0 0 0  1e31",
         "f.bpt:3:8: error: number '1e31' is out of range (the x coordinate of point 2 of 4 (row 1, column 2) of "
         "patch 1 of 1): " +
             range},
        {"1\n1 1\n0 0 1e-400",
         "f.bpt:3:5: error: number '1e-400' is out of range (the z coordinate of point 1 of 4 (row 1, column 1) of "
         "patch 1 of 1): " +
             range},
        {"1\n1 1\n0 0 1e400",
         "f.bpt:3:5: error: number '1e400' is out of range (the z coordinate of point 1 of 4 (row 1, column 1) of "
         "patch 1 of 1): " +
             range},
        {"1\n1 1\n0 inf 0",
         "f.bpt:3:3: error: expected the y coordinate of point 1 of 4 (row 1, column 1) of patch 1 of 1, found "
         "'inf' (swept takes finite decimal numbers only)"},
        {"1\n1 1\nNaN 0 0",
         "f.bpt:3:1: error: expected the x coordinate of point 1 of 4 (row 1, column 1) of patch 1 of 1, found "
         "'NaN' (swept takes finite decimal numbers only)"},
        {"1\n1 1\n0 0 0x1p3",
         "f.bpt:3:5: error: expected the z coordinate of point 1 of 4 (row 1, column 1) of patch 1 of 1, found "
         "'0x1p3'"},
        {"1\n1 1\n0 0 1e+",
         "f.bpt:3:5: error: malformed number '1e+': an exponent needs digits (the z coordinate of point 1 of 4 "
         "(row 1, column 1) of patch 1 of 1)"},
        // Wrong counts: too many numbers for the count and degrees, too few.
        {std::string("1\n1 1\n") + kBilinear + "7\n",
         "f.bpt:5:1: error: expected the end of the file after 1 patch, found '7' (more numbers than the count and "
         "degrees declare)"},
        {std::string("1\n1 1\n") + kBilinear + "junk",
         "f.bpt:5:1: error: expected the end of the file after 1 patch, found 'junk' (more numbers than the count "
         "and degrees declare)"},
        {std::string("2\n1 1\n") + kBilinear,
         "f.bpt:5:1: error: unexpected end of file: expected degree n (rows - 1) of patch 2 of 2 (2 patches "
         "declared, 1 given)"},
    };
    for (const auto& [text, message] : cases) EXPECT_EQ(errorOf(text), message) << "text: " << text;
}

TEST(BptRead, CountFarBeyondTheTextReservesLittle) {
    // Two billion patches declared, one given: the error comes at the end of
    // the text, and nothing was sized from the count (the process would not
    // survive reserving 2e9 patches).
    const std::string text = std::string("2000000000\n1 1\n") + kBilinear;
    EXPECT_EQ(errorOf(text),
              "f.bpt:5:1: error: unexpected end of file: expected degree n (rows - 1) of patch 2 of 2000000000 "
              "(2000000000 patches declared, 1 given)");
}

TEST(BptRead, NeverCrashesOnCutOrMutatedText) {
    // Every prefix of a valid file, and random byte changes of it: each
    // gives patches or exactly one located error inside the text.
    std::ostringstream out;
    Rng rng(71);
    std::vector<BezierPatch> patches;
    for (int k = 0; k < 3; ++k) {
        BezierPatch s;
        s.degreeU = rng.integer(1, 3);
        s.degreeV = rng.integer(1, 3);
        for (std::size_t i = 0; i < s.countU() * s.countV(); ++i) s.points.push_back(rng.point(-2, 2));
        patches.push_back(s);
    }
    ASSERT_TRUE(writeBpt(out, patches));
    const std::string text = out.str();
    auto check = [&](const std::string& t) {
        const BptResult r = readBpt(t, "f.bpt");
        if (r.errors.empty()) return;
        ASSERT_EQ(r.errors.size(), 1u);
        EXPECT_TRUE(r.patches.empty());
        const int lines = 1 + static_cast<int>(std::count(t.begin(), t.end(), '\n'));
        EXPECT_GE(r.errors[0].loc.line, 1);
        EXPECT_LE(r.errors[0].loc.line, lines);
        EXPECT_GE(r.errors[0].loc.column, 1);
        EXPECT_FALSE(r.errors[0].message.empty());
    };
    for (std::size_t n = 0; n < text.size(); ++n) check(text.substr(0, n));
    const char bytes[] = "0123456789.-+eE x\n,";
    for (int trial = 0; trial < 2000; ++trial) {
        std::string t = text;
        const int changes = rng.integer(1, 3);
        for (int c = 0; c < changes; ++c)
            t[static_cast<std::size_t>(rng.integer(0, static_cast<int>(t.size()) - 1))] =
                bytes[rng.integer(0, static_cast<int>(std::strlen(bytes)) - 1)];
        check(t);
    }
}

TEST(BptWrite, RoundTripIsExact) {
    // Random patches of every degree with coordinates of all magnitudes the
    // reader accepts: written in shortest form, read back bit for bit.
    Rng rng(20261223);
    std::vector<BezierPatch> patches;
    for (int k = 0; k < 40; ++k) {
        BezierPatch s;
        s.degreeU = rng.integer(1, 15);
        s.degreeV = rng.integer(1, 15);
        for (std::size_t i = 0; i < s.countU() * s.countV(); ++i) {
            Point3 p;
            for (int c = 0; c < 3; ++c) {
                // sign · [1, 10) · 10^[-30, 29): every magnitude of [1e-30, 1e30).
                const double magnitude = rng.uniform(1.0, 10.0) * std::pow(10.0, rng.integer(-30, 29));
                p[c] = rng.integer(0, 9) == 0 ? 0.0 : (rng.integer(0, 1) == 0 ? -magnitude : magnitude);
            }
            s.points.push_back(p);
        }
        patches.push_back(s);
    }
    std::ostringstream out;
    ASSERT_TRUE(writeBpt(out, patches));
    const BptResult r = readBpt(out.str(), "random.bpt");
    ASSERT_TRUE(r.errors.empty()) << formatDiagnostic(r.errors.front());
    ASSERT_EQ(r.patches.size(), patches.size());
    for (std::size_t k = 0; k < patches.size(); ++k) {
        EXPECT_EQ(r.patches[k].degreeU, patches[k].degreeU);
        EXPECT_EQ(r.patches[k].degreeV, patches[k].degreeV);
        ASSERT_EQ(r.patches[k].points.size(), patches[k].points.size());
        for (std::size_t i = 0; i < patches[k].points.size(); ++i)
            for (int c = 0; c < 3; ++c)
                EXPECT_EQ(std::memcmp(&r.patches[k].points[i][c], &patches[k].points[i][c], sizeof(double)), 0);
    }
}

TEST(BptRead, Teapot) {
    SWEPT_REQUIRE_DATA(data);
    const std::optional<std::string> text = readFile(data + "/teapot.bpt");
    ASSERT_TRUE(text);
    const BptResult r = readBpt(*text, "teapot.bpt");
    ASSERT_TRUE(r.errors.empty()) << formatDiagnostic(r.errors.front());
    ASSERT_EQ(r.patches.size(), 32u);
    std::vector<std::tuple<double, double, double>> distinct;
    for (const BezierPatch& s : r.patches) {
        EXPECT_EQ(s.degreeU, 3);
        EXPECT_EQ(s.degreeV, 3);
        EXPECT_TRUE(validate(s).ok());
        for (const Point3& p : s.points) distinct.emplace_back(p.x, p.y, p.z);
    }
    // Newell's data lists 306 vertices, but some of them repeat a position
    // (the collapsed centres of the lid and the bottom, points on the seams
    // of the spout and the handle): as positions they are 290.
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    EXPECT_EQ(distinct.size(), 290u);
}

}  // namespace
}  // namespace swept::test
