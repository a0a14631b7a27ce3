// parseSwp on the course's sample files (reference README §6): every file
// the course's program accepts gives the objects that program reads.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "swp_test_helpers.h"

namespace swept::test {
namespace {

/// One object as the course's program logs it while reading (logs/, edge/).
struct LoggedObject {
    std::string kind, name;
    long count = -1;     ///< "  N cps"
    std::string radius;  ///< "  radius [R]", as printed (a float, 6 digits)
    std::string profile, sweep;
};

/// The objects of a course log, in order; nullopt if the file is missing.
std::optional<std::vector<LoggedObject>> readCourseLog(const std::string& path) {
    const auto text = readFile(path);
    if (!text) return std::nullopt;
    std::vector<LoggedObject> objects;
    std::istringstream in(*text);
    std::string line;
    auto between = [](const std::string& s, std::size_t from) {
        const std::size_t a = s.find('[', from);
        const std::size_t b = s.find(']', a);
        return a == std::string::npos || b == std::string::npos ? std::string() : s.substr(a + 1, b - a - 1);
    };
    while (std::getline(in, line)) {
        if (line.rfind(">object ", 0) == 0) {
            objects.emplace_back();
        } else if (objects.empty()) {
            continue;
        } else if (line.rfind(" reading ", 0) == 0) {
            objects.back().kind = line.substr(9, 4);
            objects.back().name = between(line, 13);
        } else if (line.size() > 4 && line.compare(line.size() - 4, 4, " cps") == 0) {
            objects.back().count = std::stol(line);
        } else if (line.rfind("  radius [", 0) == 0) {
            objects.back().radius = between(line, 0);
        } else if (line.rfind("  profile [", 0) == 0) {
            objects.back().profile = between(line, 0);
            const std::size_t s = line.find("sweep [");
            if (s != std::string::npos) objects.back().sweep = between(line, s);
        }
    }
    return objects;
}

/// The log the reference wrote for a sample file (README §2, §9).
std::string logPathFor(const std::string& dir, const std::string& file) {
    const std::filesystem::path p(file);
    const std::string folder = p.parent_path().filename().string();
    const std::string stem = p.stem().string();
    if (folder == "edge") return dir + "/edge/" + stem + ".stderr.txt";
    if (folder == "swp-student") return dir + "/logs/student_" + stem + ".stderr.txt";
    return dir + "/logs/" + stem + ".stderr.txt";
}

std::vector<std::string> courseSamples(const std::string& dir) {
    std::vector<std::string> files;
    for (const std::string& f : swpFilesIn(dir, {"swp", "swp-derived", "swp-student"}))
        if (baseName(f) != "pawn2.swp") files.push_back(f);
    return files;
}

ParseResult parseFile(const std::string& path) {
    const auto text = readFile(path);
    EXPECT_TRUE(text.has_value()) << path;
    return parseSwp(text.value_or(""), baseName(path));
}

const SwpObject& object(const ParseResult& r, std::size_t i) {
    static const SwpObject none;
    if (!r.model || i >= r.model->objects.size()) {
        ADD_FAILURE() << "no object " << i;
        return none;
    }
    return r.model->objects[i];
}

/// Whether the parse gave a model of `count` objects; if not, the errors or the count.
testing::AssertionResult hasObjects(const ParseResult& r, std::size_t count) {
    if (!r.model) return testing::AssertionFailure() << "no model\n" << describe(r.errors);
    if (r.model->objects.size() != count)
        return testing::AssertionFailure() << r.model->objects.size() << " objects, not " << count;
    return testing::AssertionSuccess();
}

/// Whether the object is a curve of this kind, with these STEPS and this many control points.
testing::AssertionResult curveIs(const SwpObject& o, ObjectKind kind, std::uint32_t steps, std::size_t count) {
    if (o.kind != kind) return testing::AssertionFailure() << o.name << " is a " << keywordOf(o.kind);
    if (o.steps != steps) return testing::AssertionFailure() << o.name << " has STEPS " << o.steps;
    if (o.points.size() != count)
        return testing::AssertionFailure() << o.name << " has " << o.points.size() << " control points";
    return testing::AssertionSuccess();
}

/// A control point expected at an index; z is 0 for the 2D kinds.
struct PointAt {
    std::size_t i;
    double x, y, z = 0.0;
};

/// The object's control points at these indices are exactly these.
void expectPoints(const SwpObject& o, std::initializer_list<PointAt> points) {
    for (const PointAt& p : points) {
        EXPECT_LT(p.i, o.points.size()) << o.name;
        if (p.i >= o.points.size()) continue;
        EXPECT_EQ(o.points[p.i].x, p.x) << o.name << " point " << p.i;
        EXPECT_EQ(o.points[p.i].y, p.y) << o.name << " point " << p.i;
        EXPECT_EQ(o.points[p.i].z, p.z) << o.name << " point " << p.i;
    }
}

TEST(SwpParse, AcceptsEveryCourseSample) {
    SWEPT_REQUIRE_REFERENCE(dir);
    const auto files = courseSamples(dir);
    ASSERT_GE(files.size(), 29u) << "the reference's swp/, swp-derived/ and swp-student/ folders";
    for (const std::string& file : files) {
        SCOPED_TRACE(file);
        const ParseResult r = parseFile(file);
        EXPECT_TRUE(r.errors.empty()) << describe(r.errors);
        ASSERT_TRUE(r.model.has_value());
        EXPECT_TRUE(r.extensions.empty()) << "a course file uses no extension\n" << describe(r.extensions);
        if (baseName(file) != "mystery.swp") {
            EXPECT_TRUE(r.warnings.empty()) << describe(r.warnings);
        }
    }
}

TEST(SwpParse, ReadsWhatTheCourseParserReads) {
    // The oracle is a transcription of the course's parseFile with istream >>.
    SWEPT_REQUIRE_REFERENCE(dir);
    for (const std::string& file : swpFilesIn(dir, {"swp", "swp-derived", "swp-student", "edge"})) {
        SCOPED_TRACE(file);
        const std::string text = readFile(file).value_or("");
        const CourseResult course = courseParse(text);
        const ParseResult r = parseSwp(text, baseName(file));
        if (course.outcome != CourseResult::Outcome::Accepted) continue;  // the err-* files
        if (!r.extensions.empty()) continue;
        ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
        std::string why;
        EXPECT_TRUE(sameAsCourse(*r.model, course, &why)) << why;
    }
}

TEST(SwpParse, MatchesTheCourseLogs) {
    // logs/*.stderr.txt: what the course's binary printed while reading each
    // file (kind, name, control point count, radius, referenced names).
    SWEPT_REQUIRE_REFERENCE(dir);
    auto files = courseSamples(dir);
    for (const std::string& f : swpFilesIn(dir, {"edge"}))
        if (baseName(f).rfind("ok-", 0) == 0 || baseName(f).rfind("closed", 0) == 0 || baseName(f).rfind("tz-", 0) == 0)
            files.push_back(f);
    std::size_t checked = 0;
    for (const std::string& file : files) {
        SCOPED_TRACE(file);
        const auto log = readCourseLog(logPathFor(dir, file));
        ASSERT_TRUE(log.has_value()) << logPathFor(dir, file);
        const ParseResult r = parseFile(file);
        ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
        const auto& objects = r.model->objects;
        ASSERT_EQ(objects.size(), log->size());
        for (std::size_t i = 0; i < objects.size(); ++i) {
            const SwpObject& o = objects[i];
            const LoggedObject& l = (*log)[i];
            SCOPED_TRACE("object " + std::to_string(i));
            EXPECT_EQ(keywordOf(o.kind), l.kind);
            EXPECT_EQ(o.name, l.name);
            if (l.count >= 0) {
                EXPECT_EQ(static_cast<long>(o.points.size()), l.count);
            }
            if (o.kind == ObjectKind::Circ) {
                std::ostringstream printed;  // the course prints its float radius with <<
                printed << static_cast<float>(o.radius);
                EXPECT_EQ(printed.str(), l.radius);
            }
            if (o.kind == ObjectKind::Srev || o.kind == ObjectKind::Gcyl) {
                EXPECT_EQ(o.profile.name, l.profile);
                ASSERT_LT(o.profile.object, i);
                EXPECT_EQ(objects[o.profile.object].name, l.profile);
            }
            if (o.kind == ObjectKind::Gcyl) {
                EXPECT_EQ(o.sweep.name, l.sweep);
                ASSERT_LT(o.sweep.object, i);
                EXPECT_EQ(objects[o.sweep.object].name, l.sweep);
            }
            ++checked;
        }
    }
    EXPECT_GT(checked, 150u);
}

TEST(SwpParse, CoreSampleInDetail) {
    SWEPT_REQUIRE_REFERENCE(dir);
    const ParseResult r = parseFile(dir + "/swp/core.swp");
    ASSERT_TRUE(hasObjects(r, 4));
    const ObjectKind kinds[] = {ObjectKind::Bez2, ObjectKind::Bsp2, ObjectKind::Bez3, ObjectKind::Bsp3};
    for (std::size_t i = 0; i < 4; ++i) {
        const SwpObject& o = object(r, i);
        EXPECT_EQ(o.kind, kinds[i]);
        EXPECT_EQ(o.name, ".");
        EXPECT_TRUE(o.anonymous());
        EXPECT_EQ(o.steps, 20u);
        EXPECT_EQ(o.points.size(), 4u);
        EXPECT_FALSE(o.frames.has_value());
        EXPECT_FALSE(o.up.has_value());
    }
    expectPoints(object(r, 0), {{0, 3, 0}, {2, 1, 1}, {3, 1, 0}});  // point 2 is "[1 1]        " with trailing blanks
    expectPoints(object(r, 1), {{0, -1, 0}, {3, -3, 0}});
    expectPoints(object(r, 2), {{0, -1, -2, 0}, {1, 0, -1, 1}, {3, 1, -2, 0}});
    expectPoints(object(r, 3), {{0, -2, 0, 1}, {3, 2, 0, -1}});
    // Locations: the keyword and the name of each object.
    EXPECT_EQ(object(r, 0).loc.line, 1);
    EXPECT_EQ(object(r, 0).loc.column, 1);
    EXPECT_EQ(object(r, 0).nameLoc.column, 6);
    EXPECT_EQ(object(r, 1).loc.line, 7);
    EXPECT_EQ(object(r, 2).loc.line, 13);
    EXPECT_EQ(object(r, 3).loc.line, 19);
    EXPECT_FALSE(r.model->find(".").has_value());
}

TEST(SwpParse, NormSampleWithFourPointsOnOneLine) {
    SWEPT_REQUIRE_REFERENCE(dir);
    const ParseResult r = parseFile(dir + "/swp/norm.swp");
    ASSERT_TRUE(hasObjects(r, 2));
    const SwpObject& profile = object(r, 0);
    ASSERT_TRUE(curveIs(profile, ObjectKind::Bez2, 50, 4));
    EXPECT_EQ(profile.name, "profile");
    expectPoints(profile, {{0, -2, 2}, {1, -4, 0}, {2, 0, 0}, {3, -2, -2}});
    const SwpObject& srev = object(r, 1);
    EXPECT_EQ(srev.kind, ObjectKind::Srev);
    EXPECT_TRUE(srev.anonymous());
    EXPECT_EQ(srev.steps, 90u);
    EXPECT_EQ(srev.axis, Axis::Y);
    EXPECT_EQ(srev.profile.name, "profile");
    EXPECT_EQ(srev.profile.object, 0u);
    EXPECT_EQ(srev.loc.line, 4);
    EXPECT_EQ(srev.profile.loc.line, 4);
    EXPECT_EQ(srev.profile.loc.column, 11);
}

TEST(SwpParse, FlorusSampleWithCrlfAndNoFinalNewline) {
    SWEPT_REQUIRE_REFERENCE(dir);
    const std::string text = readFile(dir + "/swp/florus.swp").value_or("");
    ASSERT_NE(text.find("\r\n"), std::string::npos);
    ASSERT_NE(text.back(), '\n');
    const ParseResult r = parseSwp(text, "florus.swp");
    ASSERT_TRUE(hasObjects(r, 3));
    const SwpObject& profile = object(r, 0);
    ASSERT_TRUE(curveIs(profile, ObjectKind::Bsp2, 5, 28));
    EXPECT_EQ(profile.name, "profile");  // not "profile\r"
    expectPoints(profile, {{0, -0.173910, 0.213798}, {27, -0.796679, -0.056800}});
    const SwpObject& sweep = object(r, 1);
    EXPECT_EQ(sweep.kind, ObjectKind::Circ);
    EXPECT_EQ(sweep.name, "sweep");
    EXPECT_EQ(sweep.steps, 60u);
    EXPECT_EQ(sweep.radius, 2.3);
    const SwpObject& gcyl = object(r, 2);
    EXPECT_EQ(gcyl.kind, ObjectKind::Gcyl);
    EXPECT_EQ(gcyl.name, "florus");
    EXPECT_EQ(gcyl.profile.name, "profile");
    EXPECT_EQ(gcyl.sweep.name, "sweep");  // the last token, cut by the end of the file
    EXPECT_EQ(gcyl.profile.object, 0u);
    EXPECT_EQ(gcyl.sweep.object, 1u);
    // Columns count bytes; a CR is the last byte of its line.
    EXPECT_EQ(gcyl.loc.line, 33);
    EXPECT_EQ(gcyl.sweep.loc.line, 33);
    EXPECT_EQ(gcyl.sweep.loc.column, 21);
    EXPECT_EQ(sweep.loc.line, 31);
}

TEST(SwpParse, OddDelimitersAreReadLikeTheCourse) {
    // edge/ok-odd-delimiters.swp: "(1 0) {2 1} <2 2> x1 3y" are the points
    // (1,0), (2,1), (2,2), (1,3) (README §6.3).
    SWEPT_REQUIRE_REFERENCE(dir);
    const ParseResult r = parseFile(dir + "/edge/ok-odd-delimiters.swp");
    ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
    EXPECT_TRUE(r.warnings.empty()) << describe(r.warnings);
    EXPECT_TRUE(r.extensions.empty()) << describe(r.extensions);
    ASSERT_EQ(r.model->objects.size(), 2u);
    const SwpObject& a = object(r, 0);
    ASSERT_TRUE(curveIs(a, ObjectKind::Bez2, 4, 4));
    expectPoints(a, {{0, 1, 0}, {1, 2, 1}, {2, 2, 2}, {3, 1, 3}});
    const SwpObject& s = object(r, 1);
    EXPECT_EQ(s.kind, ObjectKind::Srev);
    EXPECT_EQ(s.name, "s");
    EXPECT_EQ(s.steps, 6u);
    EXPECT_EQ(s.profile.object, 0u);
}

TEST(SwpParse, MysteryMissingBracketIsSurvivedWithAWarning) {
    // swp-student/mystery.swp line 10 is "[0.19134 0.46194" without its ']':
    // the course takes the next line's '[' as the closer and its '0' as the
    // next opener, so the next point reads ".000000 1.0000" = (0, 1).
    SWEPT_REQUIRE_REFERENCE(dir);
    const ParseResult r = parseFile(dir + "/swp-student/mystery.swp");
    ASSERT_EQ(r.warnings.size(), 1u) << describe(r.warnings);
    const Diagnostic& w = r.warnings[0];
    EXPECT_EQ(w.severity, Diagnostic::Severity::Warning);
    EXPECT_EQ(w.file, "mystery.swp");
    EXPECT_EQ(w.loc.line, 11);  // the '[' taken as the closer
    EXPECT_EQ(w.loc.column, 1);
    EXPECT_NE(w.message.find("control point 8 of 19"), std::string::npos) << w.message;
    EXPECT_NE(w.message.find("opened at 10:1"), std::string::npos) << w.message;
    EXPECT_NE(w.message.find("no closing delimiter"), std::string::npos) << w.message;
    // What it reads:
    ASSERT_TRUE(hasObjects(r, 3));
    const SwpObject& profile = object(r, 0);
    ASSERT_TRUE(curveIs(profile, ObjectKind::Bsp2, 8, 19));
    expectPoints(
        profile,
        {{0, 0.0, -1.0}, {7, 0.19134, 0.46194}, {8, 0.0, 1.0}, {9, -0.19134, 0.46194}, {18, 0.707107, -0.707107}});
    const SwpObject& sweep = object(r, 1);
    EXPECT_EQ(sweep.kind, ObjectKind::Bsp3);
    ASSERT_EQ(sweep.points.size(), 14u);
    expectPoints(sweep, {{0, 0.0, 2.5, 0.0}, {3, 0.0, 0.0, -2.5}, {13, 2.5, 0.0, 0.0}});
    EXPECT_EQ(object(r, 2).kind, ObjectKind::Gcyl);
}

TEST(SwpParse, RejectsPawn2WithALocatedError) {
    // pawn2.swp starts with "cmr2", a type the course does not know.
    SWEPT_REQUIRE_REFERENCE(dir);
    const ParseResult r = parseFile(dir + "/swp-student/pawn2.swp");
    EXPECT_FALSE(r.model.has_value());
    ASSERT_FALSE(r.errors.empty());
    const Diagnostic& e = r.errors[0];
    EXPECT_EQ(e.severity, Diagnostic::Severity::Error);
    EXPECT_EQ(e.file, "pawn2.swp");
    EXPECT_EQ(e.loc.line, 1);
    EXPECT_EQ(e.loc.column, 1);
    EXPECT_EQ(e.message.rfind("unknown object type 'cmr2'; expected bez2, bez3, bsp2, bsp3, circ, srev or gcyl, or one "
                              "of swept's bezier, bspline, nurbs, hermite, catmull or interp (each with 2 or 3)",
                              0),
              0u)
        << e.message;
    EXPECT_EQ(formatDiagnostic(e).rfind("pawn2.swp:1:1: error: unknown object type 'cmr2'", 0), 0u);
}

TEST(SwpParse, UnknownKeywordDoesNotCascade) {
    // pawn2.swp: "cmr2 profile 8 16 ..." then "srev pawn 90 profile". The
    // curve 'profile' is missing only because its keyword was wrong; saying
    // that it "is not defined" as well repeats the first error.
    SWEPT_REQUIRE_REFERENCE(dir);
    const ParseResult r = parseFile(dir + "/swp-student/pawn2.swp");
    EXPECT_EQ(r.errors.size(), 1u) << describe(r.errors);
}

TEST(SwpParse, EdgeErrorFilesAreRejectedWhereTheCourseFails) {
    // edge/err-*.swp and bad-comma-separated.swp, with the reference's
    // message in edge/*.stderr.txt; swept gives the place.
    SWEPT_REQUIRE_REFERENCE(dir);
    struct Case {
        const char* file;
        const char* courseMessage;
        LocatedError error;
    };
    const Case cases[] = {
        {"err-bez-not-3n1.swp",
         "evalBezier must be called with 3n+1 control points.",
         {1, 11,
          "bez2 'a' has 5 control points; a piecewise cubic Bezier needs 3k+1 (4, 7, 10, ...): remove 1 or add 2"}},
        {"err-bsp-too-few.swp",
         "evalBspline must be called with 4 or more control points.",
         {1, 11, "bsp2 'a' has 3 control points; a cubic B-spline needs at least 4"}},
        {"err-duplicate-name.swp", "error, [a] already exists", {6, 6, "name 'a' is already used by the bez2 at 1:6"}},
        {"err-missing-profile.swp",
         "failed: [nosuch] doesn't exist!",
         {1, 11, "the profile of srev 's' refers to 'nosuch', which is not defined"}},
        {"err-srev-3d-profile.swp",
         "failed: [a] isn't 2d!",
         {6, 11,
          "the profile of srev 's' must be a 2D curve (bez2, bsp2, circ, bezier2, bspline2, nurbs2, hermite2, "
          "catmull2, interp2 or conic2), but 'a' at 1:6 is a bez3 (all its z are 0: "
          "write it as a bez2)"}},
        {"bad-comma-separated.swp",
         nullptr,
         {2, 3,
          "expected y coordinate of control point 1 of 4 of bez2 'a', found ',0]' (numbers are separated by blanks, "
          "not commas)"}},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.file);
        const std::string path = dir + "/edge/" + c.file;
        if (c.courseMessage) {
            const std::string log = readFile(path.substr(0, path.size() - 4) + ".stderr.txt").value_or("");
            EXPECT_NE(log.find(c.courseMessage), std::string::npos) << "the reference's own message";
        }
        expectOnlyError(parseFile(path), c.error);
    }
}

TEST(SwpParse, EdgeFilesTheCourseRejectsOnlyForAnExtension) {
    // err-comment.swp ("# comment") and err-uppercase-keyword.swp ("Bez2")
    // are rejected by the course; in swept they are extensions, reported as notes.
    SWEPT_REQUIRE_REFERENCE(dir);
    for (const char* file : {"err-comment.swp", "err-uppercase-keyword.swp"}) {
        SCOPED_TRACE(file);
        const ParseResult r = parseFile(dir + "/edge/" + file);
        ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
        ASSERT_EQ(r.model->objects.size(), 1u);
        EXPECT_EQ(r.model->objects[0].kind, ObjectKind::Bez2);
        EXPECT_EQ(r.model->objects[0].points.size(), 4u);
        ASSERT_EQ(r.extensions.size(), 1u) << describe(r.extensions);
        EXPECT_EQ(r.extensions[0].severity, Diagnostic::Severity::Note);
        EXPECT_EQ(r.extensions[0].loc.line, 1);
        EXPECT_EQ(r.extensions[0].loc.column, 1);
    }
}

}  // namespace
}  // namespace swept::test
