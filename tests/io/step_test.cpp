// The STEP writer's text: Part 21 reals and strings, the file's structure,
// and the entities of a tiny curve and surface written out by hand from
// ISO 10303-42 (b_spline_curve_with_knots and its rational complex form).
// GCC 12 warns, wrongly, that std::regex's std::function members may be
// used uninitialized when it is built with the sanitizers (-O2 and -Werror
// make that a failed build): the warning is off for this file alone.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <regex>
#include <sstream>
#include <string>

#include "swept/io/step.h"
#include "test_support.h"

namespace swept::test {
namespace {

TEST(Part21Real, AlwaysHasADecimalPoint) {
    EXPECT_EQ(part21Real(1.0), "1.");
    EXPECT_EQ(part21Real(0.0), "0.");
    EXPECT_EQ(part21Real(-0.0), "-0.");
    EXPECT_EQ(part21Real(-3.0), "-3.");
    EXPECT_EQ(part21Real(0.1), "0.1");
    EXPECT_EQ(part21Real(0.7071067811865476), "0.7071067811865476");
    EXPECT_EQ(part21Real(1e100), "1.E+100");
    EXPECT_EQ(part21Real(1.5e-7), "1.5E-07");
    EXPECT_EQ(part21Real(5e-324), "5.E-324");
    EXPECT_EQ(part21Real(-1.7976931348623157e308), "-1.7976931348623157E+308");
}

TEST(Part21Real, ReadsBackExactlyInTheGrammarOfPart21) {
    // REAL = [sign] digit {digit} "." {digit} ["E" [sign] digit {digit}].
    const std::regex grammar(R"([+-]?[0-9]+\.[0-9]*(E[+-]?[0-9]+)?)");
    Rng rng(21);
    for (int k = 0; k < 20000; ++k) {
        double v = randomFiniteBits(rng);
        if (k % 2 == 0) v = rng.uniform(-1e3, 1e3);
        const std::string text = part21Real(v);
        ASSERT_TRUE(std::regex_match(text, grammar)) << text;
        EXPECT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
    }
}

TEST(Part21String, DoublesApostrophesAndBackslashes) {
    EXPECT_EQ(part21String(""), "''");
    EXPECT_EQ(part21String("bottle"), "'bottle'");
    EXPECT_EQ(part21String("it's"), "'it''s'");
    EXPECT_EQ(part21String("''"), "''''''");
    EXPECT_EQ(part21String("a\\b"), "'a\\\\b'");
    EXPECT_EQ(part21String("a,b;c (d) #1 $ *"), "'a,b;c (d) #1 $ *'");
}

TEST(Part21String, WritesOtherCharactersAsX2OrX4Runs) {
    EXPECT_EQ(part21String("\xC3\xA9"), "'\\X2\\00E9\\X0\\'");                  // é
    EXPECT_EQ(part21String("B\xC3\xA9zier"), "'B\\X2\\00E9\\X0\\zier'");        // Bézier
    EXPECT_EQ(part21String("\xC3\xA9\xE2\x88\x82"), "'\\X2\\00E92202\\X0\\'");  // é∂, one run
    EXPECT_EQ(part21String("\xF0\x9F\x98\x80!"), "'\\X4\\0001F600\\X0\\!'");    // U+1F600
    EXPECT_EQ(part21String("\xE2\x88\x82\xF0\x9F\x98\x80"), "'\\X2\\2202\\X0\\\\X4\\0001F600\\X0\\'");
    EXPECT_EQ(part21String("a\nb\tc"), "'a\\X2\\000A\\X0\\b\\X2\\0009\\X0\\c'");  // controls
    EXPECT_EQ(part21String("\x7F"), "'\\X2\\007F\\X0\\'");
    EXPECT_EQ(part21String("\xFF"
                           "a"),
              "'\\X2\\00FF\\X0\\a'");  // not UTF-8: the Latin-1 character
}

std::string stepOf(const std::vector<ExactForm>& objects, const StepOptions& options = {}) {
    std::ostringstream out;
    EXPECT_TRUE(writeStep(out, objects, options));
    return out.str();
}

/// The data section with its line breaks taken out (they fall between tokens).
std::string joined(const std::string& text) {
    std::string out;
    for (const char c : text)
        if (c != '\n') out += c;
    return out;
}

TEST(WriteStep, HeaderNamesTheSchemaAndCarriesTheDescription) {
    StepOptions options;
    options.description = "Sweeps approximated within 0.01 mm; it's exact elsewhere";
    options.fileName = "vase.stp";
    options.timeStamp = "2026-12-24T03:00:00";
    const std::string text = stepOf({}, options);
    EXPECT_EQ(text.rfind("ISO-10303-21;\nHEADER;\n", 0), 0u);
    EXPECT_NE(text.find("FILE_DESCRIPTION(('Sweeps approximated within 0.01 mm; it''s exact elsewhere'),'2;1');"),
              std::string::npos);
    EXPECT_NE(text.find("FILE_NAME('vase.stp','2026-12-24T03:00:00',"), std::string::npos);
    EXPECT_NE(text.find("FILE_SCHEMA(('AP242_MANAGED_MODEL_BASED_3D_ENGINEERING_MIM_LF { 1 0 10303 442 1 1 4 }'));"),
              std::string::npos);
    EXPECT_NE(text.find("ENDSEC;\nDATA;\n"), std::string::npos);
    const std::string end = "ENDSEC;\nEND-ISO-10303-21;\n";
    EXPECT_EQ(text.compare(text.size() - end.size(), end.size(), end), 0);
}

TEST(WriteStep, ALongDescriptionIsAListOfStringsOf256Characters) {
    StepOptions options;
    options.description = std::string(300, 'a') + "\xC3\xA9";  // 301 characters
    const std::string text = stepOf({}, options);
    EXPECT_NE(text.find("FILE_DESCRIPTION(('" + std::string(256, 'a') + "','" + std::string(44, 'a') +
                        "\\X2\\00E9\\X0\\'),'2;1');"),
              std::string::npos)
        << text.substr(0, 800);
}

TEST(WriteStep, ARationalCurveIsTheComplexEntityWithItsName) {
    ExactForm arc;
    arc.name = "arc";
    arc.curves.push_back(quarterCircleNurbs());
    const std::string text = joined(stepOf({arc}));
    // The three points, then the curve (the partial entities in
    // alphabetical order), then its set.
    const std::regex entity(
        R"(#(\d+)=CARTESIAN_POINT\('',\(1\.,0\.,0\.\)\);#(\d+)=CARTESIAN_POINT\('',\(1\.,1\.,0\.\)\);)"
        R"(#(\d+)=CARTESIAN_POINT\('',\(0\.,1\.,0\.\)\);)"
        R"(#(\d+)=\(BOUNDED_CURVE\(\) B_SPLINE_CURVE\(2,\(#\1,#\2,#\3\),\.UNSPECIFIED\.,\.F\.,\.U\.\) )"
        R"(B_SPLINE_CURVE_WITH_KNOTS\(\(3,3\),\(0\.,1\.\),\.UNSPECIFIED\.\) CURVE\(\) )"
        R"(GEOMETRIC_REPRESENTATION_ITEM\(\) RATIONAL_B_SPLINE_CURVE\(\(1\.,0\.7071067811865476,1\.\)\) )"
        R"(REPRESENTATION_ITEM\('arc'\)\);#\d+=GEOMETRIC_CURVE_SET\('arc',\(#\4\)\);)");
    EXPECT_TRUE(std::regex_search(text, entity)) << text;
    // Only curves: a wireframe representation.
    EXPECT_NE(text.find("=GEOMETRICALLY_BOUNDED_WIREFRAME_SHAPE_REPRESENTATION('',("), std::string::npos);
}

TEST(WriteStep, APolynomialCurveIsOneEntityWithDistinctKnotsAndMultiplicities) {
    ExactForm line;
    line.name = "polyline";
    Nurbs c;
    c.degree = 1;
    c.knots = {0, 0, 0.5, 1, 1};  // three points, two spans
    c.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
    c.weights = {2, 2, 2};  // equal weights: polynomial
    line.curves.push_back(c);
    const std::string text = joined(stepOf({line}));
    EXPECT_TRUE(std::regex_search(text, std::regex(R"(=B_SPLINE_CURVE_WITH_KNOTS\('polyline',1,\(#\d+,#\d+,#\d+\),)"
                                                   R"(\.UNSPECIFIED\.,\.F\.,\.U\.,\(2,1,2\),\(0\.,0\.5,1\.\),)"
                                                   R"(\.UNSPECIFIED\.\);)")))
        << text;
    EXPECT_EQ(text.find("RATIONAL"), std::string::npos);
}

TEST(WriteStep, AClosedCurveSaysSo) {
    ExactForm loop;
    Nurbs c;
    c.degree = 1;
    c.knots = {0, 0, 1, 2, 3, 3};
    c.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}};
    c.weights = {1, 1, 1, 1};
    loop.curves.push_back(c);
    EXPECT_NE(joined(stepOf({loop})).find(",.UNSPECIFIED.,.T.,.U.,(2,1,1,2),(0.,1.,2.,3.),"), std::string::npos);
}

