// The shortest text of a double: it reads back exactly, and nothing shorter does.
#include "swept/math/number_text.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace swept {
namespace {

double fromBits(std::uint64_t bits) {
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
}

std::uint64_t bitsOf(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof v);
    return bits;
}

/// The number of significant decimal digits in a shortest text.
int significantDigits(const std::string& text) {
    const std::size_t e = text.find('e');
    int digits = 0;
    bool leading = true;
    for (std::size_t i = 0; i < std::min(e, text.size()); ++i) {
        const char c = text[i];
        if (c < '0' || c > '9') continue;
        if (leading && c == '0') continue;
        leading = false;
        ++digits;
    }
    return digits;
}

void expectShortestRoundTrip(double v) {
    const std::string text = shortestText(v);
    SCOPED_TRACE(text);
    // Reads back bit for bit (the sign of zero included), by strtod too.
    EXPECT_EQ(bitsOf(std::strtod(text.c_str(), nullptr)), bitsOf(v));
    // Nothing with one significant digit fewer reads back as v. (A large
    // integer written out in full, "188047065355632448", is the fewer
    // characters but not the fewer digits: to_chars picks the shorter of the
    // fixed and the scientific form.)
    const bool fullInteger = text.find_first_of(".e") == std::string::npos;
    const int digits = significantDigits(text);
    if (digits > 1 && !fullInteger) {
        char shorter[64];
        std::snprintf(shorter, sizeof shorter, "%.*e", digits - 2, v);
        EXPECT_NE(std::strtod(shorter, nullptr), v) << shorter;
    }
    // appendShortest appends the same text.
    std::string appended = "x";
    appendShortest(appended, v);
    EXPECT_EQ(appended, "x" + text);
}

TEST(NumberText, RandomBitPatternsRoundTripAndAreShortest) {
    // Every exponent, subnormals included: uniform over the bit patterns.
    std::mt19937_64 rng(8);
    for (int i = 0; i < 20000; ++i) {
        const double v = fromBits(rng());
        if (std::isnan(v)) continue;
        expectShortestRoundTrip(v);
    }
}

TEST(NumberText, RandomModelCoordinatesRoundTrip) {
    std::mt19937_64 rng(6837);
    std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
    for (int i = 0; i < 20000; ++i) expectShortestRoundTrip(coordinate(rng));
}

TEST(NumberText, ExtremesRoundTrip) {
    for (double v :
         {0.0, -0.0, std::numeric_limits<double>::denorm_min(), -std::numeric_limits<double>::denorm_min(),
          std::numeric_limits<double>::min(), std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
          std::numeric_limits<double>::epsilon(), 1e-300, 1e300, std::nextafter(1.0, 2.0), std::nextafter(1.0, 0.0)})
        expectShortestRoundTrip(v);
}

TEST(NumberText, TheTextsWritersPrint) {
    // What the SWP formatter, the editor's saves, the SVG writer and the CSV
    // commands have always printed: integers without a point, the sign of
    // zero kept, exponents with a sign and at least two digits.
    EXPECT_EQ(shortestText(0.1), "0.1");
    EXPECT_EQ(shortestText(-2.0), "-2");
    EXPECT_EQ(shortestText(3.0), "3");
    EXPECT_EQ(shortestText(0.0), "0");
    EXPECT_EQ(shortestText(-0.0), "-0");
    EXPECT_EQ(shortestText(0.5), "0.5");
    EXPECT_EQ(shortestText(1.0 / 3.0), "0.3333333333333333");
    EXPECT_EQ(shortestText(0.1 + 0.2), "0.30000000000000004");
    EXPECT_EQ(shortestText(1e-5), "1e-05");
    EXPECT_EQ(shortestText(1e-4), "1e-04");
    EXPECT_EQ(shortestText(0.001), "0.001");
    EXPECT_EQ(shortestText(123456.0), "123456");
    EXPECT_EQ(shortestText(1e21), "1e+21");
    EXPECT_EQ(shortestText(1e100), "1e+100");
    EXPECT_EQ(shortestText(std::numeric_limits<double>::denorm_min()), "5e-324");
    EXPECT_EQ(shortestText(std::numeric_limits<double>::max()), "1.7976931348623157e+308");
    EXPECT_EQ(shortestText(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_EQ(shortestText(-std::numeric_limits<double>::infinity()), "-inf");
    EXPECT_EQ(shortestText(std::numeric_limits<double>::quiet_NaN()), "nan");
}

}  // namespace
}  // namespace swept
