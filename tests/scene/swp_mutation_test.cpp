// parseSwp on randomly corrupted sample files (STYLE §9, "fuzz the
// parser"): it never crashes or hangs, every error is located inside the
// text, and what the course's program reads, swept reads the same.
#include <gtest/gtest.h>

// GCC 12 warns, wrongly, that std::regex's std::function members may be
// used uninitialized when it is built with the sanitizers (-O1 and -Werror
// make that a failed build): the warning is off for this file alone.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <regex>

#include "scene/swp_messages.h"  // the parser's own way of showing input
#include "scene/swp_scanner.h"   // nameProblem, the rule for names
#include "swp_test_helpers.h"

namespace swept::test {
namespace {

bool isBlankByte(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

struct Span {
    std::size_t offset, length;
};

/// The whitespace-separated tokens of a text.
std::vector<Span> tokensOf(const std::string& t) {
    std::vector<Span> spans;
    std::size_t i = 0;
    while (i < t.size()) {
        while (i < t.size() && isBlankByte(t[i])) ++i;
        if (i == t.size()) break;
        const std::size_t start = i;
        while (i < t.size() && !isBlankByte(t[i])) ++i;
        spans.push_back({start, i - start});
    }
    return spans;
}

/// Random corruptions of SWP text, reproducible from the seed.
class Mutator {
public:
    explicit Mutator(std::uint64_t seed) : rng_(seed) {}

    Rng& rng() { return rng_; }

    void mutate(std::string& t) {
        const std::vector<Span> tokens = tokensOf(t);
        auto anyToken = [&]() { return tokens[index(tokens.size())]; };
        switch (rng_.integer(0, 13)) {
            case 0:  // delete a byte
                if (!t.empty()) t.erase(index(t.size()), 1);
                break;
            case 1:  // insert a byte
                t.insert(upTo(t.size()), 1, randomByte());
                break;
            case 2:  // replace a byte
                if (!t.empty()) t[index(t.size())] = randomByte();
                break;
            case 3:  // delete a token
                if (!tokens.empty()) {
                    const Span s = anyToken();
                    t.erase(s.offset, s.length);
                }
                break;
            case 4: {  // insert a token before or after one
                std::size_t at = 0;
                if (!tokens.empty()) {
                    const Span s = anyToken();
                    at = rng_.integer(0, 1) ? s.offset : s.offset + s.length;
                }
                t.insert(at, " " + pick(kTokens) + " ");
                break;
            }
            case 5:  // replace a token, by a stock one or one of the file
                if (!tokens.empty()) {
                    const Span s = anyToken(), other = anyToken();
                    const std::string by = rng_.integer(0, 1) ? pick(kTokens) : t.substr(other.offset, other.length);
                    t.replace(s.offset, s.length, by);
                }
                break;
            case 6:  // duplicate a range
                if (!t.empty()) {
                    const std::size_t a = index(t.size());
                    const std::string range = t.substr(a, upTo(std::min<std::size_t>(200, t.size() - a)));
                    t.insert(upTo(t.size()), range);
                }
                break;
            case 7:  // truncate
                t.resize(upTo(t.size()));
                break;
            case 8:  // delete a range
                if (!t.empty()) {
                    const std::size_t a = index(t.size());
                    t.erase(a, upTo(std::min<std::size_t>(60, t.size() - a)));
                }
                break;
            case 9:  // swap two lines
                swapLines(t);
                break;
            case 10:  // a number in a huge or odd form
                oddNumber(t, tokens);
                break;
            case 11: {  // a run of random bytes
                std::string run;
                for (int k = rng_.integer(1, 8); k > 0; --k) run += randomByte();
                t.insert(upTo(t.size()), run);
                break;
            }
            case 12:  // repeat a token
                if (!tokens.empty()) {
                    const Span s = anyToken();
                    t.insert(s.offset, t.substr(s.offset, s.length) + " ");
                }
                break;
            case 13:  // a comment somewhere
                t.insert(upTo(t.size()), rng_.integer(0, 1) ? "#" : " # note\n");
                break;
        }
    }

private:
    // What "insert a token" and "replace a token" draw from.
    static inline const std::vector<std::string> kTokens = {
        // keywords, also in capitals, misspelt or cut
        "bez2", "bez3", "bsp2", "bsp3", "circ", "srev", "gcyl", "BEZ2", "Srev", "GCYL", "cmr2", "bez",
        // names, references and delimiters
        ".", "a", "profile", "sweep", "[", "]", "[0", "0]", "[1 2 3]", "[1,0]", "[]",
        // numbers: out of range, not finite, oddly spelt, at the integer limits, plain
        "1e999", "-1e999", "1e-999", "nan", "inf", "0x10", "99999999999999999999", "-0", "+.5", "1.", ".e1", "1e",
        "4294967296", "2147483648", "0", "-1", "1.5", "4", "7", "3",
        // options, good and bad
        "axis=x", "axis=w", "frames=rmf", "frames=MIT", "frames=bad", "up=0,1,0", "up=0,0,0", "up=1,2", "center=1,2",
        "center=1", "foo=1", "=",
        // comments, odd bytes and line ends
        "#", "# c", "\n#x\n", std::string(1, '\0'), "\xff\xfe", "\r\n"};
    // What "a number in a huge or odd form" puts in place of a number.
    static inline const std::vector<std::string> kNumbers = {
        // beyond a double or a float, both ways
        "1e999", "-1e999", "1e-999", "1e39", "-1e39", "1e-45",
        // not finite
        "nan", "inf", "-inf",
        // oddly spelt
        "0x10", "99999999999999999999", "-0", "+.5", "1.", ".e1", "1e", "1e+", "--1",
        // at the limits of unsigned and int
        "4294967295", "4294967296", "2147483648", "2147483647",
        // not a positive whole number, or one spelt oddly
        "0", "-1", "-5", "1.5", "2.", "1e3", "00012", "+3",
        // at the ends of the doubles
        "1e308", "1.7976931348623157e308", "4.9e-324", "0.1e-310",
        // not one number
        "1,5", "1.2.3", "1e5e5"};

    std::size_t index(std::size_t n) { return static_cast<std::size_t>(rng_.integer(0, static_cast<int>(n) - 1)); }
    std::size_t upTo(std::size_t n) { return static_cast<std::size_t>(rng_.integer(0, static_cast<int>(n))); }
    const std::string& pick(const std::vector<std::string>& pool) { return pool[index(pool.size())]; }

    char randomByte() {
        static const std::string pool = std::string("[](){}<>#,.-+eE0123456789 \t\n\r=xyzab") + std::string(1, '\0');
        switch (rng_.integer(0, 3)) {
            case 0:
                return static_cast<char>(rng_.integer(0, 255));
            case 1:
                return static_cast<char>(rng_.integer(0x80, 0xff));
            default:
                return pool[index(pool.size())];
        }
    }

    void swapLines(std::string& t) {
        const std::vector<std::string_view> views = splitLinesKeepingEnds(t);
        std::vector<std::string> lines(views.begin(), views.end());
        if (lines.size() < 2) return;
        std::swap(lines[index(lines.size())], lines[index(lines.size())]);
        t.clear();
        for (const std::string& l : lines) t += l;
    }

    void oddNumber(std::string& t, const std::vector<Span>& tokens) {
        std::vector<Span> numbers;
        for (const Span& s : tokens) {
            std::size_t b = s.offset;
            const std::size_t e = s.offset + s.length;
            auto numeric = [&](char c) { return (c >= '0' && c <= '9') || c == '-' || c == '.'; };
            while (b < e && !numeric(t[b])) ++b;
            std::size_t q = b;
            while (q < e && (numeric(t[q]) || t[q] == 'e')) ++q;
            if (q > b) numbers.push_back({b, q - b});
        }
        if (numbers.empty()) return;
        const Span s = numbers[index(numbers.size())];
        t.replace(s.offset, s.length, pick(kNumbers));
    }

    Rng rng_;
};

std::vector<std::string> sampleTexts() {
    std::vector<std::string> texts;
    const auto dir = referenceDir();
    if (!dir) return texts;
    for (const std::string& f : swpFilesIn(*dir, {"swp", "swp-derived", "swp-student", "edge"}))
        texts.push_back(readFile(f).value_or(""));
    return texts;
}

/// Why a diagnostic's place is not inside the text, or "" if it is.
std::string misplaced(const Diagnostic& d, const std::vector<std::string_view>& lines) {
    const auto line = static_cast<std::size_t>(std::max(d.loc.line, 0));
    const std::size_t length = line >= 1 && line <= lines.size() ? lines[line - 1].size() : 0;
    if (d.loc.line < 1 || d.loc.column < 1) return "line or column below 1";
    if (line > lines.size() + 1) return "line past the end (" + std::to_string(lines.size()) + " lines)";
    if (static_cast<std::size_t>(d.loc.column) > length + 1)
        return "column past the end of its line (" + std::to_string(length) + " bytes)";
    if (d.message.empty()) return "empty message";
    return "";
}

/// A mutated text for a failure message: its bytes as the parser's messages
/// show them, each '\n' also kept as a line break, cut after `max` bytes.
std::string printable(const std::string& s, std::size_t max = 600) {
    std::string out;
    for (const char c : s.substr(0, max)) out += c == '\n' ? "\\n\n" : swp::printableByte(c);
    return s.size() > max ? out + "..." : out;
}

TEST(SwpMutation, NeverCrashesAndLocatesEveryError) {
    const std::vector<std::string> texts = sampleTexts();
    if (texts.empty()) GTEST_SKIP() << "reference data not found (set SWEPT_REFERENCE_DIR)";
    Mutator mutator(0x5357505f46555a5aULL);  // fixed seed
    constexpr int kCases = 12000;
    std::size_t accepted = 0, rejected = 0, failures = 0;
    for (int c = 0; c < kCases && failures < 5; ++c) {
        std::string text =
            texts[static_cast<std::size_t>(mutator.rng().integer(0, static_cast<int>(texts.size()) - 1))];
        for (int k = mutator.rng().integer(1, 3); k > 0; --k) mutator.mutate(text);

        const ParseResult r = parseSwp(text, "mutated.swp");

        std::string problem;
        if (r.model.has_value() != r.errors.empty()) problem = "model is set but there are errors, or neither";
        if (r.errors.size() > kMaxParseErrors + 1) problem = std::to_string(r.errors.size()) + " errors";
        const auto lines = splitLines(text);
        for (const auto* list : {&r.errors, &r.warnings})
            for (const Diagnostic& d : *list)
                if (problem.empty() && !misplaced(d, lines).empty())
                    problem = misplaced(d, lines) + ": " + formatDiagnostic(d);
        if (!problem.empty()) {
            ++failures;
            ADD_FAILURE() << "case " << c << ": " << problem << "\n" << printable(text) << "\n" << describe(r.errors);
        }
        (r.model ? accepted : rejected)++;
    }
    // The corruptions must produce both kinds of outcome.
    EXPECT_GT(accepted, 500u);
    EXPECT_GT(rejected, 5000u);
}

/// True for texts where a swept extension may be in play: a '#', an '=',
/// or a keyword spelt with capitals.
bool mayUseExtensions(const std::string& text) {
    if (text.find('#') != std::string::npos || text.find('=') != std::string::npos) return true;
    for (const Span& s : tokensOf(text)) {
        const std::string word = text.substr(s.offset, s.length);
        std::string lower = word;
        for (char& ch : lower)
            if (ch >= 'A' && ch <= 'Z') ch = static_cast<char>(ch - 'A' + 'a');
        if (lower != word && (lower == "bez2" || lower == "bez3" || lower == "bsp2" || lower == "bsp3" ||
                              lower == "circ" || lower == "srev" || lower == "gcyl"))
            return true;
    }
    return false;
}

bool startsKeyword(const std::string& text, std::size_t at) {
    std::size_t end = at;
    while (end < text.size() && !isBlankByte(text[end])) ++end;
    const std::string word = text.substr(at, end - at);
    return word == "bez2" || word == "bez3" || word == "bsp2" || word == "bsp3" || word == "circ" || word == "srev" ||
           word == "gcyl";
}

/// Where swept rejects on purpose what the course reads (docs/swp-format.md):
/// STEPS outside 1 .. 2^31-1, STEPS or COUNT not a whole number (the course
/// reads "2.5" as 2 and goes on at ".5"), a closing delimiter that could
/// start a number or is a comma, a delimiter that is the start of the next keyword.
bool documentedStricter(const std::string& text, const CourseResult& course) {
    if (course.cutNumber) return true;
    for (const CourseObject& o : course.objects)
        if (o.type != "gcyl" && (o.steps == 0 || o.steps > 0x7fffffffu)) return true;
    // Numbers outside 0 or 1e-30..1e30, curves finer than 1e-15 of where
    // they stand, and names that are not UTF-8 without control characters
    // ("Numbers swept accepts", "Errors").
    const auto outside = [](double v) { return v != 0.0 && !(std::abs(v) >= 1e-30 && std::abs(v) <= 1e30); };
    // The text too: the course reads "1e-999" as 0, swept says it is out of range.
    static const std::regex kNumber("[0-9]*\\.?[0-9]+[eE][+-]?[0-9]+|[0-9.]{30,}");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), kNumber); it != std::sregex_iterator(); ++it) {
        const std::string lexeme = it->str();
        const double v = std::strtod(lexeme.c_str(), nullptr);
        if (outside(v) || (v == 0.0 && lexeme.find_first_of("123456789") < lexeme.find_first_of("eE"))) return true;
    }
    for (const CourseObject& o : course.objects) {
        if (swp::nameProblem(o.name) || swp::nameProblem(o.profile) || swp::nameProblem(o.sweep)) return true;
        if (outside(o.radius)) return true;
        double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300}, magnitude = 0.0;
        for (const auto& p : o.points)
            for (int k = 0; k < 3; ++k) {
                if (outside(p[static_cast<std::size_t>(k)])) return true;
                lo[k] = std::min(lo[k], p[static_cast<std::size_t>(k)]);
                hi[k] = std::max(hi[k], p[static_cast<std::size_t>(k)]);
                magnitude = std::max(magnitude, std::abs(p[static_cast<std::size_t>(k)]));
            }
        double extent = 0.0;
        for (int k = 0; k < 3 && !o.points.empty(); ++k) extent = std::max(extent, hi[k] - lo[k]);
        if (extent > 0.0 && extent < 1e-15 * magnitude) return true;
    }
    for (std::size_t i = 0; i < course.delimiters.size(); ++i) {
        const char c = course.delimiters[i];
        if (i % 2 == 1 && std::string("0123456789+-.,").find(c) != std::string::npos) return true;
        if (startsKeyword(text, course.delimiterOffsets[i])) return true;
    }
    return false;
}

