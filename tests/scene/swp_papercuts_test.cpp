// The parser's answers to what newcomers write: options with blanks around
// '=', an option without '=', profiles of every 2D kind, and errors in the
// order of the text.
#include <gtest/gtest.h>

#include <random>

#include "swept/scene/object_kinds.h"
#include "swp_test_helpers.h"

namespace swept::test {
namespace {

const char* const kProfile = "circ c 4 1\n";

TEST(SwpOptionSpacing, BlanksAroundTheEqualsSignAreAccepted) {
    for (const char* option : {"axis=z", "axis = z", "axis =z", "axis= z", "axis\t=\tz", "AXIS = Z", "axis =\nz"}) {
        SCOPED_TRACE(option);
        const ParseResult r = parseSwp(std::string(kProfile) + "srev s 4 c " + option + "\n", "spaced.swp");
        ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
        ASSERT_EQ(r.model->objects.size(), 2u);
        EXPECT_EQ(r.model->objects[1].axis, Axis::Z);
    }
}

TEST(SwpOptionSpacing, EverySpacedOptionMeansWhatTheJoinedOneDoes) {
    const char* const models[] = {
        "bspline2 b 8 3 4 [0 0] [1 0] [1 1] [0 1] knots = 0,0,0,0,1,1,1,1 frames = frenet",
        "nurbs2 n 8 2 3 [1 0] [1 1] [0 1] weights = 1,0.7071067811865476,1 tolerance = 1e-3",
        "catmull2 k 8 3 [0 0] [1 0] [1 1] param = chordal closed = yes",
        "circ c 8 1 center = -2,0 up = 0,0,1",
        "conic2 q 8 [0 0] [1 1] [2 0] w = 0.5",
    };
    for (const char* spaced : models) {
        SCOPED_TRACE(spaced);
        std::string joined = spaced;
        for (std::size_t at; (at = joined.find(" = ")) != std::string::npos;) joined.replace(at, 3, "=");
        const ParseResult a = parseSwp(spaced, "spaced.swp");
        const ParseResult b = parseSwp(joined, "joined.swp");
        ASSERT_TRUE(a.model.has_value()) << describe(a.errors);
        ASSERT_TRUE(b.model.has_value()) << describe(b.errors);
        EXPECT_EQ(formatSwp(*a.model), formatSwp(*b.model));
    }
}

TEST(SwpOptionSpacing, ASpacedOptionsValueIsFoundWhereItStands) {
    const ParseResult r = parseSwp(std::string(kProfile) + "srev s 4 c axis = w\n", "spaced.swp");
    ASSERT_EQ(r.errors.size(), 1u) << describe(r.errors);
    EXPECT_EQ(r.errors[0].loc.line, 2);
    EXPECT_EQ(r.errors[0].loc.column, 19);
    EXPECT_EQ(r.errors[0].message, "axis= of srev 's' must be x, y or z, found 'w'");
}

TEST(SwpOptionSpacing, AnEmptyValueBeforeTheNextObjectIsNotTakenFromIt) {
    // "closed=" then a keyword: the keyword starts the next object.
    const ParseResult r = parseSwp("catmull2 k 8 3 [0 0] [1 0] [1 1] closed =\ncirc c 4 1\n", "empty.swp");
    ASSERT_EQ(r.errors.size(), 1u) << describe(r.errors);
    EXPECT_EQ(r.errors[0].message, "closed= of catmull2 'k' must be yes or no, found ''");
    EXPECT_EQ(r.errors[0].loc.line, 1);
}

TEST(SwpOptionSpacing, AnOptionWithoutItsEqualsSignIsCalledAnOption) {
    const ParseResult r = parseSwp(std::string(kProfile) + "srev s 4 c axis z\n", "bare.swp");
    ASSERT_FALSE(r.errors.empty());
    EXPECT_EQ(r.errors[0].loc.line, 2);
    EXPECT_EQ(r.errors[0].loc.column, 12);
    EXPECT_NE(
        r.errors[0].message.find("('axis' is an option: write it key=value after the object's fields, like axis=z)"),
        std::string::npos)
        << r.errors[0].message;
    for (const Diagnostic& d : r.errors) EXPECT_EQ(d.message.find("did you mean"), std::string::npos) << d.message;
}

TEST(SwpOptionSpacing, RandomSpacingAroundEqualsSignsIsReadOrReportedInPlace) {
    // Options, '=' signs, values, keywords, comments and line breaks in
    // random order after a valid object: the parser never stops without a
    // model or an error, and every error lies inside the text.
    const char* const tokens[] = {"axis", "=", "z",  "=z",   "axis=",      "frames", "= rmf", "up", "0,0,1", "#c\n",
                                  "\n",   " ", "\t", "srev", "circ d 4 1", "uv",     "unit",  "==", "=\n"};
    Rng rng(2610);
    for (int round = 0; round < 2000; ++round) {
        std::string text = "circ c 4 1\nsrev s 4 c ";
        const int n = rng.integer(1, 10);
        for (int i = 0; i < n; ++i) {
            text += tokens[rng.integer(0, static_cast<int>(std::size(tokens)) - 1)];
            if (rng.integer(0, 1)) text += ' ';
        }
        const ParseResult r = parseSwp(text, "random.swp");
        EXPECT_TRUE(r.model.has_value() || !r.errors.empty()) << text;
        int lines = 1;
        for (char ch : text) lines += ch == '\n';
        for (const Diagnostic& d : r.errors) {
            EXPECT_GE(d.loc.line, 1) << text << describe(r.errors);
            EXPECT_LE(d.loc.line, lines) << text << describe(r.errors);
            EXPECT_GE(d.loc.column, 1) << text << describe(r.errors);
        }
    }
}

/// Every curve keyword of the table with `dimension` coordinates (figures
/// aside), as a message lists them.
std::vector<std::string> keywordsOfDimension(int dimension) {
    std::vector<std::string> out;
    for (const ObjectKindInfo& row : objectKinds())
        if (row.dimension == dimension && isCurve(row.kind)) out.emplace_back(row.keyword);
    return out;
}

TEST(SwpProfileMessage, ListsEvery2DKindOfTheTable) {
    const std::vector<std::string> planar = keywordsOfDimension(2);
    ASSERT_GE(planar.size(), 10u);
    for (const char* curve : {"bez3 a 4 4 [0 0 0] [1 0 1] [1 1 0] [0 1 0]", "bezier3 a 8 1 2 [0 0 1] [1 0 0]",
                              "catmull3 a 8 2 [0 0 1] [1 0 0]"}) {
        SCOPED_TRACE(curve);
        const ParseResult r = parseSwp(std::string(curve) + "\nsrev s 4 a\n", "profile.swp");
        ASSERT_EQ(r.errors.size(), 1u) << describe(r.errors);
        const std::string& m = r.errors[0].message;
        const std::size_t open = m.find("2D curve (");
        ASSERT_NE(open, std::string::npos) << m;
        const std::string list = m.substr(open + 10, m.find(')', open) - open - 10);
        std::string expected;
        for (std::size_t i = 0; i < planar.size(); ++i)
            expected += (i == 0 ? "" : i + 1 == planar.size() ? " or " : ", ") + planar[i];
        EXPECT_EQ(list, expected);
    }
}

TEST(SwpProfileMessage, AFlat3DCurveIsToldItsOwn2DKind) {
    const ParseResult r = parseSwp(
        "catmull3 a 8 3 [0 0 0] [1 0 0] [1 1 0]\nsrev s 4 a\nhermite3 h 8 4 [0 0 0] [1 0 0] [1 1 0] [0 1 0]\n"
        "gcyl g h a\n",
        "flat.swp");
    ASSERT_EQ(r.errors.size(), 2u) << describe(r.errors);
    EXPECT_NE(r.errors[0].message.find("(all its z are 0: write it as a catmull2)"), std::string::npos)
        << r.errors[0].message;
    EXPECT_NE(r.errors[1].message.find("(all its z are 0: write it as a hermite2)"), std::string::npos)
        << r.errors[1].message;
}

/// True when the diagnostics stand in the order of the text.
bool inLineOrder(const std::vector<Diagnostic>& list) {
    return std::is_sorted(list.begin(), list.end(), [](const Diagnostic& a, const Diagnostic& b) {
        return a.loc.line != b.loc.line ? a.loc.line < b.loc.line : a.loc.column < b.loc.column;
    });
}

TEST(SwpErrorOrder, AReferenceErrorComesBeforeTheErrorsOfLaterLines) {
    const ParseResult r = parseSwp("srev s 4 nosuch\nbez2 a 4 5 [0 0] [1 0] [1 1] [0 1] [0 2]\n", "order.swp");
    ASSERT_EQ(r.errors.size(), 2u) << describe(r.errors);
    EXPECT_EQ(r.errors[0].loc.line, 1);
    EXPECT_EQ(r.errors[1].loc.line, 2);
}

TEST(SwpErrorOrder, AnObjectsOwnCheckComesBeforeItsLaterOptions) {
    // The extent check reports at the keyword, after the options are read.
    const ParseResult r = parseSwp("bez2 a 4 4 [1e20 0] [1e20 1e-10] [1e20 0] [1e20 0]\nfoo=1\n", "order.swp");
    ASSERT_EQ(r.errors.size(), 2u) << describe(r.errors);
    EXPECT_TRUE(inLineOrder(r.errors)) << describe(r.errors);
}

TEST(SwpErrorOrder, RandomBrokenModelsReportInLineOrder) {
    // Good and broken objects in random order; references point anywhere.
    const char* const pieces[] = {
        "circ c%d 4 1",
        "circ c%d 0 1",
        "bez2 b%d 4 5 [0 0] [1 0] [1 1] [0 1] [0 2]",
        "srev s%d 4 c%d",
        "srev s%d 4 nosuch",
        "gcyl g%d c%d c%d",
        "circ d%d 4 1 frames=bad",
        "bsp2 k%d 4 4 [0 0] [1,0] [1 1] [0 1]",
        "bspline2 n%d 4 3 4 [0 0] [1 0] [1 1] [0 1] knots=0,1",
    };
    std::mt19937 rng(10);
    for (int round = 0; round < 300; ++round) {
        std::string text;
        const int objects = 2 + static_cast<int>(rng() % 12);
        for (int i = 0; i < objects; ++i) {
            char line[128];
            const int a = static_cast<int>(rng() % 12), b = static_cast<int>(rng() % 12);
            std::snprintf(line, sizeof line, pieces[rng() % std::size(pieces)], i, a, b);
            text += line;
            text += '\n';
        }
        const ParseResult r = parseSwp(text, "random.swp");
        EXPECT_TRUE(inLineOrder(r.errors)) << text << describe(r.errors);
        EXPECT_TRUE(inLineOrder(r.warnings)) << text << describe(r.warnings);
    }
}

TEST(SwpErrorOrder, TheLimitMessageStaysLast) {
    std::string text;
    for (int i = 0; i < 60; ++i) text += "srev s" + std::to_string(i) + " 4 nosuch\n";
    for (int i = 0; i < 60; ++i) text += "circ c" + std::to_string(i) + " 0 1\n";
    const ParseResult r = parseSwp(text, "many.swp");
    ASSERT_EQ(r.errors.size(), kMaxParseErrors + 1);
    EXPECT_EQ(r.errors.back().message, "too many errors (100 reported); stopping here");
    const std::vector<Diagnostic> reported(r.errors.begin(), r.errors.end() - 1);
    EXPECT_TRUE(inLineOrder(reported)) << describe(r.errors);
}

}  // namespace
}  // namespace swept::test