TEST(WriteStep, SurfacesListTheirNetUMajorAndRationalOnesAreComplex) {
    ExactForm sheet;
    sheet.name = "sheet";
    sheet.surfaces.push_back(flatSheet());
    const std::string polynomial = joined(stepOf({sheet}));
    // Row i holds P_i0, P_i1, P_i2: the points #a..#f in order, 3 per row.
    EXPECT_TRUE(std::regex_search(
        polynomial, std::regex(R"(#(\d+)=CARTESIAN_POINT\('',\(0\.,0\.,0\.\)\);.*)"
                               R"(=B_SPLINE_SURFACE_WITH_KNOTS\('sheet',1,2,\(\(#\d+,#\d+,#\d+\),\(#\d+,#\d+,#\d+\)\),)"
                               R"(\.UNSPECIFIED\.,\.F\.,\.F\.,\.U\.,\(2,2\),\(3,3\),\(0\.,1\.\),\(0\.,1\.\),)"
                               R"(\.UNSPECIFIED\.\);#\d+=GEOMETRIC_SET\('sheet',)")))
        << polynomial;
    EXPECT_NE(polynomial.find("=GEOMETRICALLY_BOUNDED_SURFACE_SHAPE_REPRESENTATION('',("), std::string::npos);
    sheet.surfaces[0].weights = {1, 2, 1, 1, 0.5, 1};
    const std::string rational = joined(stepOf({sheet}));
    EXPECT_NE(
        rational.find(",.UNSPECIFIED.) GEOMETRIC_REPRESENTATION_ITEM() "
                      "RATIONAL_B_SPLINE_SURFACE(((1.,2.,1.),(1.,0.5,1.))) REPRESENTATION_ITEM('sheet') SURFACE());"),
        std::string::npos)
        << rational;
    EXPECT_NE(rational.find("=(BOUNDED_SURFACE() B_SPLINE_SURFACE(1,2,(("), std::string::npos);
}