TEST(SwpMutation, ReadsWhatTheCourseReads) {
    // Differential test against the transcription of the course's parser:
    // what it accepts gives the same objects; what it rejects or silently
    // truncates is an error. Texts that may use an extension are skipped, and
    // so are the divergences the format documents.
    const std::vector<std::string> texts = sampleTexts();
    if (texts.empty()) GTEST_SKIP() << "reference data not found (set SWEPT_REFERENCE_DIR)";
    Mutator mutator(20121001);
    constexpr int kCases = 12000;
    std::size_t compared = 0, agreedAccept = 0, floatRange = 0, stricter = 0;
    std::vector<std::string> disagreements;
    for (int c = 0; c < kCases; ++c) {
        std::string text =
            texts[static_cast<std::size_t>(mutator.rng().integer(0, static_cast<int>(texts.size()) - 1))];
        for (int k = mutator.rng().integer(1, 3); k > 0; --k) mutator.mutate(text);
        if (mayUseExtensions(text)) continue;
        ++compared;
        const CourseResult course = courseParse(text);
        const ParseResult r = parseSwp(text, "mutated.swp");
        std::string problem;
        if (course.outcome == CourseResult::Outcome::Accepted) {
            if (!r.model) {
                if (documentedStricter(text, course)) {
                    ++stricter;
                } else {
                    problem = "the course accepts it, swept reports:\n" + describe(r.errors);
                }
            } else {
                std::string why;
                if (!sameAsCourse(*r.model, course, &why))
                    problem = "both accept it, but the objects differ: " + why;
                else
                    ++agreedAccept;
            }
        } else if (r.model) {
            if (course.floatOverflow) {
                ++floatRange;  // swept reads doubles; the course's float fails (see the report)
            } else {
                problem = std::string("the course ") +
                          (course.outcome == CourseResult::Outcome::Rejected ? "rejects" : "silently stops reading") +
                          " it, swept accepts it";
            }
        }
        if (!problem.empty())
            disagreements.push_back("case " + std::to_string(c) + ": " + problem + "\n" + printable(text));
    }
    EXPECT_GT(compared, 8000u);
    EXPECT_GT(agreedAccept, 500u);
    std::string shown;
    for (std::size_t i = 0; i < std::min<std::size_t>(disagreements.size(), 4); ++i) shown += disagreements[i] + "\n\n";
    EXPECT_TRUE(disagreements.empty()) << disagreements.size() << " of " << compared
                                       << " texts read differently, e.g.\n"
                                       << shown;
    RecordProperty("float_range_divergences", static_cast<int>(floatRange));
    RecordProperty("documented_stricter", static_cast<int>(stricter));
}

