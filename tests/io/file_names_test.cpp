// Object names as file names: escaped one to one, within 255 bytes.
#include <set>

#include <gtest/gtest.h>

#include "swept/io/file_names.h"
#include "swept/io/printable.h"
#include "test_support.h"

namespace swept::test {
namespace {

TEST(FileNames, EscapingIsOneToOneAndSafe) {
    const std::vector<std::string> names = {
        "..",   "__",  "a/b", "a_b", "a%2Fb", "a%2fb", ".", "-", "-x", "x-", "A", "a", std::string("\0", 1),
        "\xff", "a b", "%",   "%25", "ok.1"};
    std::set<std::string> seen;
    for (const std::string& n : names) {
        const std::string f = escapeFileName(n);
        EXPECT_TRUE(seen.insert(f).second) << n << " -> " << f;
        EXPECT_EQ(f.find('/'), std::string::npos);
        EXPECT_NE(f[0], '.');
        EXPECT_NE(f[0], '-');
        for (char c : f)
            EXPECT_TRUE(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-' || c == '%')
                << f;
    }
    EXPECT_EQ(escapeFileName(".."), "%2E.");
    EXPECT_EQ(escapeFileName("a/b"), "a%2Fb");
    EXPECT_EQ(escapeFileName("a%2Fb"), "a%252Fb");
    EXPECT_EQ(escapeFileName("vase_profile-2.1"), "vase_profile-2.1");
}

TEST(FileNames, LongNamesAreShortenedWithAHashAndStayDistinct) {
    const std::string n250(250, 'n');
    EXPECT_EQ(fileNameFor(n250, "", ".obj"), n250 + ".obj");
    const std::string a = std::string(400, 'q') + "a", b = std::string(400, 'q') + "b";
    const std::string fa = fileNameFor(a, "p_", ".obj"), fb = fileNameFor(b, "p_", ".obj");
    EXPECT_EQ(fa.size(), kMaxFileNameBytes);
    EXPECT_NE(fa, fb);
    EXPECT_EQ(fa.substr(0, 2), "p_");
    EXPECT_EQ(fa.substr(fa.size() - 4), ".obj");
    EXPECT_NE(fa.find('~'), std::string::npos);
    // The cut never splits a %XX escape.
    const std::string slashes(200, '/');
    const std::string fs = fileNameFor(slashes, "", ".obj");
    EXPECT_LE(fs.size(), kMaxFileNameBytes);
    const std::size_t tilde = fs.find('~');
    ASSERT_NE(tilde, std::string::npos);
    EXPECT_EQ(tilde % 3, 0u) << fs;
    EXPECT_TRUE(fileNameFor("x", std::string(250, 'p'), ".obj").empty() ||
                fileNameFor("x", std::string(250, 'p'), ".obj").size() <= kMaxFileNameBytes);
    EXPECT_TRUE(fileNameFor(a, std::string(245, 'p'), ".obj").empty());
}

TEST(Printable, ControlCharactersNulAndBadUtf8AreEscaped) {
    EXPECT_EQ(printableText("plain name"), "plain name");
    EXPECT_EQ(printableText(std::string("a\0b", 3)), "a\\x00b");
    EXPECT_EQ(printableText("a\nb\x1b[2J\x7f"), "a\\x0ab\\x1b[2J\\x7f");
    EXPECT_EQ(printableText("back\\slash"), "back\\\\slash");
    EXPECT_EQ(printableText("caf\xc3\xa9"), "caf\xc3\xa9");            // well-formed UTF-8 stays
    EXPECT_EQ(printableText("\xff\xc3"), "\\xff\\xc3");                // stray and truncated bytes
    EXPECT_EQ(printableText("\xc0\xaf"), "\\xc0\\xaf");                // overlong '/'
    EXPECT_EQ(printableText("\xed\xa0\x80"), "\\xed\\xa0\\x80");       // a surrogate
    EXPECT_EQ(printableText("\xe2\x80\xae"), "\\xe2\\x80\\xae");       // right-to-left override
    EXPECT_EQ(printableText("\xc2\x85"), "\\xc2\\x85");                // a C1 control
    EXPECT_EQ(printableText("\xf0\x9f\x99\x82"), "\xf0\x9f\x99\x82");  // an emoji stays
}

}  // namespace
}  // namespace swept::test
