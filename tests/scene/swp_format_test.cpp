// formatSwp: canonical text that parses back to the same model.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "swp_test_helpers.h"

namespace swept::test {
namespace {

/// parseSwp(formatSwp(model)) must give the model again, and formatting
/// that must give the same text.
void expectRoundTrip(const SwpModel& model, const std::string& label) {
    SCOPED_TRACE(label);
    const std::string text = formatSwp(model);
    const ParseResult again = parseSwp(text, "formatted.swp");
    ASSERT_TRUE(again.model.has_value()) << text << "\n" << describe(again.errors);
    EXPECT_TRUE(again.warnings.empty()) << describe(again.warnings);
    std::string why;
    EXPECT_TRUE(sameModel(*again.model, model, &why)) << why << "\n" << text;
    EXPECT_EQ(formatSwp(*again.model), text) << "formatSwp is not idempotent";
}

TEST(SwpFormat, RoundTripsEveryAcceptedReferenceFile) {
    SWEPT_REQUIRE_REFERENCE(dir);
    std::size_t files = 0;
    for (const AcceptedSample& sample : acceptedSamples(dir)) {
        expectRoundTrip(sample.model, sample.file);
        ++files;
    }
    EXPECT_GE(files, 39u);
}

TEST(SwpFormat, CourseFilesFormatToCourseFiles) {
    // Without options the canonical text is plain course syntax: the course's
    // parser (transcribed in swp_test_helpers.h) reads the same objects.
    SWEPT_REQUIRE_REFERENCE(dir);
    for (const AcceptedSample& sample : acceptedSamples(dir)) {
        SCOPED_TRACE(sample.file);
        const std::string text = formatSwp(sample.model);
        EXPECT_TRUE(parseSwp(text, "f.swp").extensions.empty());
        const CourseResult course = courseParse(text);
        ASSERT_EQ(course.outcome, CourseResult::Outcome::Accepted);
        std::string why;
        EXPECT_TRUE(sameAsCourse(sample.model, course, &why)) << why;
    }
}

TEST(SwpFormat, RoundTripsTheExamples) {
    std::size_t models = 0;
    for (const auto& entry : std::filesystem::directory_iterator(std::string(SWEPT_SOURCE_DIR) + "/examples")) {
        if (entry.path().extension() != ".swp") continue;
        ++models;
        const std::string path = entry.path().string();
        const std::string name = entry.path().filename().string();
        const auto text = readFile(path);
        ASSERT_TRUE(text.has_value()) << path;
        const ParseResult r = parseSwp(*text, name);
        ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
        expectRoundTrip(*r.model, name);
    }
    EXPECT_GE(models, 6u);
}

TEST(SwpFormat, CanonicalText) {
    // Expected text written by hand from the header's description.
    const ParseResult ok = parseSwp(
        "BEZ2 a 4 4 (1 0) {2 1} <2 2> x1 3y   # odd delimiters\n"
        "Srev s 6 a AXIS=Z\n"
        "bsp3 p 10 4 [0 0 0] [1 0.5 -0] [1 1 1e-3] [0 1 1]\n"
        "circ c 12 .25 center=-2,0 frames=mit\n"
        "gcyl g c p up=0,0,1 frames=FRENET\n"
        "srev y 3 c axis=y",
        "canon.swp");
    ASSERT_TRUE(ok.model.has_value()) << describe(ok.errors);
    EXPECT_EQ(formatSwp(*ok.model),
              "bez2 a 4 4\n[1 0]\n[2 1]\n[2 2]\n[1 3]\n"
              "\n"
              "srev s 6 a axis=z\n"
              "\n"
              "bsp3 p 10 4\n[0 0 0]\n[1 0.5 -0]\n[1 1 0.001]\n[0 1 1]\n"
              "\n"
              "circ c 12 0.25 center=-2,0 frames=mit\n"
              "\n"
              "gcyl g c p frames=frenet up=0,0,1\n"
              "\n"
              "srev y 3 c\n");
    EXPECT_EQ(formatSwp(SwpModel{}), "");
}

TEST(SwpFormat, ExactDoubles) {
    // Shortest text that reads back to the same double, for awkward values.
    const double values[] = {0.1,
                             1.0 / 3.0,
                             -0.0,
                             2e-30,  // v / 2 is the smallest accepted magnitude
                             2.0000000000000002e-30,
                             9.999999999999999e29,
                             -9.999999999999999e29,
                             123456789.12345679,
                             9007199254740993.0,
                             -2.5e-29,
                             0.30000000000000004,
                             1e22,
                             1e23};
    SwpModel m;
    for (double v : values) {
        SwpObject c;
        c.kind = ObjectKind::Bez3;
        c.name = ".";
        c.steps = 1;
        c.points = {{v, -v, v * 0.5}, {v, v, v}, {0.0, v, -v}, {v, 1.0, 2.0}};
        m.objects.push_back(c);
        SwpObject circ;
        circ.kind = ObjectKind::Circ;
        circ.name = ".";
        circ.steps = 7;
        circ.radius = v;
        m.objects.push_back(circ);
    }
    expectRoundTrip(m, "awkward doubles");
    // -0 keeps its sign.
    const std::string text = formatSwp(m);
    const ParseResult r = parseSwp(text, "z.swp");
    ASSERT_TRUE(r.model.has_value());
    EXPECT_TRUE(std::signbit(r.model->objects[4].points[0].x));
    EXPECT_TRUE(std::signbit(r.model->objects[5].radius));
}

TEST(SwpFormat, RoundTripsTinyOptionValues) {
    // Option values are numbers like the others: values at the ends of the
    // accepted range (docs/swp-format.md) must come back too.
    SwpModel m;
    SwpObject c;
    c.kind = ObjectKind::Circ;
    c.name = "c";
    c.steps = 8;
    c.radius = 1.0;
    c.center = {1e-30, -1.0000000000000001e-30};
    c.up = Vec3{1.0, 1.0000000000000002e-30, 9.999999999999999e29};
    m.objects.push_back(c);
    expectRoundTrip(m, "option values at the ends of the range");
}

/// A random double that swept accepts: random bits (sign, mantissa, and any
/// binary exponent from -99 to 98, within 1e-30..1e30), or a "nice" number.
double randomDouble(Rng& rng) {
    if (rng.integer(0, 3) == 0) return rng.integer(-1000, 1000) / 8.0;
    std::uint64_t bits = rng.engine()();
    const std::uint64_t exponent = static_cast<std::uint64_t>(1023 + rng.integer(-99, 98));
    bits = (bits & 0x800fffffffffffffull) | (exponent << 52);
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
}

/// Fields of one of swept's curve kinds that make a valid object.
void randomSweptCurve(Rng& rng, SwpObject& o) {
    const bool flat = isPlanarCurve(o.kind);
    std::size_t count = 0;
    switch (o.kind) {
        case ObjectKind::Bezier2:
        case ObjectKind::Bezier3:
            o.degree = static_cast<std::uint32_t>(rng.integer(1, 15));
            count = o.degree * static_cast<std::size_t>(rng.integer(1, 3)) + 1;
            break;
        case ObjectKind::BSpline2:
        case ObjectKind::BSpline3:
        case ObjectKind::Nurbs2:
        case ObjectKind::Nurbs3: {
            o.degree = static_cast<std::uint32_t>(rng.integer(1, 15));
            count = o.degree + 1 + static_cast<std::size_t>(rng.integer(0, 5));
            o.knotMode = static_cast<KnotMode>(rng.integer(0, 3));
            if (o.knotMode == KnotMode::Explicit) {
                // Non-decreasing, no knot repeated more than p + 1 times, U[p] < U[n].
                double u = rng.uniform(-100.0, 100.0);
                for (std::size_t k = 0; k < count + o.degree + 1; ++k) {
                    o.knots.push_back(u);
                    if (k % (o.degree + 1) == o.degree || rng.integer(0, 1) == 0) u += rng.uniform(0.1, 3.0);
                }
            }
            if (o.kind == ObjectKind::Nurbs2 || o.kind == ObjectKind::Nurbs3)
                for (std::size_t k = 0; k < count; ++k) o.weights.push_back(rng.uniform(1e-3, 10.0));
            break;
        }
        case ObjectKind::Hermite2:
        case ObjectKind::Hermite3:
            count = 2 * static_cast<std::size_t>(rng.integer(2, 6));
            break;
        default:
            o.closed = rng.integer(0, 1) == 1;
            count = static_cast<std::size_t>(rng.integer(o.closed ? 3 : 2, 9));
            if (o.kind == ObjectKind::Catmull2 || o.kind == ObjectKind::Catmull3)
                o.param = static_cast<CatmullRomParam>(rng.integer(0, 2));
            break;
    }
    for (std::size_t k = 0; k < count; ++k)
        o.points.push_back({randomDouble(rng), randomDouble(rng), flat ? 0.0 : randomDouble(rng)});
}

SwpModel randomModel(Rng& rng) {
    SwpModel m;
    std::vector<std::size_t> planar, curves;
    const int n = rng.integer(1, 12);
    for (int i = 0; i < n; ++i) {
        SwpObject o;
        const int kind = rng.integer(0, 18);
        o.kind = static_cast<ObjectKind>(kind);
        if ((o.kind == ObjectKind::Srev || o.kind == ObjectKind::Gcyl) && planar.empty()) o.kind = ObjectKind::Circ;
        o.name = rng.integer(0, 3) == 0 ? "." : "o" + std::to_string(i);
        o.steps = static_cast<std::uint32_t>(rng.integer(1, 2147483647));
        const bool frameable = isCurve(o.kind) || o.kind == ObjectKind::Gcyl;
        switch (o.kind) {
            case ObjectKind::Bez2:
            case ObjectKind::Bez3:
            case ObjectKind::Bsp2:
            case ObjectKind::Bsp3: {
                const bool bez = o.kind == ObjectKind::Bez2 || o.kind == ObjectKind::Bez3;
                const bool flat = o.kind == ObjectKind::Bez2 || o.kind == ObjectKind::Bsp2;
                const int count = bez ? 3 * rng.integer(1, 4) + 1 : rng.integer(4, 12);
                for (int k = 0; k < count; ++k)
                    o.points.push_back({randomDouble(rng), randomDouble(rng), flat ? 0.0 : randomDouble(rng)});
                break;
            }
            case ObjectKind::Circ:
                o.radius = randomDouble(rng);
                if (rng.integer(0, 2) == 0) {
                    o.center = {randomDouble(rng), randomDouble(rng)};
                    // A circle resolvable where it stands (docs/swp-format.md).
                    const double far = std::max(std::abs(o.center.x), std::abs(o.center.y));
                    if (o.radius != 0.0 && std::abs(o.radius) < 1e-14 * far) o.radius = 0.5 * far;
                }
                break;
            case ObjectKind::Srev:
                o.profile.object =
                    planar[static_cast<std::size_t>(rng.integer(0, static_cast<int>(planar.size()) - 1))];
                o.profile.name = m.objects[o.profile.object].name;
                o.axis = static_cast<Axis>(rng.integer(0, 2));
                break;
            case ObjectKind::Gcyl:
                o.steps = 0;
                o.profile.object =
                    planar[static_cast<std::size_t>(rng.integer(0, static_cast<int>(planar.size()) - 1))];
                o.profile.name = m.objects[o.profile.object].name;
                o.sweep.object = curves[static_cast<std::size_t>(rng.integer(0, static_cast<int>(curves.size()) - 1))];
                o.sweep.name = m.objects[o.sweep.object].name;
                break;
            default:
                randomSweptCurve(rng, o);
                break;
        }
        if (isCurve(o.kind) && rng.integer(0, 3) == 0) {
            const double t = std::abs(randomDouble(rng));
            o.tolerance = t > 0.0 ? t : 1.0;
        }
        if (frameable && rng.integer(0, 2) == 0) o.frames = static_cast<FrameMode>(rng.integer(0, 2));
        if (frameable && rng.integer(0, 2) == 0) {
            Vec3 up{0.0};
            while (!(glm::length(up) > 0.0)) up = rng.point(-10, 10);
            o.up = up;
        }
        if (!o.anonymous() && isCurve(o.kind)) {
            curves.push_back(m.objects.size());
            if (isPlanarCurve(o.kind)) planar.push_back(m.objects.size());
        }
        m.objects.push_back(std::move(o));
    }
    return m;
}

TEST(SwpFormat, RoundTripsRandomModels) {
    Rng rng(20240611);
    for (int i = 0; i < 300; ++i) {
        const SwpModel m = randomModel(rng);
        expectRoundTrip(m, "random model " + std::to_string(i));
        if (HasFailure()) break;
    }
}

TEST(SwpFormat, NumbersAreNeverLongerThan17SignificantDigits) {
    // Random doubles of every accepted magnitude: each number of the text
    // reads back to the same double and is no longer than %.17g writes it.
    Rng rng(1710);
    SwpModel m;
    std::vector<double> values;
    for (int i = 0; i < 400; ++i) {
        SwpObject c;
        c.kind = ObjectKind::Bez3;
        c.name = ".";
        c.steps = 1;
        for (int k = 0; k < 4; ++k) {
            Point3 p;
            for (int a = 0; a < 3; ++a) {
                const double v =
                    (rng.integer(0, 1) ? -1 : 1) * rng.uniform(1, 10) * std::pow(10.0, rng.integer(-30, 29));
                p[a] = v;
                values.push_back(v);
            }
            c.points.push_back(p);
        }
        m.objects.push_back(c);
    }
    // The numbers of the text: the words between '[' and ']', in order.
    const std::string text = formatSwp(m);
    std::vector<std::string> words;
    for (std::size_t open = text.find('['); open != std::string::npos; open = text.find('[', open + 1)) {
        std::istringstream point(text.substr(open + 1, text.find(']', open) - open - 1));
        for (std::string word; point >> word;) words.push_back(word);
    }
    ASSERT_EQ(words.size(), values.size()) << text.substr(0, 400);
    for (std::size_t i = 0; i < values.size(); ++i) {
        char longest[40];
        std::snprintf(longest, sizeof longest, "%.17g", values[i]);
        EXPECT_EQ(std::strtod(words[i].c_str(), nullptr), values[i]) << words[i];
        EXPECT_LE(words[i].size(), std::strlen(longest)) << words[i] << " against " << longest;
    }
}

TEST(SwpFormat, WritesUvOnlyWhenItIsNotTheDefault) {
    const char* text = "circ c 8 1\nsrev a 8 c uv=unit\nsrev b 8 c uv=arclength\ngcyl g c c uv=unit\n";
    const ParseResult r = parseSwp(text, "uv.swp");
    ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
    EXPECT_EQ(r.model->objects[1].uv, UvMode::Unit);
    EXPECT_EQ(r.model->objects[2].uv, UvMode::ArcLength);
    EXPECT_EQ(r.model->objects[3].uv, UvMode::Unit);
    EXPECT_EQ(formatSwp(*r.model), "circ c 8 1\n\nsrev a 8 c uv=unit\n\nsrev b 8 c\n\ngcyl g c c uv=unit\n");
    const ParseResult bad = parseSwp("circ c 8 1\nsrev a 8 c uv=square\n", "uv.swp");
    ASSERT_EQ(bad.errors.size(), 1u);
    EXPECT_EQ(bad.errors[0].message, "uv= of srev 'a' must be arclength or unit, found 'square'");
    const ParseResult curve = parseSwp("circ c 8 1 uv=unit\n", "uv.swp");
    ASSERT_EQ(curve.errors.size(), 1u);
    EXPECT_EQ(curve.errors[0].message,
              "uv= applies only to srev and gcyl; circ 'c' takes frames=, up=, center= or tolerance=");
}

TEST(SwpFormat, WritesCapsOnlyWhenTheyAreOff) {
    const char* text =
        "circ c 8 1\nbez3 p 4 4 [0 0 0] [1 0 0] [2 0 0] [3 0 1]\ngcyl a c p caps=no\ngcyl b c p caps=yes\n";
    const ParseResult r = parseSwp(text, "caps.swp");
    ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
    EXPECT_FALSE(r.model->objects[2].caps);
    EXPECT_TRUE(r.model->objects[3].caps);
    const std::string formatted = formatSwp(*r.model);
    EXPECT_NE(formatted.find("gcyl a c p caps=no\n"), std::string::npos) << formatted;
    EXPECT_NE(formatted.find("gcyl b c p\n"), std::string::npos) << formatted;
    const ParseResult bad = parseSwp("circ c 8 1\ngcyl g c c caps=maybe\n", "caps.swp");
    ASSERT_EQ(bad.errors.size(), 1u);
    EXPECT_EQ(bad.errors[0].message, "caps= of gcyl 'g' must be yes or no, found 'maybe'");
    const ParseResult onCurve = parseSwp("circ c 8 1 caps=no\n", "caps.swp");
    ASSERT_EQ(onCurve.errors.size(), 1u);
    EXPECT_EQ(onCurve.errors[0].message,
              "caps= applies only to srev, gcyl, loft and extrude; circ 'c' takes frames=, up=, center= or tolerance=");
}

TEST(SwpFormat, TurnsPitchScaleAndTwistRoundTrip) {
    const char* text =
        "circ c 8 0.2 center=1,0\nbez2 g 4 4 [0 1] [1 0.5] [2 0.5] [3 1]\n"
        "bez3 p 4 4 [0 0 0] [1 0 0] [2 0 0] [3 0 1]\n"
        "srev tilted 8 c axis=1,1,0.5\nsrev quarter 8 c angle=90\nsrev part 8 c turns=0.3\nsrev part2 8 c "
        "turns=0.3001\nsrev screw 8 c turns=2.5 "
        "pitch=0.75 caps=no\n"
        "gcyl ribbon c p scale=1,0.5,2 twist=-90 along=parameter\ngcyl graph c p scale=g twist_rate=15\n"
        "gcyl constant c p scale=0.5\ncirc h 8 0.1 center=1,0\ngcyl pipe c p holes=h,h\n";
    const ParseResult r = parseSwp(text, "shape.swp");
    ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
    const std::string formatted = formatSwp(*r.model);
    for (const char* line :
         {"srev tilted 8 c axis=1,1,0.5\n", "srev quarter 8 c angle=90\n", "srev part 8 c angle=108\n",
          "srev part2 8 c turns=0.3001\n", "srev screw 8 c caps=no turns=2.5 pitch=0.75\n",
          "gcyl ribbon c p scale=1,0.5,2 twist=-90 along=parameter\n", "gcyl graph c p scale=g twist_rate=15\n",
          "gcyl constant c p scale=0.5\n", "gcyl pipe c p holes=h,h\n"})
        EXPECT_NE(formatted.find(line), std::string::npos) << line << " in\n" << formatted;
    const ParseResult again = parseSwp(formatted, "again.swp");
    ASSERT_TRUE(again.model.has_value()) << describe(again.errors);
    EXPECT_EQ(formatSwp(*again.model), formatted);
}

}  // namespace
}  // namespace swept::test

