// SVG for any name: ids valid, escaped and unique; the document well-formed
// XML in valid UTF-8 whatever bytes the names hold.
#include <cstdio>
#include <cstring>
#include <set>

#include <gtest/gtest.h>

#include "swept/io/svg.h"
#include "test_support.h"

namespace swept::test {
namespace {

SvgCurve lineNamed(const std::string& name, std::size_t number = 0) {
    SvgCurve c;
    c.name = name;
    c.number = number;
    c.chain.breaks = {0.0, 1.0};
    c.chain.pieces = {BezierPiece{{{0, 0, 0}, {1, 1, 0}}, {}}};
    c.controlPolygon = {{0, 0, 0}, {1, 1, 0}};
    return c;
}

/// Length of the well-formed UTF-8 sequence at s[i] holding an XML Char, or 0.
std::size_t xmlChar(const std::string& s, std::size_t i) {
    const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char c = b(i);
    if (c < 0x80) return (c >= 0x20 || c == '\t' || c == '\n' || c == '\r') ? 1 : 0;
    std::size_t n = c >= 0xF0 && c <= 0xF4 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 ? 2 : 0;
    if (n == 0 || i + n > s.size()) return 0;
    std::uint32_t code = c & (n == 2 ? 0x1F : n == 3 ? 0x0F : 0x07);
    for (std::size_t k = 1; k < n; ++k) {
        if ((b(i + k) & 0xC0) != 0x80) return 0;
        code = (code << 6) | (b(i + k) & 0x3F);
    }
    const std::uint32_t min = n == 2 ? 0x80 : n == 3 ? 0x800 : 0x10000;
    if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF) || code == 0xFFFE || code == 0xFFFF)
        return 0;
    return n;
}

