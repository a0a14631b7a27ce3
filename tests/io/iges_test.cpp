// The IGES writer's text: 80-column records with their section letters and
// sequence numbers, the pointers between the Directory Entry and the
// Parameter Data, Hollerith strings, reals, and the parameters of a tiny
// curve (entity 126) and surface (entity 128) written out by hand from
// IGES 5.3 §4.23 and §4.24.
// GCC 12 warns, wrongly, that std::regex's std::function members may be
// used uninitialized when it is built with the sanitizers (-O2 and -Werror
// make that a failed build): the warning is off for this file alone.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "swept/io/iges.h"
#include "test_support.h"

namespace swept::test {
namespace {

TEST(IgesReal, AlwaysHasADecimalPointAndADoubleExponent) {
    EXPECT_EQ(igesReal(1.0), "1.");
    EXPECT_EQ(igesReal(-0.0), "-0.");
    EXPECT_EQ(igesReal(0.1), "0.1");
    EXPECT_EQ(igesReal(1e100), "1.D+100");
    EXPECT_EQ(igesReal(1.5e-7), "1.5D-07");
    const std::regex grammar(R"([+-]?[0-9]+\.[0-9]*(D[+-]?[0-9]+)?)");
    Rng rng(126);
    for (int k = 0; k < 20000; ++k) {
        double v = randomFiniteBits(rng);
        std::string text = igesReal(v);
        ASSERT_TRUE(std::regex_match(text, grammar)) << text;
        for (char& c : text)
            if (c == 'D') c = 'E';
        EXPECT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
    }
}

TEST(Hollerith, CountsTheBytes) {
    EXPECT_EQ(hollerith("MM"), "2HMM");
    EXPECT_EQ(hollerith("a,b;c"), "5Ha,b;c");
    EXPECT_EQ(hollerith("it's"), "4Hit's");
    EXPECT_EQ(hollerith("B\xC3\xA9zier"), "7HB\xC3\xA9zier");  // UTF-8 bytes as they are
    EXPECT_EQ(hollerith("a\nb"), "6Ha\\x0ab");                 // a control character would break a record
    EXPECT_EQ(hollerith("a\\b"), "4Ha\\\\b");
}

std::string igesOf(const std::vector<ExactForm>& objects, const IgesOptions& options = {}) {
    std::ostringstream out;
    EXPECT_TRUE(writeIges(out, objects, options));
    return out.str();
}

std::vector<std::string> recordsOf(const std::string& text) {
    std::vector<std::string> records;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) records.push_back(line);
    return records;
}

/// The file's entities: each DE's type, form, parameter pointer and count,
/// label, and its parameters (columns 1-64 of its PD records, joined).
struct Entity {
    int type = 0, form = 0, first = 0, count = 0;
    std::string label, parameters;
};

/// A record's data without the blanks that pad it.
std::string trimmed(std::string data) {
    while (!data.empty() && data.back() == ' ') data.pop_back();
    return data;
}

std::vector<Entity> entitiesOf(const std::vector<std::string>& records) {
    std::vector<std::string> de;
    std::map<int, std::string> pd;  // PD sequence number -> record
    for (const std::string& r : records) {
        if (r[72] == 'D') de.push_back(r);
        if (r[72] == 'P') pd[std::atoi(r.substr(73).c_str())] = r;
    }
    std::vector<Entity> out;
    for (std::size_t k = 0; k + 1 < de.size(); k += 2) {
        Entity e;
        e.type = std::atoi(de[k].substr(0, 8).c_str());
        e.first = std::atoi(de[k].substr(8, 8).c_str());
        e.count = std::atoi(de[k + 1].substr(24, 8).c_str());
        e.form = std::atoi(de[k + 1].substr(32, 8).c_str());
        e.label = de[k + 1].substr(56, 8);
        EXPECT_EQ(std::atoi(de[k + 1].substr(0, 8).c_str()), e.type);
        for (int r = e.first; r < e.first + e.count; ++r) {
            // Columns 65-72 point back to the entity's first DE record.
            EXPECT_EQ(std::atoi(pd[r].substr(64, 8).c_str()), static_cast<int>(k + 1)) << pd[r];
            e.parameters += trimmed(pd[r].substr(0, 64));
        }
        out.push_back(e);
    }
    return out;
}

TEST(WriteIges, RecordsAreEightyColumnsNumberedWithinTheirSections) {
    ExactForm arc;
    arc.name = std::string(150, 'n');  // a name longer than a record
    arc.curves.push_back(quarterCircleNurbs());
    IgesOptions options;
    options.description = std::string(99, 'd') + "\n";  // a newline would end the record early
    const std::vector<std::string> records = recordsOf(igesOf({arc}, options));
    std::map<char, int> counts;
    const std::string order = "SGDPT";
    std::size_t section = 0;
    for (const std::string& r : records) {
        ASSERT_EQ(r.size(), 80u) << r;
        const char letter = r[72];
        while (section < order.size() && order[section] != letter) ++section;
        ASSERT_LT(section, order.size()) << "section " << letter << " out of order";
        char expected[16];
        std::snprintf(expected, sizeof expected, "%07d", ++counts[letter]);
        EXPECT_EQ(r.substr(73), expected) << r;
    }
    EXPECT_EQ(counts['S'], 2);  // 99 characters and \x0a: 72 + 31
    EXPECT_EQ(records[1].substr(0, 31), std::string(27, 'd') + "\\x0a");
    EXPECT_EQ(counts['T'], 1);
    char terminate[40];
    std::snprintf(terminate, sizeof terminate, "S%7dG%7dD%7dP%7d", counts['S'], counts['G'], counts['D'], counts['P']);
    EXPECT_EQ(records.back().substr(0, 32), terminate);
    // The long name's property spans records and keeps every byte.
    const std::vector<Entity> entities = entitiesOf(records);
    ASSERT_EQ(entities.size(), 2u);
    EXPECT_EQ(entities[1].parameters, "406,1,150H" + std::string(150, 'n') + ";");
}

TEST(WriteIges, TheGlobalSectionSaysTheUnitAndTheDates) {
    IgesOptions options;
    options.fileName = "vase.igs";
    options.timeStamp = "20261224.030000";
    options.unit = LengthUnit::Inch;
    std::string global;
    for (const std::string& r : recordsOf(igesOf({}, options)))
        if (r[72] == 'G') global += trimmed(r.substr(0, 72));
    EXPECT_EQ(global.rfind("1H,,1H;,8Hvase.igs,8Hvase.igs,11Hswept ", 0), 0u) << global;
    EXPECT_NE(global.find(",32,38,6,308,15,8Hvase.igs,1.,1,2HIN,1,0.01,15H20261224.030000,1.D-07,0.,,,11,0,"
                          "15H20261224.030000;"),
              std::string::npos)
        << global;
    options.unit = LengthUnit::Millimetre;
    global.clear();
    for (const std::string& r : recordsOf(igesOf({}, options)))
        if (r[72] == 'G') global += trimmed(r.substr(0, 72));
    EXPECT_NE(global.find(",1.,2,2HMM,"), std::string::npos) << global;
    for (const auto& [unit, flag] :
         {std::pair{LengthUnit::Micron, ",1.,9,2HUM,"}, std::pair{LengthUnit::Foot, ",1.,4,2HFT,"},
          std::pair{LengthUnit::Centimetre, ",1.,10,2HCM,"}, std::pair{LengthUnit::Metre, ",1.,6,1HM,"}}) {
        options.unit = unit;
        global.clear();
        for (const std::string& r : recordsOf(igesOf({}, options)))
            if (r[72] == 'G') global += trimmed(r.substr(0, 72));
        EXPECT_NE(global.find(flag), std::string::npos) << global;
    }
}

TEST(WriteIges, ACurveIsEntity126WithItsFlagsAndANameProperty) {
    ExactForm arc;
    arc.name = "quarter arc";
    arc.curves.push_back(quarterCircleNurbs());
    const std::vector<Entity> entities = entitiesOf(recordsOf(igesOf({arc})));
    ASSERT_EQ(entities.size(), 2u);
    EXPECT_EQ(entities[0].type, 126);
    EXPECT_EQ(entities[0].form, 0);
    EXPECT_EQ(entities[0].label, "quarter_");
    // K = 2, M = 2; planar, open, rational, non-periodic; knots, weights,
    // points, the range, the plane's normal; then no associativity and one
    // property, the 406 at DE 3.
    EXPECT_EQ(entities[0].parameters,
              "126,2,2,1,0,0,0,0.,0.,0.,1.,1.,1.,1.,0.7071067811865476,1.,1.,0.,0.,1.,1.,0.,0.,1.,0.,0.,1.,0.,0.,1.,"
              "0,1,3;");
    EXPECT_EQ(entities[1].type, 406);
    EXPECT_EQ(entities[1].form, 15);
    EXPECT_EQ(entities[1].parameters, "406,1,11Hquarter arc;");
}

TEST(WriteIges, ASurfaceIsEntity128WithUFastest) {
    ExactForm sheet;
    sheet.surfaces.push_back(flatSheet());
    const std::vector<Entity> entities = entitiesOf(recordsOf(igesOf({sheet})));
    ASSERT_EQ(entities.size(), 1u);  // unnamed: no property
    EXPECT_EQ(entities[0].type, 128);
    // K1 = 1, K2 = 2, M1 = 1, M2 = 2; open both ways, polynomial,
    // non-periodic; S and T knots; weights and points with i (u) fastest:
    // (0,0) (1,0) (0,1) (1,1) (0,2) (1,2); the ranges.
    EXPECT_EQ(entities[0].parameters,
              "128,1,2,1,2,0,0,1,0,0,0.,0.,1.,1.,0.,0.,0.,1.,1.,1.,1.,1.,1.,1.,1.,1.,"
              "0.,0.,0.,1.,0.,0.,0.,1.,0.,1.,1.,0.,0.,2.,0.,1.,2.,0.,0.,1.,0.,1.;");
}

TEST(WriteIges, ClosedCurvesAndSurfacesSaySo) {
    ExactForm loop;
    Nurbs c;
    c.degree = 1;
    c.knots = {0, 0, 1, 2, 3, 4, 4};
    c.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 0}};
    c.weights = {1, 1, 1, 1, 1};
    loop.curves.push_back(c);
    const std::vector<Entity> entities = entitiesOf(recordsOf(igesOf({loop})));
    ASSERT_EQ(entities.size(), 1u);
    // Planar (normal +z, the last three numbers before the pointers), closed, polynomial.
    EXPECT_EQ(entities[0].parameters.rfind("126,4,1,1,1,1,0,", 0), 0u) << entities[0].parameters;
    EXPECT_NE(entities[0].parameters.find(",0.,4.,0.,0.,1.;"), std::string::npos) << entities[0].parameters;
    loop.curves[0].points[2].z = 1.0;  // (1, 1, 1): no longer in one plane
    EXPECT_EQ(entitiesOf(recordsOf(igesOf({loop})))[0].parameters.rfind("126,4,1,0,1,1,0,", 0), 0u);
}

}  // namespace
}  // namespace swept::test