namespace swept::test {
namespace {

TEST(SwpFormat, PatchesSurfacesFilesAndLoftsRoundTrip) {
    const char* text =
        "patch p 4 1 1 8 [0 0 0] [1 0 0] [0 1 0] [1 1 0] [1 0 0] [2 0 0] [1 1 0] [2 1 1] weights=1,2,1,1,1,1,1,1\n"
        "nsurf s 6 2 1 3 2 [0 0 0] [0 1 0] [1 0 1] [1 1 1] [2 0 0] [2 1 0] knots_u=uniform knots_v=0,0,2,2 "
        "tolerance=0.01\n"
        "bpt t 8 teapot.bpt\ncirc a 8 1\ncirc b 8 2\nloft l 5 1 2 a b closed=yes\n";
    const ParseResult r = parseSwp(text, "surfaces.swp");
    ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
    const std::string formatted = formatSwp(*r.model);
    for (const char* part :
         {"patch p 4 1 1 8\n", "weights=1,2,1,1,1,1,1,1\n", "nsurf s 6 2 1 3 2\n",
          "tolerance=0.01 knots_u=uniform knots_v=0,0,2,2\n", "bpt t 8 teapot.bpt\n", "loft l 5 1 2 a b closed=yes\n"})
        EXPECT_NE(formatted.find(part), std::string::npos) << part << " in\n" << formatted;
    const ParseResult again = parseSwp(formatted, "again.swp");
    ASSERT_TRUE(again.model.has_value()) << describe(again.errors);
    EXPECT_EQ(formatSwp(*again.model), formatted);
}

}  // namespace
}  // namespace swept::test