bool isNameStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':'; }
bool isNameChar(char c) {
    return isNameStart(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.';
}

/// A strict check of the XML that writeSvg produces (declaration, elements
/// with quoted attributes, no text but whitespace): every character an XML
/// Char in UTF-8, names well-formed, attributes unique and free of '<' and
/// of '&' outside the five entities, tags balanced. "" when well-formed.
std::string wellFormedness(const std::string& doc) {
    for (std::size_t i = 0; i < doc.size();) {
        const std::size_t n = xmlChar(doc, i);
        if (n == 0) return "not an XML character at byte " + std::to_string(i);
        i += n;
    }
    std::vector<std::string> open;
    std::size_t i = 0;
    if (doc.rfind("<?xml ", 0) == 0) i = doc.find("?>") + 2;
    bool root = false;
    while (i < doc.size()) {
        if (doc[i] != '<') {
            if (!std::isspace(static_cast<unsigned char>(doc[i]))) return "text outside tags at " + std::to_string(i);
            ++i;
            continue;
        }
        ++i;
        const bool closing = i < doc.size() && doc[i] == '/';
        if (closing) ++i;
        const std::size_t nameStart = i;
        if (i >= doc.size() || !isNameStart(doc[i])) return "bad element name at " + std::to_string(i);
        while (i < doc.size() && isNameChar(doc[i])) ++i;
        const std::string name = doc.substr(nameStart, i - nameStart);
        if (closing) {
            if (open.empty() || open.back() != name || doc[i] != '>') return "unbalanced </" + name + ">";
            open.pop_back();
            ++i;
            continue;
        }
        if (open.empty() && root) return "a second root element";
        root = true;
        std::set<std::string> attributes;
        for (;;) {
            while (i < doc.size() && std::isspace(static_cast<unsigned char>(doc[i]))) ++i;
            if (i >= doc.size()) return "unterminated tag";
            if (doc[i] == '>') {
                open.push_back(name);
                ++i;
                break;
            }
            if (doc.compare(i, 2, "/>") == 0) {
                i += 2;
                break;
            }
            const std::size_t a = i;
            if (!isNameStart(doc[i])) return "bad attribute name at " + std::to_string(i);
            while (i < doc.size() && isNameChar(doc[i])) ++i;
            if (!attributes.insert(doc.substr(a, i - a)).second) return "repeated attribute";
            if (doc.compare(i, 2, "=\"") != 0) return "unquoted attribute at " + std::to_string(i);
            i += 2;
            const std::size_t end = doc.find('"', i);
            if (end == std::string::npos) return "unterminated attribute";
            const std::string value = doc.substr(i, end - i);
            if (value.find('<') != std::string::npos) return "'<' in an attribute";
            for (std::size_t k = value.find('&'); k != std::string::npos; k = value.find('&', k + 1)) {
                bool entity = false;
                for (const char* e : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"})
                    entity = entity || value.compare(k, std::strlen(e), e) == 0;
                if (!entity) return "a bare '&' in an attribute";
            }
            i = end + 1;
        }
    }
    return open.empty() && root ? "" : "unclosed elements";
}

std::string attributeValues(const std::string& doc, const std::string& name) {
    std::string all;
    const std::string key = " " + name + "=\"";
    for (std::size_t k = doc.find(key); k != std::string::npos; k = doc.find(key, k + 1)) {
        const std::size_t start = k + key.size();
        all += doc.substr(start, doc.find('"', start) - start) + "\n";
    }
    return all;
}

TEST(SvgNames, IdsAreValidAndUniqueAndAnUnnamedCurveDiffersFromOneNamedLikeIt) {
    const std::vector<SvgCurve> curves = {lineNamed("", 1), lineNamed("curve-1"), lineNamed("a b"), lineNamed("a_20b"),
                                          lineNamed("1st"), lineNamed(""),        lineNamed("x"),   lineNamed("x")};
    const std::vector<std::string> ids = svgIds(curves);
    ASSERT_EQ(ids.size(), curves.size());
    EXPECT_EQ(ids[1], "curve-1");
    EXPECT_NE(ids[0], ids[1]);
    EXPECT_EQ(ids[4], "_31st");
    EXPECT_EQ(std::set<std::string>(ids.begin(), ids.end()).size(), ids.size());
    for (const std::string& id : ids) {
        ASSERT_FALSE(id.empty());
        EXPECT_TRUE(isNameStart(id[0]) && id[0] != ':') << id;
        for (char c : id) EXPECT_TRUE(isNameChar(c) && c != ':') << id;
    }
}

TEST(SvgNames, AnyBytesInNamesGiveWellFormedXml) {
    std::vector<SvgCurve> curves;
    const std::vector<std::string> names = {std::string("nul\0here", 8),
                                            "\xff\xfe",
                                            "\xc3",
                                            "ctl\x01\x1b\x7f",
                                            "amp&lt<>\"'",
                                            "\xef\xbf\xbe",
                                            "\xed\xa0\x80",
                                            "caf\xc3\xa9",
                                            "]]>",
                                            "--"};
    for (const std::string& n : names) curves.push_back(lineNamed(n));
    SvgOptions options;
    options.controls = true;
    const std::string doc = writeSvg(curves, options);
    EXPECT_EQ(wellFormedness(doc), "") << doc;
    // Every name is still there, readable, in data-name.
    EXPECT_NE(attributeValues(doc, "data-name").find("nul\\x00here"), std::string::npos) << doc;
    // A real XML parser agrees, where python3 is there to ask.
    if (std::system("python3 -c 'import xml.etree.ElementTree' >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "python3 with xml.etree not found: checked by the strict check above only";
    const std::string dir = makeTempDir();
    const std::string path = writeFile(dir, "names.svg", doc);
    const std::string command = "python3 -c 'import sys, xml.etree.ElementTree as E; E.parse(sys.argv[1])' " + path;
    EXPECT_EQ(std::system(command.c_str()), 0) << doc;
}

TEST(SvgNames, TheStrictCheckCatchesWhatItMust) {
    EXPECT_NE(wellFormedness("<a id=\"\xff\"/>"), "");
    EXPECT_NE(wellFormedness("<a id=\"x&y\"/>"), "");
    EXPECT_NE(wellFormedness("<a id=\"x\" id=\"y\"/>"), "");
    EXPECT_NE(wellFormedness("<a><b></a></b>"), "");
    EXPECT_NE(wellFormedness(std::string("<a id=\"\x01\"/>")), "");
    EXPECT_EQ(wellFormedness("<?xml version=\"1.0\"?>\n<a x=\"&amp;\">\n <b/>\n</a>\n"), "");
}

}  // namespace
}  // namespace swept::test
