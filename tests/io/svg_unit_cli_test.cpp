// swept svg --unit and --scale: a drawing with a physical size.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "test_support.h"

namespace swept::test {
namespace {

/// The value of attribute `name` of the <svg> element.
std::string svgAttribute(const std::string& doc, const std::string& name) {
    const std::size_t svg = doc.find("<svg ");
    const std::string key = " " + name + "=\"";
    const std::size_t at = doc.find(key, svg);
    if (svg == std::string::npos || at == std::string::npos) return {};
    const std::size_t from = at + key.size();
    return doc.substr(from, doc.find('"', from) - from);
}

// A profile 2 wide and 3 tall: the view box 3.3 by 3.3 with its margin.
const char* const kModel = "bez2 p 8 4 [0 0] [2 0] [2 3] [0 3]\n";

TEST(SvgUnitCli, WidthAndHeightInTheUnitTheViewBoxInModelUnits) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "p.swp", kModel);
    const RunResult plain = runSwept({"svg", model, "-o", "-"});
    ASSERT_EQ(plain.status, 0) << plain.err;
    EXPECT_EQ(svgAttribute(plain.out, "width"), "800px");
    EXPECT_EQ(svgAttribute(plain.out, "viewBox"), "-0.15 -3.15 2.3 3.3");
    const RunResult mm = runSwept({"svg", model, "-o", "-", "--unit", "mm"});
    ASSERT_EQ(mm.status, 0) << mm.err;
    EXPECT_EQ(svgAttribute(mm.out, "width"), "2.3mm");
    EXPECT_EQ(svgAttribute(mm.out, "height"), "3.3mm");
    EXPECT_EQ(svgAttribute(mm.out, "viewBox"), "-0.15 -3.15 2.3 3.3");
    const RunResult scaled = runSwept({"svg", model, "-o", "-", "--unit", "cm", "--scale", "10"});
    ASSERT_EQ(scaled.status, 0) << scaled.err;
    EXPECT_EQ(svgAttribute(scaled.out, "width"), "23cm");
    EXPECT_EQ(svgAttribute(scaled.out, "height"), "33cm");
    const RunResult inches = runSwept({"svg", model, "-o", "-", "--unit", "in", "--scale", "0.5"});
    ASSERT_EQ(inches.status, 0) << inches.err;
    EXPECT_EQ(svgAttribute(inches.out, "width"), "1.15in");
}

TEST(SvgUnitCli, BadUnitsAndScalesAreUsageErrors) {
    const std::string dir = makeTempDir();
    const std::string model = writeFile(dir, "p.swp", kModel);
    const RunResult furlong = runSwept({"svg", model, "-o", dir + "/a.svg", "--unit", "furlong"});
    EXPECT_EQ(furlong.status, 2) << furlong.err;
    for (const char* scale : {"0", "-1", "x", "1e40"}) {
        const RunResult r = runSwept({"svg", model, "-o", dir + "/a.svg", "--unit", "mm", "--scale", scale});
        EXPECT_EQ(r.status, 2) << scale << ": " << r.err;
        EXPECT_NE(r.err.find("--scale: expected a positive decimal number"), std::string::npos) << r.err;
    }
    const RunResult alone = runSwept({"svg", model, "-o", dir + "/a.svg", "--scale", "2"});
    EXPECT_EQ(alone.status, 2) << alone.err;
    EXPECT_NE(alone.err.find("--scale needs --unit"), std::string::npos) << alone.err;
    EXPECT_FALSE(fileExists(dir + "/a.svg"));
}

}  // namespace
}  // namespace swept::test