// Inputs that once took quadratic time (a keyword test that scanned to the
// next blank at every delimiter; "did you mean" over long names). Their
// speed is a matter for benchmarks; here they must read correctly.
TEST(SwpParse, BlankFreeRunsOfPoints) {
    // "[1-1][1-1]..." is 2D points with no blank anywhere (the sign ends
    // the first number), which the course reads.
    const int n = 3 * 3000 + 1;
    std::string dense = "bez2 a 4 " + std::to_string(n) + " ";
    for (int i = 0; i < n; ++i) dense += "[1-1]";
    ASSERT_EQ(courseParse(dense).outcome, CourseResult::Outcome::Accepted);
    const ParseResult r = parseSwp(dense, "dense.swp");
    ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
    ASSERT_EQ(r.model->objects[0].points.size(), static_cast<std::size_t>(n));
    EXPECT_EQ(r.model->objects[0].points.back(), Point3(1, -1, 0));
}

TEST(SwpParse, UndefinedLongNamesGetNoHint) {
    // 100 undefined references with long names among 200 long curve names:
    // each is reported, without a "did you mean" for names that long.
    const std::string stem(120, 'x');
    std::string text;
    for (int i = 0; i < 200; ++i) text += "circ " + stem + std::to_string(i) + " 4 1\n";
    for (int i = 0; i < 100; ++i) text += "srev s" + std::to_string(i) + " 4 " + stem + "q" + std::to_string(i) + "\n";
    const ParseResult r = parseSwp(text, "long.swp");
    ASSERT_EQ(r.errors.size(), 100u);
    for (const Diagnostic& d : r.errors) {
        EXPECT_NE(d.message.find("which is not defined"), std::string::npos) << d.message;
        EXPECT_EQ(d.message.find("did you mean"), std::string::npos) << d.message;
    }
}

}  // namespace
}  // namespace swept::test
