// Helpers shared by the SWP parser and formatter tests (tests/scene/).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "swept/scene/swp_format.h"
#include "swept/scene/swp_parse.h"
#include "test_support.h"

namespace swept::test {

/// The .swp files of these folders of the reference directory, sorted by path.
inline std::vector<std::string> swpFilesIn(const std::string& referenceDir, const std::vector<std::string>& folders) {
    std::vector<std::string> files;
    for (const std::string& folder : folders) {
        std::error_code ec;
        for (const auto& entry : std::filesystem::directory_iterator(referenceDir + "/" + folder, ec))
            if (entry.is_regular_file() && entry.path().extension() == ".swp") files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

/// The file name without its folders, for messages.
inline std::string baseName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

/// Lines of a text as a parser counts them: split at '\n' only, each line
/// but the last with its '\n', so that they join back into the text.
inline std::vector<std::string_view> splitLinesKeepingEnds(std::string_view text) {
    std::vector<std::string_view> lines;
    std::size_t start = 0;
    for (;;) {
        const std::size_t nl = text.find('\n', start);
        if (nl == std::string_view::npos) {
            lines.push_back(text.substr(start));
            return lines;
        }
        lines.push_back(text.substr(start, nl + 1 - start));
        start = nl + 1;
    }
}

/// Lines of a text as a parser counts them: split at '\n' only, without it.
inline std::vector<std::string_view> splitLines(std::string_view text) {
    std::vector<std::string_view> lines = splitLinesKeepingEnds(text);
    for (std::string_view& line : lines)
        if (!line.empty() && line.back() == '\n') line.remove_suffix(1);
    return lines;
}

/// True if the two doubles are the same value, sign of zero included.
inline bool sameDouble(double a, double b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
    return a == b && std::signbit(a) == std::signbit(b);
}

/// Compares two models object by object, ignoring source locations. On a
/// difference returns false and says where in *why.
inline bool sameModel(const SwpModel& a, const SwpModel& b, std::string* why) {
    auto differ = [&](std::size_t i, const std::string& what) {
        if (why)
            *why =
                "object " + std::to_string(i) + " (" + (i < a.objects.size() ? a.objects[i].name : "?") + "): " + what;
        return false;
    };
    if (a.objects.size() != b.objects.size())
        return differ(0,
                      "object counts " + std::to_string(a.objects.size()) + " vs " + std::to_string(b.objects.size()));
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
        const SwpObject& x = a.objects[i];
        const SwpObject& y = b.objects[i];
        if (x.kind != y.kind) return differ(i, "kinds differ");
        if (x.name != y.name) return differ(i, "names '" + x.name + "' vs '" + y.name + "'");
        if (x.steps != y.steps) return differ(i, "steps differ");
        if (x.points.size() != y.points.size()) return differ(i, "point counts differ");
        for (std::size_t p = 0; p < x.points.size(); ++p)
            for (int k = 0; k < 3; ++k)
                if (!sameDouble(x.points[p][k], y.points[p][k]))
                    return differ(i, "point " + std::to_string(p) + " coordinate " + std::to_string(k) + " differs");
        if (!sameDouble(x.radius, y.radius)) return differ(i, "radius differs");
        if (x.profile.name != y.profile.name || x.profile.object != y.profile.object)
            return differ(i, "profile differs");
        if (x.sweep.name != y.sweep.name || x.sweep.object != y.sweep.object) return differ(i, "sweep differs");
        if (x.frames != y.frames) return differ(i, "frames differ");
        if (x.up.has_value() != y.up.has_value()) return differ(i, "up differs");
        if (x.up && (x.up->x != y.up->x || x.up->y != y.up->y || x.up->z != y.up->z)) return differ(i, "up differs");
        if (x.axis != y.axis) return differ(i, "axis differs");
        if (x.center.x != y.center.x || x.center.y != y.center.y) return differ(i, "center differs");
        if (x.degree != y.degree) return differ(i, "degrees differ");
        if (x.tolerance.has_value() != y.tolerance.has_value() ||
            (x.tolerance && !sameDouble(*x.tolerance, *y.tolerance)))
            return differ(i, "tolerance differs");
        if (x.knotMode != y.knotMode) return differ(i, "knot modes differ");
        if (x.knots.size() != y.knots.size()) return differ(i, "knot counts differ");
        for (std::size_t k = 0; k < x.knots.size(); ++k)
            if (!sameDouble(x.knots[k], y.knots[k])) return differ(i, "knot " + std::to_string(k) + " differs");
        if (x.weights.size() != y.weights.size()) return differ(i, "weight counts differ");
        for (std::size_t k = 0; k < x.weights.size(); ++k)
            if (!sameDouble(x.weights[k], y.weights[k])) return differ(i, "weight " + std::to_string(k) + " differs");
        if (x.param != y.param) return differ(i, "param differs");
        if (x.closed != y.closed) return differ(i, "closed differs");
    }
    return true;
}

/// All diagnostics of a list, one per line, for failure messages.
inline std::string describe(const std::vector<Diagnostic>& list) {
    std::string s;
    for (const Diagnostic& d : list) s += formatDiagnostic(d) + "\n";
    return s.empty() ? "(none)\n" : s;
}

/// An error expected at a place: its line and column (from 1) and its whole message.
struct LocatedError {
    int line;
    int column;
    std::string message;
};

/// The parse gave no model and exactly this one error.
inline void expectOnlyError(const ParseResult& r, const LocatedError& expected) {
    EXPECT_FALSE(r.model.has_value());
    ASSERT_EQ(r.errors.size(), 1u) << describe(r.errors);
    EXPECT_EQ(r.errors[0].loc.line, expected.line);
    EXPECT_EQ(r.errors[0].loc.column, expected.column);
    EXPECT_EQ(r.errors[0].message, expected.message);
}

/// Whether a model that must parse may draw warnings.
enum class Warnings { Allowed, Forbidden };

/// The model of a text that must parse without errors (and, if so asked,
/// without warnings); an empty model, with the test failed, otherwise.
inline SwpModel parseOk(Warnings warnings, const std::string& text) {
    const ParseResult r = parseSwp(text, "test.swp");
    EXPECT_TRUE(r.errors.empty()) << text << "\n" << describe(r.errors);
    EXPECT_TRUE(r.model.has_value()) << text;
    if (warnings == Warnings::Forbidden) {
        EXPECT_TRUE(r.warnings.empty()) << text << "\n" << describe(r.warnings);
    }
    return r.model.value_or(SwpModel{});
}
inline SwpModel parseOk(const std::string& text) { return parseOk(Warnings::Allowed, text); }

/// A sample of the reference directory and the model parseSwp reads from it.
struct AcceptedSample {
    std::string file;
    SwpModel model;
};

/// The samples of the reference directory (swp/, swp-derived/, swp-student/,
/// edge/) that parseSwp accepts, sorted by path.
inline std::vector<AcceptedSample> acceptedSamples(const std::string& referenceDir) {
    std::vector<AcceptedSample> samples;
    for (const std::string& file : swpFilesIn(referenceDir, {"swp", "swp-derived", "swp-student", "edge"})) {
        ParseResult r = parseSwp(readFile(file).value_or(""), baseName(file));
        if (r.model) samples.push_back({file, std::move(*r.model)});
    }
    return samples;
}

// ---------------------------------------------------------------------------
// The course's parser, as an oracle.
//
// A transcription of the course's parseFile (starter1 src/parse.cpp; the
// reference README §6): every field is read with `>>` from an istream, the
// points as `>> delim >> x >> y [>> z] >> delim`, coordinates and radius as
// float, STEPS and COUNT as unsigned. It stops silently on the first failed
// extraction. Only the outcome and the objects are kept; coordinates are
// also re-read as double from the characters `>>` consumed, so that they can
// be compared exactly with swept's doubles. It shares no code with swept.

struct CourseObject {
    std::string type;
    std::string name;
    unsigned steps = 0;
    std::vector<std::array<double, 3>> points;
    double radius = 0.0;
    std::string profile, sweep;
};

struct CourseResult {
    enum class Outcome {
        Accepted,   ///< the whole file was read and every check passed
        Rejected,   ///< a message and exit: unknown type, duplicate, missing/3D curve, bad count
        Truncated,  ///< an extraction failed: the course stops silently (README §6.5)
    };
    Outcome outcome = Outcome::Accepted;
    std::vector<CourseObject> objects;          ///< those read completely
    std::string delimiters;                     ///< every point delimiter read, opener and closer, in order
    std::vector<std::size_t> delimiterOffsets;  ///< where each of them is in the text
    bool floatOverflow = false;                 ///< Truncated at a number that is finite as a double but not as a float
    bool cutNumber = false;                     ///< a STEPS or COUNT was read from the front of "2.5" or "4e3"
};

namespace detail {

/// `in >> std::ws`, as `>>` skips blanks before a field: where the field
/// starts, or nullopt (and the stream failed) at the end of the text.
inline std::optional<std::size_t> courseSkipBlanks(std::istringstream& in) {
    in >> std::ws;
    if (!in || in.eof()) {
        in.setstate(std::ios::failbit);
        return std::nullopt;
    }
    return static_cast<std::size_t>(in.tellg());
}

/// `in >> float`, plus the value of the consumed characters as a double.
inline bool courseReadFloat(std::istringstream& in, const std::string& text, double& value, CourseResult& r) {
    const std::optional<std::size_t> field = courseSkipBlanks(in);
    if (!field) return false;
    const std::size_t start = *field;
    float f = 0.0f;
    in >> f;
    if (in.fail()) {
        char* stop = nullptr;
        const double d = std::strtod(text.c_str() + start, &stop);
        r.floatOverflow = stop != text.c_str() + start && std::isfinite(d) &&
                          std::abs(d) > static_cast<double>(std::numeric_limits<float>::max());
        return false;
    }
    const std::size_t end = in.eof() ? text.size() : static_cast<std::size_t>(in.tellg());
    value = std::strtod(text.substr(start, end - start).c_str(), nullptr);
    return true;
}

/// `in >> u` for an unsigned; notes whether a '.' or an exponent follows.
inline bool courseReadUnsigned(std::istringstream& in, unsigned& u, CourseResult& r) {
    in >> u;
    if (!in) return false;
    const int next = in.peek();
    if (next == '.' || next == 'e' || next == 'E') r.cutNumber = true;
    in.clear(in.rdstate() & ~std::ios::failbit);  // a peek after the end fails; the next read will too
    return true;
}

/// `in >> c` for a char, plus where it was.
inline bool courseReadDelimiter(std::istringstream& in, CourseResult& r) {
    const std::optional<std::size_t> at = courseSkipBlanks(in);
    if (!at) return false;
    char c = 0;
    in >> c;
    if (!in) return false;
    r.delimiters += c;
    r.delimiterOffsets.push_back(*at);
    return true;
}

}  // namespace detail

inline CourseResult courseParse(const std::string& text) {
    CourseResult r;
    std::istringstream in(text);
    std::map<std::string, std::size_t> curves;  // name -> index into curveDims
    std::map<std::string, std::size_t> surfaces;
    std::vector<int> curveDims;
    std::string type;
    auto truncated = [&] {
        r.outcome = CourseResult::Outcome::Truncated;
        return r;
    };
    auto rejected = [&] {
        r.outcome = CourseResult::Outcome::Rejected;
        return r;
    };
    while (in >> type) {
        CourseObject o;
        o.type = type;
        in >> o.name;
        if (!in) return truncated();
        const bool named = o.name != ".";
        if (curves.count(o.name) || surfaces.count(o.name)) return rejected();
        const bool bez = type == "bez2" || type == "bez3";
        const bool bsp = type == "bsp2" || type == "bsp3";
        if (bez || bsp) {
            const unsigned dims = type[3] == '2' ? 2 : 3;
            unsigned n = 0;
            if (!detail::courseReadUnsigned(in, o.steps, r) || !detail::courseReadUnsigned(in, n, r))
                return truncated();
            // The course allocates n points up front (and dies for a huge n).
            if (n > 100000) return rejected();
            for (unsigned i = 0; i < n; ++i) {
                std::array<double, 3> p{0.0, 0.0, 0.0};
                if (!detail::courseReadDelimiter(in, r)) return truncated();
                for (unsigned k = 0; k < dims; ++k)
                    if (!detail::courseReadFloat(in, text, p[k], r)) return truncated();
                if (!detail::courseReadDelimiter(in, r)) return truncated();
                o.points.push_back(p);
            }
            if (bez && (n < 4 || (n - 1) % 3 != 0)) return rejected();  // evalBezier: exit(0)
            if (bsp && n < 4) return rejected();                        // evalBspline: exit(0)
            curveDims.push_back(static_cast<int>(dims));
            if (named) curves[o.name] = curveDims.size() - 1;
        } else if (type == "circ") {
            if (!detail::courseReadUnsigned(in, o.steps, r) || !detail::courseReadFloat(in, text, o.radius, r))
                return truncated();
            curveDims.push_back(2);
            if (named) curves[o.name] = curveDims.size() - 1;
        } else if (type == "srev") {
            if (!detail::courseReadUnsigned(in, o.steps, r)) return truncated();
            in >> o.profile;
            if (!in) return truncated();
            const auto it = curves.find(o.profile);
            if (it == curves.end() || curveDims[it->second] != 2) return rejected();
            if (named) surfaces[o.name] = 0;
        } else if (type == "gcyl") {
            in >> o.profile >> o.sweep;
            if (!in) return truncated();
            const auto p = curves.find(o.profile);
            if (p == curves.end() || curveDims[p->second] != 2) return rejected();
            if (curves.find(o.sweep) == curves.end()) return rejected();
            if (named) surfaces[o.name] = 0;
        } else {
            return rejected();  // "failed: type X unrecognized."
        }
        r.objects.push_back(std::move(o));
    }
    return r;
}

/// Compares swept's model with what the course read; false and *why on a difference.
inline bool sameAsCourse(const SwpModel& model, const CourseResult& course, std::string* why) {
    auto differ = [&](std::size_t i, const std::string& what) {
        if (why) *why = "object " + std::to_string(i) + ": " + what;
        return false;
    };
    if (model.objects.size() != course.objects.size())
        return differ(0, "swept has " + std::to_string(model.objects.size()) + " objects, the course " +
                             std::to_string(course.objects.size()));
    for (std::size_t i = 0; i < course.objects.size(); ++i) {
        const SwpObject& s = model.objects[i];
        const CourseObject& c = course.objects[i];
        if (keywordOf(s.kind) != c.type) return differ(i, "kind " + std::string(keywordOf(s.kind)) + " vs " + c.type);
        if (s.name != c.name) return differ(i, "name '" + s.name + "' vs '" + c.name + "'");
        if (s.kind != ObjectKind::Gcyl && s.steps != c.steps) return differ(i, "steps differ");
        if (s.points.size() != c.points.size()) return differ(i, "control point counts differ");
        for (std::size_t p = 0; p < c.points.size(); ++p)
            for (int k = 0; k < 3; ++k)
                if (!sameDouble(s.points[p][k], c.points[p][static_cast<std::size_t>(k)]))
                    return differ(i, "control point " + std::to_string(p) + " differs");
        if (s.kind == ObjectKind::Circ && !sameDouble(s.radius, c.radius)) return differ(i, "radius differs");
        if (s.profile.name != c.profile) return differ(i, "profile differs");
        if (s.sweep.name != c.sweep) return differ(i, "sweep differs");
    }
    return true;
}

}  // namespace swept::test