TEST(WriteStep, InstancesAreNumberedInOrderAndObjectsWithoutAFormAreSkipped) {
    ExactForm arc, sweep;
    arc.name = "arc";
    arc.curves.push_back(quarterCircleNurbs());
    sweep.name = "tube";
    sweep.none = "a sweep has no exact form";
    const std::string text = stepOf({sweep, arc});
    EXPECT_EQ(text.find("'tube'"), std::string::npos);
    std::istringstream lines(text.substr(text.find("DATA;\n") + 6));
    std::string line;
    int expected = 1;
    while (std::getline(lines, line) && line != "ENDSEC;") {
        std::smatch number;
        if (std::regex_search(line, number, std::regex(R"(^#(\d+)=)"))) {
            EXPECT_EQ(number[1], std::to_string(expected++)) << line;
        }
    }
    EXPECT_GT(expected, 20);
}

TEST(WriteStep, TheUnitIsTheContextsLengthUnit) {
    StepOptions options;
    EXPECT_NE(stepOf({}, options).find("(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.MILLI.,.METRE.))"), std::string::npos);
    options.unit = LengthUnit::Metre;
    EXPECT_NE(stepOf({}, options).find("(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT($,.METRE.))"), std::string::npos);
    options.unit = LengthUnit::Inch;
    options.uncertainty = 1e-6;
    const std::string inch = joined(stepOf({}, options));
    EXPECT_TRUE(std::regex_search(inch, std::regex(R"(#(\d+)=\(CONVERSION_BASED_UNIT\('INCH',#\d+\) LENGTH_UNIT\(\) )"
                                                   R"(NAMED_UNIT\(#\d+\)\);.*LENGTH_MEASURE\(1\.E-06\),#\1,)")))
        << inch;
    EXPECT_NE(inch.find("LENGTH_MEASURE_WITH_UNIT(LENGTH_MEASURE(25.4),"), std::string::npos);
    options.unit = LengthUnit::Foot;
    const std::string foot = joined(stepOf({}, options));
    EXPECT_NE(foot.find("(CONVERSION_BASED_UNIT('FOOT',"), std::string::npos);
    EXPECT_NE(foot.find("LENGTH_MEASURE_WITH_UNIT(LENGTH_MEASURE(304.8),"), std::string::npos);
    options.unit = LengthUnit::Micron;
    EXPECT_NE(stepOf({}, options).find("(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.MICRO.,.METRE.))"), std::string::npos);
}

}  // namespace
}  // namespace swept::test
