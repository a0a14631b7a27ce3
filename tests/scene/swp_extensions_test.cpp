// swept's extensions of the format (docs/swp-format.md): '#' comments,
// keywords in any case, key=value options. Each use is a note in
// ParseResult::extensions, never an error, and none changes a course file.
#include <gtest/gtest.h>

#include "swp_test_helpers.h"

namespace swept::test {
namespace {

const char* kPlain =
    "bez2 a 4 4 [0 0] [1 0] [1 1] [0 1]\n"
    "bsp3 b 5 4 [0 0 0] [1 0 0] [1 1 0] [0 1 1]\n"
    "circ c 8 0.5\n"
    "srev s 6 a\n"
    "gcyl g c b\n";

void expectSame(const SwpModel& a, const SwpModel& b) {
    std::string why;
    EXPECT_TRUE(sameModel(a, b, &why)) << why;
}

TEST(SwpExtensions, CommentsWhereTheCourseCouldNotReadAToken) {
    // '#' is a comment where a keyword, an option, a number or an opening
    // delimiter (not followed by a number) is expected; names and closing
    // delimiters keep the course's meaning.
    const SwpModel plain = parseOk(kPlain);
    const char* commented =
        "# a model\n"
        "bez2 a # the name is read\n"
        "  4 # STEPS\n"
        "  4 # COUNT\n"
        "  [ # after the opener\n"
        "  0 # between coordinates\n"
        "  0\n"
        "  ] [1 0]#right after a closer\n"
        "  [1 1] [0 1]\n"
        "bsp3 b 5 4 [0 0 0] [1 0 0]\n"
        "#\n"
        "   # indented\n"
        "[1 1 0] # between points\n"
        "[0 1 1]\n"
        "circ c 8 0.5#no blank\n"
        "srev s 6 a # after a reference\n"
        "gcyl g c b # at the end, no newline";
    const ParseResult r = parseSwp(commented, "comments.swp");
    ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
    expectSame(*r.model, plain);
    EXPECT_TRUE(r.warnings.empty()) << describe(r.warnings);
    ASSERT_FALSE(r.extensions.empty());
    for (const Diagnostic& d : r.extensions) EXPECT_EQ(d.severity, Diagnostic::Severity::Note);
    EXPECT_NE(r.extensions[0].message.find('#'), std::string::npos) << r.extensions[0].message;
}

TEST(SwpExtensions, CommentAtTheEndOfAFileWithoutNewline) {
    for (const char* text : {"circ c 4 1 # end", "circ c 4 1#", "circ c 4 1\n#", "circ c 4 1 #\r"}) {
        SCOPED_TRACE(text);
        const ParseResult r = parseSwp(text, "end.swp");
        ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
        ASSERT_EQ(r.model->objects.size(), 1u);
        EXPECT_EQ(r.model->objects[0].radius, 1.0);
        EXPECT_EQ(r.extensions.size(), 1u) << describe(r.extensions);
    }
}

TEST(SwpExtensions, EmptyAndCommentOnlyFilesAreEmptyModels) {
    for (const char* text : {"", " \n\t\r\n", "# nothing here", "# one\n# two\n"}) {
        SCOPED_TRACE(text);
        const ParseResult r = parseSwp(text, "empty.swp");
        ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
        EXPECT_TRUE(r.model->objects.empty());
        EXPECT_EQ(r.extensions.empty(), std::string(text).find('#') == std::string::npos);
    }
}

TEST(SwpExtensions, HashKeepsItsCourseMeaningInNamesAndDelimiters) {
    // The course reads '#c' as a name and '#' as any other delimiter.
    const ParseResult r = parseSwp("circ #c 4 1\nbez2 #b 4 4 #0 0# #1 0# [1 1# #0 1]\nsrev s 4 #b\n", "hash.swp");
    ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
    ASSERT_EQ(r.model->objects.size(), 3u);
    EXPECT_EQ(r.model->objects[0].name, "#c");
    EXPECT_EQ(r.model->objects[1].name, "#b");
    EXPECT_EQ(r.model->objects[1].points.size(), 4u);
    EXPECT_EQ(r.model->objects[1].points[3], Point3(0, 1, 0));
    EXPECT_EQ(r.model->objects[2].profile.object, 1u);
    EXPECT_TRUE(r.extensions.empty()) << describe(r.extensions);
}

TEST(SwpExtensions, CommentNoteIsAtTheFirstComment) {
    // A note about a comment points at it, like every other diagnostic.
    const ParseResult r = parseSwp("circ c 4 1\nsrev s 4 c   # revolve it\n# more\n", "note.swp");
    ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
    ASSERT_FALSE(r.extensions.empty());
    EXPECT_EQ(r.extensions[0].loc.line, 2) << describe(r.extensions);
    EXPECT_EQ(r.extensions[0].loc.column, 14) << describe(r.extensions);
}

TEST(SwpExtensions, CommentsAddedToCourseFilesChangeNothing) {
    // Every accepted reference file, with a comment at the end of every line
    // and a comment line before the first, reads as the original. (Files
    // with a warning are left out: where a point lacks its closing
    // delimiter, the next character closes it, so a '#' there is the
    // delimiter, as in the course.)
    SWEPT_REQUIRE_REFERENCE(dir);
    std::size_t files = 0;
    for (const std::string& file : swpFilesIn(dir, {"swp", "swp-derived", "swp-student", "edge"})) {
        const std::string text = readFile(file).value_or("");
        const ParseResult original = parseSwp(text, baseName(file));
        if (!original.model || !original.extensions.empty() || !original.warnings.empty()) continue;
        SCOPED_TRACE(file);
        std::string commented = "# " + baseName(file) + "\n";
        for (const char ch : text) {
            if (ch == '\n') commented += " # ]} 1 2 bez2 x=y";
            commented += ch;
        }
        commented += " #";
        const ParseResult r = parseSwp(commented, baseName(file));
        ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
        expectSame(*r.model, *original.model);
        EXPECT_EQ(r.warnings.size(), original.warnings.size());
        EXPECT_FALSE(r.extensions.empty());
        ++files;
    }
    EXPECT_GE(files, 35u);
}

TEST(SwpExtensions, KeywordsInAnyCase) {
    const SwpModel plain = parseOk(kPlain);
    const char* shouting =
        "BEZ2 a 4 4 [0 0] [1 0] [1 1] [0 1]\n"
        "Bsp3 b 5 4 [0 0 0] [1 0 0] [1 1 0] [0 1 1]\n"
        "cIRC c 8 0.5\n"
        "Srev s 6 a\n"
        "GCYL g c b\n";
    const ParseResult r = parseSwp(shouting, "case.swp");
    ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
    expectSame(*r.model, plain);
    ASSERT_EQ(r.extensions.size(), 5u) << describe(r.extensions);
    const char* words[] = {"'BEZ2'", "'Bsp3'", "'cIRC'", "'Srev'", "'GCYL'"};
    for (int i = 0; i < 5; ++i) {
        const Diagnostic& d = r.extensions[static_cast<std::size_t>(i)];
        EXPECT_EQ(d.severity, Diagnostic::Severity::Note);
        EXPECT_EQ(d.loc.line, i + 1);
        EXPECT_EQ(d.loc.column, 1);
        EXPECT_NE(d.message.find(words[i]), std::string::npos) << d.message;
    }
    // Lowercase keywords are not an extension.
    EXPECT_TRUE(parseSwp(kPlain, "plain.swp").extensions.empty());
}

TEST(SwpExtensions, NamesStayCaseSensitive) {
    const ParseResult r = parseSwp("circ c 4 1\ncirc C 4 2\nsrev s 4 C", "names.swp");
    ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
    EXPECT_EQ(r.model->objects[2].profile.object, 1u);
    EXPECT_TRUE(r.extensions.empty());
    // A name spelt like a keyword in capitals is still just a name.
    const ParseResult k = parseSwp("circ BEZ2 4 1\nsrev s 4 BEZ2", "names.swp");
    ASSERT_TRUE(k.model.has_value()) << describe(k.errors);
    EXPECT_EQ(k.model->objects[1].profile.object, 0u);
}

TEST(SwpExtensions, AxisOption) {
    const std::pair<const char*, Axis> cases[] = {
        {"axis=x", Axis::X}, {"axis=y", Axis::Y}, {"axis=z", Axis::Z}, {"axis=Z", Axis::Z}, {"AXIS=X", Axis::X}};
    for (const auto& [option, axis] : cases) {
        SCOPED_TRACE(option);
        const ParseResult r = parseSwp(std::string("circ c 4 1\nsrev s 6 c ") + option, "axis.swp");
        ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
        EXPECT_EQ(r.model->objects[1].axis, axis);
        ASSERT_EQ(r.extensions.size(), 1u) << describe(r.extensions);
        EXPECT_EQ(r.extensions[0].loc.line, 2);
        EXPECT_EQ(r.extensions[0].loc.column, 12);
        EXPECT_NE(r.extensions[0].message.find(option), std::string::npos) << r.extensions[0].message;
    }
    const ParseResult plain = parseSwp("circ c 4 1\nsrev s 6 c", "axis.swp");
    ASSERT_TRUE(plain.model.has_value());
    EXPECT_EQ(plain.model->objects[1].axis, Axis::Y);
}

TEST(SwpExtensions, FramesAndUpOnEveryCurveAndGcyl) {
    const char* objects[] = {
        "bez2 k 4 4 [0 0] [1 0] [1 1] [0 1]",
        "bez3 k 4 4 [0 0 0] [1 0 0] [1 1 0] [0 1 1]",
        "bsp2 k 4 4 [0 0] [1 0] [1 1] [0 1]",
        "bsp3 k 4 4 [0 0 0] [1 0 0] [1 1 0] [0 1 1]",
        "circ k 4 1",
        "circ p 4 1\ncirc q 4 2\ngcyl k p q",
    };
    const std::pair<const char*, FrameMode> modes[] = {
        {"rmf", FrameMode::Rmf}, {"mit", FrameMode::Mit}, {"frenet", FrameMode::Frenet}, {"Frenet", FrameMode::Frenet}};
    for (const char* object : objects) {
        for (const auto& [name, mode] : modes) {
            const std::string text = std::string(object) + " frames=" + name + " up=0.5,-1,2e-3";
            SCOPED_TRACE(text);
            const ParseResult r = parseSwp(text, "frames.swp");
            ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
            const SwpObject& o = r.model->objects.back();
            ASSERT_TRUE(o.frames.has_value());
            EXPECT_EQ(*o.frames, mode);
            ASSERT_TRUE(o.up.has_value());
            EXPECT_EQ(o.up->x, 0.5);
            EXPECT_EQ(o.up->y, -1.0);
            EXPECT_EQ(o.up->z, 2e-3);
            EXPECT_EQ(r.extensions.size(), 2u) << describe(r.extensions);
            EXPECT_TRUE(r.errors.empty());
        }
    }
    // Without options nothing is set.
    const ParseResult plain = parseSwp("circ k 4 1", "frames.swp");
    ASSERT_TRUE(plain.model.has_value());
    EXPECT_FALSE(plain.model->objects[0].frames.has_value());
    EXPECT_FALSE(plain.model->objects[0].up.has_value());
}

TEST(SwpExtensions, CenterOnCirc) {
    const ParseResult r = parseSwp("circ c 4 1 center=-2,0.25\ncirc d 4 1 CENTER=1e2,-3", "center.swp");
    ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
    EXPECT_EQ(r.model->objects[0].center.x, -2.0);
    EXPECT_EQ(r.model->objects[0].center.y, 0.25);
    EXPECT_EQ(r.model->objects[1].center.x, 100.0);
    EXPECT_EQ(r.model->objects[1].center.y, -3.0);
    ASSERT_EQ(r.extensions.size(), 2u) << describe(r.extensions);
    EXPECT_EQ(r.extensions[1].loc.line, 2);
    EXPECT_EQ(r.extensions[1].loc.column, 12);
    const ParseResult plain = parseSwp("circ c 4 1", "center.swp");
    ASSERT_TRUE(plain.model.has_value());
    EXPECT_EQ(plain.model->objects[0].center.x, 0.0);
    EXPECT_EQ(plain.model->objects[0].center.y, 0.0);
}

TEST(SwpExtensions, OptionsMayFollowOnTheNextLine) {
    // Tokens, not lines: an option belongs to the object before it.
    const ParseResult r =
        parseSwp("circ c 4 1\nsrev s 6 c\n  axis=x\n  # comment\ncirc d 4 1\n\tframes=mit", "lines.swp");
    ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
    EXPECT_EQ(r.model->objects[1].axis, Axis::X);
    EXPECT_EQ(r.model->objects[2].frames, FrameMode::Mit);
}

TEST(SwpExtensions, AllTogetherAreNotesNeverErrors) {
    const char* text =
        "# everything at once\n"
        "BEZ2 profile 8 4 [0 0] [-1 0] [-1 1] [0 1] frames=MIT\n"
        "Circ path 16 2 center=0.5,0.5 up=0,0,1\n"
        "SREV vase 12 profile axis=z\n"
        "Gcyl tube profile path frames=frenet up=1,0,0\n";
    const ParseResult r = parseSwp(text, "all.swp");
    ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
    EXPECT_TRUE(r.errors.empty());
    EXPECT_TRUE(r.warnings.empty()) << describe(r.warnings);
    // one for the comments, 4 keywords, 6 options
    EXPECT_EQ(r.extensions.size(), 11u) << describe(r.extensions);
    for (const Diagnostic& d : r.extensions) {
        EXPECT_EQ(d.severity, Diagnostic::Severity::Note);
        EXPECT_FALSE(d.message.empty());
        EXPECT_GE(d.loc.line, 1);
        EXPECT_LE(d.loc.line, 5);
    }
    const SwpModel& m = *r.model;
    EXPECT_EQ(m.objects[0].frames, FrameMode::Mit);
    EXPECT_EQ(m.objects[1].center.x, 0.5);
    EXPECT_EQ(m.objects[2].axis, Axis::Z);
    EXPECT_EQ(m.objects[3].frames, FrameMode::Frenet);
    EXPECT_EQ(m.objects[3].profile.object, 0u);
    EXPECT_EQ(m.objects[3].sweep.object, 1u);
}

}  // namespace
}  // namespace swept::test
