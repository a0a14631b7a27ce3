#include "swept/scene/swp_parse.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <tuple>

#include "swept/curve/bspline.h"
#include "swept/curve/knot_vector.h"
#include "swept/curve/nurbs.h"
#include "swept/math/box.h"
#include "swept/math/number_range.h"
#include "swept/math/number_text.h"
#include "swept/scene/build.h"
#include "swept/scene/object_kinds.h"
#include "swp_messages.h"
#include "swp_options.h"
#include "swp_scanner.h"

namespace swept {

namespace {

using namespace swp;

constexpr std::uint32_t kMaxSteps = 0x7fffffffu;

/// Thrown inside one object's parse to abandon it; caught per object.
struct ObjectAbandoned {};

class Parser {
public:
    Parser(std::string_view text, std::string_view fileName) : in_(text), file_(fileName) {
        // A UTF-8 byte order mark, as some editors write it.
        if (text.substr(0, 3) == "\xEF\xBB\xBF") {
            in_.advance(3);
            extension({1, 1}, "the file starts with a UTF-8 byte order mark, which the course's program rejects");
        }
    }

    ParseResult run() {
        while (!capped_ && in_.skip(Comments::Allowed)) {
            try {
                parseObject();
            } catch (const ObjectAbandoned&) {
                // Later references to a broken object would only repeat its error.
                if (!pendingName_.empty()) broken_.push_back(pendingName_);
                resync();
            }
            pendingName_.clear();
        }
        resolveReferences();
        if (suppressedWarnings_ > 0)
            report(result_.warnings, Diagnostic::Severity::Warning, firstSuppressed_,
                   std::to_string(suppressedWarnings_) + " more " +
                       (suppressedWarnings_ == 1 ? "warning" : "warnings") + " from here on, not shown (the first " +
                       std::to_string(kMaxParseWarnings) + " are)");
        if (const auto c = in_.firstComment())
            extension(*c, "the model uses '#' comments, which the course's program rejects");
        if (suppressedExtensions_ > 0)
            report(result_.extensions, Diagnostic::Severity::Note, result_.extensions.back().loc,
                   std::to_string(suppressedExtensions_) + " more uses of swept's extensions, not shown (the first " +
                       std::to_string(kMaxParseWarnings) + " are)");
        // In the order of the text: reference errors are found after the
        // whole file is read, and an object's own checks after its options.
        inLineOrder(result_.errors, capped_);
        inLineOrder(result_.warnings, suppressedWarnings_ > 0);
        inLineOrder(result_.extensions, suppressedExtensions_ > 0);
        if (result_.errors.empty()) result_.model = std::move(model_);
        return std::move(result_);
    }

private:
    // --- diagnostics --------------------------------------------------------
    /// Sorts `list` by line and column, keeping the order of diagnostics at
    /// one place; a closing summary ("too many errors", "N more warnings")
    /// stays last.
    static void inLineOrder(std::vector<Diagnostic>& list, bool summaryLast) {
        const auto end = summaryLast && !list.empty() ? list.end() - 1 : list.end();
        std::stable_sort(list.begin(), end, [](const Diagnostic& a, const Diagnostic& b) {
            return a.loc.line != b.loc.line ? a.loc.line < b.loc.line : a.loc.column < b.loc.column;
        });
    }
    void report(std::vector<Diagnostic>& list, Diagnostic::Severity s, SourceLoc loc, std::string message) {
        list.push_back({s, std::string(file_), loc, std::move(message)});
    }
    /// Records an error; past kMaxParseErrors, one last error says so and
    /// the parser stops.
    void error(SourceLoc loc, std::string message) {
        if (capped_) return;
        if (result_.errors.size() == kMaxParseErrors) {
            capped_ = true;
            report(result_.errors, Diagnostic::Severity::Error, loc,
                   "too many errors (" + std::to_string(kMaxParseErrors) + " reported); stopping here");
            return;
        }
        report(result_.errors, Diagnostic::Severity::Error, loc, std::move(message));
    }
    /// Records a warning; past kMaxParseWarnings they are only counted, and
    /// run() adds one that says how many more there were.
    void warning(SourceLoc loc, std::string message) {
        if (result_.warnings.size() >= kMaxParseWarnings) {
            if (suppressedWarnings_++ == 0) firstSuppressed_ = loc;
            return;
        }
        report(result_.warnings, Diagnostic::Severity::Warning, loc, std::move(message));
    }
    /// Records a use of an extension; capped like the warnings.
    void extension(SourceLoc loc, std::string message) {
        if (result_.extensions.size() >= kMaxParseWarnings) {
            ++suppressedExtensions_;
            return;
        }
        report(result_.extensions, Diagnostic::Severity::Note, loc, std::move(message));
    }
    [[noreturn]] void fail(SourceLoc loc, std::string message) {
        error(loc, std::move(message));
        throw ObjectAbandoned{};
    }
    [[noreturn]] void failAtEnd(const std::string& what) {
        fail(in_.loc(), "unexpected end of file: expected " + what);
    }

    /// Skips to the next object keyword (outside comments).
    void resync() {
        while (in_.skip(Comments::Allowed)) {
            if (in_.keywordHere()) return;
            in_.readWord();
        }
    }

    // --- fields -------------------------------------------------------------
    /// A whole number in [lo, hi], where `>> unsigned` would read one.
    std::uint32_t expectWhole(const std::string& what, std::uint32_t lo, std::uint32_t hi, SourceLoc& loc,
                              const std::string& hint = {}) {
        if (!in_.skip(Comments::Allowed)) failAtEnd(what);
        loc = in_.loc();
        const Scanner::NumberText number = in_.scanNumber();
        if (number.length == 0)
            fail(loc, "expected " + what + " (a whole number), found " + quoted(in_.peekWord()) + hint);
        const std::string_view lexeme = in_.rest(number.length);
        if (number.malformed || lexeme.find_first_of(".eE") != std::string_view::npos)
            fail(loc, what + " must be a whole number, found " + quoted(lexeme) + hint);
        if (lexeme[0] == '-' && lexeme.find_first_not_of("-0") != std::string_view::npos)
            fail(loc, what + (lo == 0 ? " must not be negative" : " must be at least " + std::to_string(lo)) +
                          ", found " + quoted(lexeme));
        std::uint64_t value = 0;
        for (char c : lexeme) {
            if (c < '0' || c > '9') continue;
            value = value * 10 + static_cast<std::uint64_t>(c - '0');
            if (value > hi)
                fail(loc, what + " is too large: " + quoted(lexeme) + " (at most " + std::to_string(hi) + ")");
        }
        if (value < lo) fail(loc, what + " must be at least " + std::to_string(lo) + ", found " + quoted(lexeme));
        in_.advance(number.length);
        return static_cast<std::uint32_t>(value);
    }

    /// A finite decimal number. `hint` is added when something else stands there;
    /// `span` (if given) receives where the number's text is.
    /// `total` names of curves (a loft's sections, an extrusion's
    /// contours), each called ROLE k of TOTAL of LABEL in messages.
    void expectCurveNames(std::vector<NameRef>& names, std::uint32_t total, const std::string& label,
                          const char* role) {
        names.reserve(std::min<std::size_t>({total, in_.remaining() / 2 + 1, 4096}));
        for (std::uint32_t k = 0; k < total; ++k) {
            const std::string what =
                std::string(role) + " " + std::to_string(k + 1) + " of " + std::to_string(total) + " of " + label;
            if (!in_.skip(Comments::None)) failAtEnd(what);
            if (in_.keywordHere() || in_.peekWord().find('=') != std::string_view::npos)
                fail(in_.loc(), label + " declares " + count(total, role) + " but only " + std::to_string(k) +
                                    " come before " + quoted(in_.peekWord()));
            names.push_back(expectRef(what));
        }
    }

    double expectNumber(const std::string& what, const std::string& hint = {}, TextSpan* span = nullptr) {
        if (!in_.skip(Comments::Allowed)) failAtEnd(what);
        const SourceLoc loc = in_.loc();
        const Scanner::NumberText number = in_.scanNumber();
        if (number.length == 0) {
            const std::string_view word = in_.peekWord();
            std::string why = hint;
            if (!word.empty() && word[0] == ',')
                why = " (numbers are separated by blanks, not commas)";
            else if (in_.keywordHere())
                why = " (a number is missing before the next object)";
            fail(loc, "expected " + what + ", found " + quoted(word) + why);
        }
        const std::string lexeme(in_.rest(number.length));
        if (number.malformed)
            fail(loc, "malformed number " + quoted(lexeme) + ": an exponent needs digits (" + what + ")");
        const std::optional<double> value = readDecimal(lexeme);
        if (!value || !isAcceptedNumber(*value))
            fail(loc, "number " + quoted(lexeme) + " is out of range (" + what + "): " + acceptedRange());
        if (span) *span = {in_.offset(), number.length};
        in_.advance(number.length);
        return *value;
    }

    /// One control point: a delimiter, 2 or 3 numbers, a delimiter (§6.3).
    /// `text` receives where its coordinates are written.
    Point3 expectPoint(const SwpObject& obj, const std::string& label, std::size_t index, std::size_t total, int dims,
                       PointSpan& text) {
        const std::string which =
            "control point " + std::to_string(index + 1) + " of " + std::to_string(total) + " of " + label;
        if (!in_.skip(Comments::UnlessNumber))
            failAtEnd(which + " (" + count(total, "control point") + " declared, " + std::to_string(index) + " given)");
        const SourceLoc openLoc = in_.loc();
        if (in_.keywordHere())
            fail(openLoc, label + " declares " + count(total, "control point") + " but only " + std::to_string(index) +
                              " come before " + quoted(in_.peekWord()));
        in_.advance(1);  // the opening delimiter, whatever it is
        static const char* axes[] = {"x", "y", "z"};
        const std::string coordinates =
            " (a " + std::string(keywordOf(obj.kind)) + " point has " + std::to_string(dims) + " coordinates)";
        Point3 p{0.0};
        text.dims = dims;
        for (int k = 0; k < dims; ++k)
            p[k] = expectNumber(std::string(axes[k]) + " coordinate of " + which, k > 0 ? coordinates : "",
                                &text.coords[static_cast<std::size_t>(k)]);
        if (!in_.skip(Comments::None)) failAtEnd("the closing delimiter of " + which);
        const SourceLoc closeLoc = in_.loc();
        const char close = in_.peek();
        if (startsNumber(close))
            fail(closeLoc, "expected the closing delimiter of " + which + " after its " + std::to_string(dims) +
                               " coordinates, found " + quoted(in_.peekWord()) + coordinates);
        if (close == ',')
            fail(closeLoc, "expected the closing delimiter of " + which +
                               ", found ',' (numbers are separated by blanks, not commas)");
        if (in_.keywordHere()) fail(closeLoc, which + " has no closing delimiter before " + quoted(in_.peekWord()));
        if (close == '[' || close == '(' || close == '{' || close == '<')
            warning(closeLoc, which + " (opened at " + at(openLoc) + ") has no closing delimiter; '" +
                                  std::string(1, close) +
                                  "' is taken as its end, as the course's program does (add the missing one)");
        in_.advance(1);
        return p;
    }

    /// COUNT control points into obj.points, with where their numbers are.
    void expectPoints(SwpObject& obj, const std::string& label, std::uint32_t total, int dims) {
        // Room for the points the declared count asks for, but no more than
        // the rest of the text can hold (each takes at least dims numbers
        // and the blanks between them), and at most 4096 at first: a count
        // of 4e9 reserves nothing it cannot fill, and each of many objects
        // that declare too many allocates little before its error.
        const std::size_t fit = in_.remaining() / (2 * static_cast<std::size_t>(dims) - 1);
        obj.points.reserve(std::min<std::size_t>({total, fit, 4096}));
        obj.pointText.reserve(obj.points.capacity());
        for (std::size_t i = 0; i < total; ++i) {
            PointSpan text;
            obj.points.push_back(expectPoint(obj, label, i, total, dims, text));
            obj.pointText.push_back(text);
        }
    }

    /// Names are UTF-8 without control characters: the object is abandoned
    /// at the first bad byte (messages and file names never see it).
    void checkName(std::string_view name, SourceLoc loc, const std::string& what) {
        const std::optional<NameProblem> problem = nameProblem(name);
        if (!problem) return;
        fail({loc.line, loc.column + static_cast<int>(problem->offset)},
             what + " contains " + problem->what + "; names are UTF-8 text without control characters");
    }

    NameRef expectRef(const std::string& what) {
        if (!in_.skip(Comments::None)) failAtEnd(what);
        NameRef r;
        r.loc = in_.loc();
        r.name = std::string(in_.readWord());
        checkName(r.name, r.loc, what);
        return r;
    }

    /// A string in double quotes at the current position (which holds the
    /// opening quote), escapes resolved: \" a quote, \\ a backslash, \n a
    /// line break, \t a tab. It ends on its line: a line break or the end of
    /// the text before the closing quote is an error at the opening quote.
    std::string readQuoted(const std::string& what) {
        const SourceLoc open = in_.loc();
        in_.advance(1);
        std::string out;
        while (true) {
            const std::string_view rest = in_.rest(2);
            if (rest.empty() || rest[0] == '\n')
                fail(open, what + " has no closing quote on its line (write \\n for a line break, \\\" for a quote)");
            if (rest[0] == '"') {
                in_.advance(1);
                return out;
            }
            if (rest[0] == '\\') {
                const char next = rest.size() > 1 ? rest[1] : '\0';
                const char* resolved = next == '"'    ? "\""
                                       : next == '\\' ? "\\"
                                       : next == 'n'  ? "\n"
                                       : next == 't'  ? "\t"
                                                      : nullptr;
                if (!resolved)
                    fail(in_.loc(),
                         what + " has an unknown escape " + quoted(in_.rest(next ? 2 : 1)) +
                             "; write \\\" for a quote, \\\\ for a backslash, \\n for a line break, \\t for a tab");
                out += resolved;
                in_.advance(2);
                continue;
            }
            out += rest[0];
            in_.advance(1);
        }
    }

    // --- objects ------------------------------------------------------------
    [[noreturn]] void unknownKeyword(SourceLoc loc, std::string_view word) {
        std::string message = "unknown object type " + quoted(word) + "; expected " + expectedKeywords();
        const std::string lowered = lowercase(word);
        if (const OptionInfo* option = optionNamed(lowered)) {
            message += " (" + quoted(word) + " is an option: write it key=value after the object's fields, like " +
                       lowered + "=" + std::string(option->example) + ")";
        } else if (lowered.rfind("cmr", 0) == 0) {
            std::vector<std::string_view> catmull;
            for (const ObjectKindInfo& row : objectKinds())
                if (row.family == KindFamily::CatmullRom) catmull.push_back(row.keyword);
            message += " (swept writes Catmull-Rom splines as " + listOf(catmull, "and") + ")";
        } else {
            std::vector<std::string_view> keywords;
            for (const ObjectKindInfo& row : objectKinds()) keywords.push_back(row.keyword);
            if (const auto suggestion = closestWord(lowered, keywords))
                message += " (did you mean '" + std::string(*suggestion) + "'?)";
        }
        // The next word is most likely the object's name: surfaces that use
        // it should not report it again as undefined.
        if (in_.skip(Comments::None) && !in_.keywordHere()) pendingName_ = std::string(in_.peekWord());
        fail(loc, message);
    }

    /// "bez2, bez3, ... or gcyl, or one of swept's bezier, ... or interp
    /// (each with 2 or 3)": the course's keywords, then swept's by stem.
    static std::string expectedKeywords() {
        std::vector<std::string_view> course, paired, single;
        for (const ObjectKindInfo& row : objectKinds()) {
            if (row.course) {
                course.push_back(row.keyword);
                continue;
            }
            if (std::find(paired.begin(), paired.end(), row.stem) != paired.end()) continue;
            std::size_t forms = 0;
            for (const ObjectKindInfo& other : objectKinds()) forms += other.stem == row.stem;
            if (forms > 1)
                paired.push_back(row.stem);
            else
                single.push_back(row.keyword);
        }
        std::string out = listOf(course, "or");
        if (!paired.empty()) out += ", or one of swept's " + listOf(paired, "or") + " (each with 2 or 3)";
        if (!single.empty()) out += ", or " + listOf(single, "or");
        return out;
    }

    void parseObject() {
        const std::size_t errorsBefore = result_.errors.size();
        SwpObject obj;
        obj.loc = in_.loc();
        const std::string_view word = in_.readWord();
        const ObjectKindInfo* row = kindOfKeyword(word);
        if (!row) unknownKeyword(obj.loc, word);
        obj.kind = row->kind;
        if (word != row->keyword)
            extension(obj.loc, "keyword " + quoted(word) + " is not lowercase; the course's program rejects it");
        const std::string kw(row->keyword);

        if (!in_.skip(Comments::None)) failAtEnd("a name after '" + kw + "'");
        obj.nameLoc = in_.loc();
        obj.name = std::string(in_.readWord());
        checkName(obj.name, obj.nameLoc, "the name of the " + kw + " at " + at(obj.loc));
        pendingName_ = obj.name;
        const std::string label = labelOf(obj);
        // "bez2 20 4 ..." forgets the name: say so where it shows.
        const std::string nameHint = (startsNumber(obj.name[0]) && obj.name != ".")
                                         ? " (is the name missing? " + quoted(obj.name) + " stands where the name goes)"
                                         : "";
        if (!row->course) extension(obj.loc, "'" + kw + "' is a swept curve type; the course's program rejects it");

        SourceLoc stepsLoc;
        switch (row->family) {
            case KindFamily::Circle:
                obj.steps = expectWhole("STEPS of " + label, 1, kMaxSteps, stepsLoc, nameHint);
                obj.radius = expectNumber("the radius of " + label);
                break;
            case KindFamily::Revolution:
                obj.steps = expectWhole("STEPS of " + label, 1, kMaxSteps, stepsLoc, nameHint);
                if (obj.steps < 3)
                    warning(stepsLoc, label + " has " + count(obj.steps, "step") +
                                          "; a surface of revolution needs at least 3 to enclose anything");
                obj.profile = expectRef("the profile curve of " + label);
                break;
            case KindFamily::Cylinder:
                obj.profile = expectRef("the profile curve of " + label);
                obj.sweep = expectRef("the sweep curve of " + label);
                break;
            case KindFamily::PatchSet: {  // STEPS DEGREE_U DEGREE_V COUNT and the points
                SourceLoc countLoc;
                expectStepsAndDegrees(obj, label, nameHint);
                const std::uint32_t total =
                    expectWhole("the number of control points of " + label, 1, 0xffffffffu, countLoc, nameHint);
                expectPoints(obj, label, total, 3);
                const std::uint32_t each = (obj.degree + 1) * (obj.degreeV + 1);
                if (total % each != 0)
                    error(countLoc, label + " has " + count(total, "control point") + "; a patch of degrees " +
                                        std::to_string(obj.degree) + " x " + std::to_string(obj.degreeV) + " has " +
                                        std::to_string(each) + ", so give a multiple of " + std::to_string(each) +
                                        " (" + std::to_string(each) + " for one patch, " + std::to_string(2 * each) +
                                        " for two, ...)");
                break;
            }
            case KindFamily::SplineSurface: {  // STEPS DEGREE_U DEGREE_V COUNT_U COUNT_V and the net
                SourceLoc countLoc;
                expectStepsAndDegrees(obj, label, nameHint);
                obj.countU =
                    expectWhole("the number of control points in u of " + label, 1, 0xffffffffu, countLoc, nameHint);
                SourceLoc countVLoc;
                obj.countV =
                    expectWhole("the number of control points in v of " + label, 1, 0xffffffffu, countVLoc, nameHint);
                const std::uint64_t total = std::uint64_t(obj.countU) * obj.countV;
                if (total > 0xffffffffu)
                    fail(countVLoc, label + " declares " + std::to_string(obj.countU) + " x " +
                                        std::to_string(obj.countV) + " control points, more than 2^32 - 1");
                expectPoints(obj, label, static_cast<std::uint32_t>(total), 3);
                for (const auto& [n, p, where, dir] : {std::tuple(obj.countU, obj.degree, countLoc, "u"),
                                                       std::tuple(obj.countV, obj.degreeV, countVLoc, "v")})
                    if (n < p + 1)
                        error(where, label + " has " + count(n, "control point") + " in " + dir + "; degree " +
                                         std::to_string(p) + " needs at least " + std::to_string(p + 1));
                break;
            }
            case KindFamily::PatchFile:  // STEPS FILE
            case KindFamily::SvgFigure: {
                const std::string which =
                    row->family == KindFamily::PatchFile ? "the BPT file of " : "the SVG file of ";
                obj.steps = expectWhole("STEPS of " + label, 1, kMaxSteps, stepsLoc, nameHint);
                if (!in_.skip(Comments::None)) failAtEnd(which + label);
                obj.fileLoc = in_.loc();
                if (in_.keywordHere() || in_.peekWord().find('=') != std::string_view::npos)
                    fail(obj.fileLoc, "expected " + which + label + ", found " + quoted(in_.peekWord()));
                obj.file = in_.peek() == '"' ? readQuoted(which + label) : std::string(in_.readWord());
                checkName(obj.file, obj.fileLoc, "the file name of " + label);
                break;
            }
            case KindFamily::TextFigure: {  // STEPS "TEXT"
                obj.steps = expectWhole("STEPS of " + label, 1, kMaxSteps, stepsLoc, nameHint);
                if (!in_.skip(Comments::None)) failAtEnd("the text of " + label + ", in double quotes");
                obj.textLoc = in_.loc();
                if (in_.peek() != '"')
                    fail(obj.textLoc, "expected the text of " + label + " in double quotes, like \"Hello\", found " +
                                          quoted(in_.peekWord()));
                obj.text = readQuoted("the text of " + label);
                if (obj.text.empty())
                    error(obj.textLoc, "the text of " + label + " is empty; there is nothing to outline");
                if (const auto problem = nameProblem(obj.text);
                    problem && problem->what.find("UTF-8") != std::string::npos)
                    error(obj.textLoc, "the text of " + label + " has " + problem->what + " at byte " +
                                           std::to_string(problem->offset) + "; text must be UTF-8");
                break;
            }
            case KindFamily::Lofted: {  // STEPS DEGREE COUNT and the section names
                SourceLoc degreeLoc, countLoc;
                obj.steps = expectWhole("STEPS of " + label, 1, kMaxSteps, stepsLoc, nameHint);
                obj.degree = expectWhole("the DEGREE across the sections of " + label, 1,
                                         static_cast<std::uint32_t>(kMaxBSplineDegree), degreeLoc, nameHint);
                const std::uint32_t total =
                    expectWhole("the number of sections of " + label, 0, 0xffffffffu, countLoc, nameHint);
                if (total < 2)
                    fail(countLoc,
                         label + " has " + count(total, "section") + "; a loft goes through at least 2 section curves");
                expectCurveNames(obj.sections, total, label, "section");
                break;
            }
            case KindFamily::Extruded: {  // STEPS DEPTH COUNT and the contour names
                SourceLoc countLoc;
                obj.steps = expectWhole("STEPS of " + label, 1, kMaxSteps, stepsLoc, nameHint);
                if (!in_.skip(Comments::None)) failAtEnd("the DEPTH of " + label);
                const SourceLoc depthLoc = in_.loc();
                obj.depth = expectNumber("the DEPTH of " + label);
                if (!(obj.depth > 0.0))
                    error(depthLoc, "the DEPTH of " + label + " must be greater than 0 (it extrudes along +z)");
                const std::uint32_t total =
                    expectWhole("the number of contours of " + label, 0, 0xffffffffu, countLoc, nameHint);
                if (total < 1) fail(countLoc, label + " has no contour; an extrusion needs at least 1 closed curve");
                expectCurveNames(obj.sections, total, label, "contour");
                break;
            }
            default: {  // STEPS [DEGREE] COUNT and the control points
                SourceLoc degreeLoc, countLoc;
                obj.steps = expectWhole("STEPS of " + label, 1, kMaxSteps, stepsLoc, nameHint);
                if (row->hasDegree)
                    obj.degree = expectWhole("the DEGREE of " + label, 1, static_cast<std::uint32_t>(kMaxBSplineDegree),
                                             degreeLoc, nameHint);
                const std::uint32_t total =
                    row->fixedPoints > 0
                        ? static_cast<std::uint32_t>(row->fixedPoints)
                        : expectWhole("the number of control points of " + label, 0, 0xffffffffu, countLoc, nameHint);
                expectPoints(obj, label, total, row->dimension);
                checkPointCount(obj, label, total, countLoc);
                break;
            }
        }
        parseOptions(obj, label);
        // An object with errors of its own is not asked for its curve later
        // (its knots or weights may not make one).
        if (result_.errors.size() != errorsBefore) flawed_.push_back(model_.objects.size());
        declare(std::move(obj));
    }

    [[nodiscard]] bool flawed(std::size_t index) const {
        return std::find(flawed_.begin(), flawed_.end(), index) != flawed_.end();
    }

    /// STEPS DEGREE_U DEGREE_V of a patch or an nsurf.
    void expectStepsAndDegrees(SwpObject& obj, const std::string& label, const std::string& nameHint) {
        SourceLoc loc;
        obj.steps = expectWhole("STEPS of " + label, 1, kMaxSteps, loc, nameHint);
        const auto most = static_cast<std::uint32_t>(kMaxBSplineDegree);
        obj.degree = expectWhole("the DEGREE in u of " + label, 1, most, loc, nameHint);
        obj.degreeV = expectWhole("the DEGREE in v of " + label, 1, most, loc, nameHint);
    }

    /// The COUNT rule of the object's kind (docs/swp-format.md).
    void checkPointCount(const SwpObject& obj, const std::string& label, std::uint32_t total, SourceLoc loc) {
        const std::uint32_t p = obj.degree;
        switch (kindInfo(obj.kind).pointRule) {
            case PointRule::None:
                break;
            case PointRule::CubicBezier:
                if (total < 4 || (total - 1) % 3 != 0) {
                    const std::uint32_t below = total < 4 ? 1 : 3 * ((total - 1) / 3) + 1;
                    const std::uint32_t above = below + 3 > 4 ? below + 3 : 4;
                    const std::string fix = total < 4 ? "add " + std::to_string(4 - total)
                                                      : "remove " + std::to_string(total - below) + " or add " +
                                                            std::to_string(above - total);
                    error(loc, label + " has " + count(total, "control point") +
                                   "; a piecewise cubic Bezier needs 3k+1 (4, 7, 10, ...): " + fix);
                }
                break;
            case PointRule::CubicBSpline:
                if (total < 4)
                    error(loc, label + " has " + count(total, "control point") + "; a cubic B-spline needs at least 4");
                break;
            case PointRule::BezierOfDegree:
                if (total < p + 1 || (total - 1) % p != 0) {
                    const std::string d = std::to_string(p);
                    error(loc, label + " has " + count(total, "control point") + "; a piecewise Bezier of degree " + d +
                                   " needs " + d + "k+1 (" + std::to_string(p + 1) + ", " + std::to_string(2 * p + 1) +
                                   ", " + std::to_string(3 * p + 1) + ", ...)");
                }
                break;
            case PointRule::BSplineOfDegree:
                if (total < p + 1)
                    error(loc, label + " has " + count(total, "control point") + "; a B-spline of degree " +
                                   std::to_string(p) + " needs at least " + std::to_string(p + 1));
                break;
            case PointRule::HermitePairs:
                if (total < 4 || total % 2 != 0)
                    error(loc, label + " has " + std::to_string(total) +
                                   " points and tangents; a Hermite spline takes them in pairs (a point, then its "
                                   "tangent), at least 2 pairs: an even COUNT of 4 or more");
                break;
            case PointRule::ThroughPoints:
            case PointRule::ThroughDistinctPoints: {
                if (total < 2) {
                    error(loc, label + " has " + count(total, "point") + "; a spline through points needs at least 2");
                    break;
                }
                if (kindInfo(obj.kind).pointRule != PointRule::ThroughDistinctPoints) break;
                // Catmull-Rom skips repeated points (a closed one also a last
                // point equal to the first), and a spline through one point
                // repeated is that point: what remains must still be a curve.
                std::size_t distinct = 1;
                for (std::size_t i = 1; i < obj.points.size(); ++i) distinct += obj.points[i] != obj.points[i - 1];
                if (obj.points.size() > 1 && obj.points.back() == obj.points.front()) --distinct;
                if (distinct < 2)
                    error(loc, label + " has no two distinct points; a " + std::string(kindInfo(obj.kind).description) +
                                   " needs at least 2");
                break;
            }
        }
    }

    /// key=value options after the fields (docs/swp-format.md).
    void parseOptions(SwpObject& obj, const std::string& label) {
        std::map<std::string, SourceLoc> seen;
        optionValueLocs_.clear();
        const OptionSet takes = kindInfo(obj.kind).options;
        while (!capped_ && in_.skip(Comments::Allowed)) {
            if (in_.keywordHere()) break;
            const SourceLoc loc = in_.loc();
            const std::optional<OptionText> text = readOption();
            if (!text) break;
            const std::string& word = text->whole;
            const std::string key = lowercase(text->key);
            const OptionInfo* option = optionNamed(key);
            const std::string value = option && option->keepsCase ? text->value : lowercase(text->value);
            const SourceLoc valueLoc = text->valueLoc;
            extension(loc, "option " + quoted(word) + " is a swept extension; the course's program rejects it");
            if (const auto first = seen.find(key); first != seen.end()) {
                error(loc, "option " + key + "= is given twice for " + label + " (first at " + at(first->second) + ")");
                continue;
            }
            seen.emplace(key, loc);
            if (!option) {
                error(loc, "unknown option " + quoted(key) + " for " + label + "; it takes " + listOptions(takes));
            } else if (!contains(takes, option->key)) {
                error(loc, key + "= applies only to " + ownersOf(option->key) + "; " + label + " takes " +
                               listOptions(takes));
            } else {
                optionValueLocs_[option->key] = valueLoc;
                if (auto problem = option->apply(obj, label, value)) error(valueLoc, std::move(*problem));
                if (option->key == OptionKey::Scale) obj.scaleCurve.loc = valueLoc;
                if (option->key == OptionKey::Holes) {
                    int column = valueLoc.column;  // each name where it stands in the value
                    for (NameRef& hole : obj.holes) {
                        hole.loc = {valueLoc.line, column};
                        column += static_cast<int>(hole.name.size()) + 1;
                    }
                }
                if (option->key == OptionKey::Caps && obj.caps)
                    capsAsked_.emplace_back(model_.objects.size(), valueLoc);
            }
        }
        checkKnotsAndWeights(obj, label);
        checkTurnsAndShape(obj, label);
        if (obj.bevel > 0.0 && !(obj.bevel < obj.depth) && !reportedAt(valueLoc(OptionKey::Bevel)))
            error(valueLoc(OptionKey::Bevel), "bevel= of " + label + " is " + shortestText(obj.bevel) +
                                                  ", not less than its DEPTH " + shortestText(obj.depth) +
                                                  "; the chamfer must leave some wall below it");
    }

    /// Whether an error of the current object stands at `loc` already.
    [[nodiscard]] bool reportedAt(SourceLoc loc) const {
        for (const Diagnostic& d : result_.errors)
            if (d.loc.line == loc.line && d.loc.column == loc.column) return true;
        return false;
    }

    /// Options that exclude each other, or need another: angle= or turns=,
    /// more than one turn only as a screw, twist= or twist_rate=.
    void checkTurnsAndShape(const SwpObject& obj, const std::string& label) {
        const bool angle = optionValueLocs_.count(OptionKey::Angle) > 0;
        const bool turns = optionValueLocs_.count(OptionKey::Turns) > 0;
        if (angle && turns)
            error(valueLoc(OptionKey::Turns), label + " has both angle= and turns=; give one (angle=90 is turns=0.25)");
        else if (turns && std::abs(obj.turns) > 1.0 && obj.pitch == 0.0 && !reportedAt(valueLoc(OptionKey::Pitch)))
            error(valueLoc(OptionKey::Turns), label + " turns " + shortestText(obj.turns) +
                                                  " times without pitch=, over itself; a revolution turns at most "
                                                  "once, or give pitch= (the rise per turn) for a screw");
        if (optionValueLocs_.count(OptionKey::Twist) > 0 && optionValueLocs_.count(OptionKey::TwistRate) > 0)
            error(valueLoc(OptionKey::TwistRate),
                  label + " has both twist= (over the whole sweep) and twist_rate= (per unit of length); give one");
    }

    /// An option as written: "key=value", or with blanks around the '='
    /// ("key = value", "key =value", "key= value").
    struct OptionText {
        std::string key, value;
        std::string whole;  ///< "key=value", without the blanks
        SourceLoc valueLoc;
    };

    /// Reads the option at the current position; nullopt (reading nothing)
    /// where none stands.
    std::optional<OptionText> readOption() {
        Scanner ahead = in_;
        const std::string_view first = ahead.readWord();
        const std::size_t eq = first.find('=');
        OptionText option;
        if (eq == std::string_view::npos) {
            // "key = value" or "key =value": a word, then one that starts with '='.
            if (!ahead.skip(Comments::None) || ahead.peek() != '=') return std::nullopt;
            option.key = std::string(first);
            ahead.advance(1);
        } else {
            option.key = std::string(first.substr(0, eq));
            if (eq + 1 < first.size() && first[eq + 1] == '"') {  // key="a value with blanks"
                in_.advance(eq + 1);
                option.valueLoc = in_.loc();
                option.value = readQuoted("the value of " + option.key + "=");
                option.whole = option.key + "=" + option.value;
                return option;
            }
            if (eq + 1 < first.size()) {
                option.value = std::string(first.substr(eq + 1));
                option.valueLoc = {in_.loc().line, in_.loc().column + static_cast<int>(eq) + 1};
                option.whole = std::string(first);
                in_ = ahead;
                return option;
            }
        }
        // The value follows the '=' directly, or after blanks on the same
        // footing: a word that is neither a keyword nor another option.
        Scanner value = ahead;
        const bool joined = !value.atEnd() && !isBlank(value.peek());
        if (joined || (value.skip(Comments::None) && !value.keywordHere() &&
                       value.peekWord().find('=') == std::string_view::npos)) {
            option.valueLoc = value.loc();
            if (value.peek() == '"') {
                in_ = value;
                option.value = readQuoted("the value of " + option.key + "=");
                option.whole = option.key + "=" + option.value;
                return option;
            }
            option.value = std::string(value.readWord());
            ahead = value;
        } else {
            option.valueLoc = ahead.loc();
        }
        option.whole = option.key + "=" + option.value;
        in_ = ahead;
        return option;
    }

    /// Where the value of an option of the current object stands.
    [[nodiscard]] SourceLoc valueLoc(OptionKey key) const {
        const auto it = optionValueLocs_.find(key);
        return it != optionValueLocs_.end() ? it->second : SourceLoc{};
    }

    /// The knot vector and weights of a bspline/nurbs against its points,
    /// judged by the curve library's own rules (checkKnots, checkWeights),
    /// and a closed spline's distinct points.
    void checkKnotsAndWeights(const SwpObject& obj, const std::string& label) {
        const std::size_t n = obj.points.size();
        if (obj.closed) {
            std::size_t distinct = 1;
            for (std::size_t i = 1; i < n; ++i) distinct += obj.points[i] != obj.points[i - 1];
            if (n > 1 && obj.points.back() == obj.points.front()) --distinct;
            if (n >= 2 && distinct < 3)
                error(valueLoc(OptionKey::Closed), label + " is closed but has " + std::to_string(distinct) +
                                                       " distinct points; a closed spline needs at least 3");
        }
        if (obj.knotMode == KnotMode::Explicit) checkKnots(obj, label);
        if (obj.knotModeU == KnotMode::Explicit)
            checkKnotList(obj.knotsU, obj.degree, obj.countU, valueLoc(OptionKey::KnotsU), label + " (in u)");
        if (obj.knotModeV == KnotMode::Explicit)
            checkKnotList(obj.knotsV, obj.degreeV, obj.countV, valueLoc(OptionKey::KnotsV), label + " (in v)");
        checkScale(obj, label);
        if (!obj.weights.empty()) {
            const WeightCheck check = swept::checkWeights(obj.weights, n);
            const SourceLoc loc = valueLoc(OptionKey::Weights);
            if (check.error == WeightError::WrongWeightCount)
                error(loc, label + " has " + count(obj.weights.size(), "weight") + " for " + count(n, "control point") +
                               "; give one weight per point");
            else if (check.error == WeightError::BadWeight)
                error(loc, "weight " + std::to_string(check.weight + 1) + " of " + label +
                               " must be positive (a NURBS needs weights > 0)");
        }
    }

    /// The ratios of the numbers of one object that double arithmetic
    /// resolves (swept/math/number_range.h): the weights' spread, a knot
    /// range against its knots' magnitude, a curve's extent against its
    /// distance from the origin.
    void checkScale(const SwpObject& obj, const std::string& label) {
        if (!obj.weights.empty()) {
            const auto [lo, hi] = std::minmax_element(obj.weights.begin(), obj.weights.end());
            if (*lo > 0.0 && *hi / *lo > kLargestWeightRatio)
                error(valueLoc(obj.kind == ObjectKind::Conic2 ? OptionKey::W : OptionKey::Weights),
                      "the weights of " + label + " range from " + shortestText(*lo) + " to " + shortestText(*hi) +
                          ", a ratio above " + shortestText(kLargestWeightRatio) +
                          " that double arithmetic cannot follow; scale them closer together");
        }
        if (obj.knotMode == KnotMode::Explicit && !obj.knots.empty()) {
            const double range = obj.knots.back() - obj.knots.front();
            const double magnitude = std::max(std::abs(obj.knots.front()), std::abs(obj.knots.back()));
            if (range > 0.0 && range < kFinestRelativeExtent * magnitude)
                error(valueLoc(OptionKey::Knots), "the knots of " + label + " span only " + shortestText(range) +
                                                      " at a magnitude of " + shortestText(magnitude) +
                                                      ", below double precision there; shift them toward 0");
        }
        Box3 box;
        double magnitude = 0.0;
        const bool hermite = familyOf(obj.kind) == KindFamily::Hermite;
        for (std::size_t i = 0; i < obj.points.size(); ++i) {
            if (hermite && i % 2 == 1) continue;  // a tangent, not a position
            box.include(obj.points[i]);
            magnitude = std::max(magnitude, maxAbs(obj.points[i]));
        }
        if (familyOf(obj.kind) == KindFamily::Circle) {
            const Point3 c{obj.center, 0.0};
            box.include(c - Vec3(obj.radius));
            box.include(c + Vec3(obj.radius));
            magnitude = std::max(std::abs(obj.center.x), std::abs(obj.center.y)) + std::abs(obj.radius);
        }
        const double extent = box.empty() ? 0.0 : maxAbs(box.extent());
        if (extent > 0.0 && extent < kFinestRelativeExtent * magnitude)
            error(obj.loc, label + " is " + shortestText(extent) + " across at a distance of " +
                               shortestText(magnitude) + " from the origin, below double precision there (" +
                               shortestText(kFinestRelativeExtent) + " of it); move it toward the origin");
    }

    /// The library's verdict on knots=LIST (The NURBS Book §2.2), as a
    /// message at the list.
    void checkKnots(const SwpObject& obj, const std::string& label) {
        checkKnotList(obj.knots, obj.degree, obj.points.size(), valueLoc(OptionKey::Knots), label);
    }

    /// The verdict on one knot vector U of degree p for n control points
    /// (`label` names the object, and for a surface the direction).
    void checkKnotList(const std::vector<double>& U, std::size_t p, std::size_t n, SourceLoc loc,
                       const std::string& label) {
        const KnotCheck check = swept::checkKnots(static_cast<int>(p), U, n);
        // Knots closer than the tolerance count as one: say so where that
        // decides the verdict.
        const auto withinTolerance = [&](std::size_t first, std::size_t last) {
            return U[first] != U[last] ? " (knots " + std::to_string(first + 1) + " to " + std::to_string(last + 1) +
                                             " differ by less than " + shortestText(kKnotRelativeTolerance) +
                                             " of the knot range, so they count as one)"
                                       : std::string();
        };
        switch (check.error) {
            case BSplineError::None:
            case BSplineError::BadDegree:     // the DEGREE field is read within range
            case BSplineError::TooFewPoints:  // reported by the COUNT rule
                break;
            case BSplineError::WrongKnotCount:
                error(loc, label + " has " + count(U.size(), "knot") + "; degree " + std::to_string(p) + " with " +
                               count(n, "control point") + " needs " + std::to_string(n + p + 1) +
                               " (points + degree + 1)");
                break;
            case BSplineError::DecreasingKnots:  // knots= holds finite numbers only
                error(loc, "knot " + std::to_string(check.knot + 1) + " of " + label + " is smaller than knot " +
                               std::to_string(check.knot) + ": knots must not decrease");
                break;
            case BSplineError::MultiplicityTooHigh:
                error(loc, "knot value " + shortestText(U[check.knot]) + " of " + label + " is repeated " +
                               std::to_string(check.multiplicity) + " times" +
                               withinTolerance(check.knot, check.knot + check.multiplicity - 1) + "; degree " +
                               std::to_string(p) + " allows at most " + std::to_string(p + 1));
                break;
            case BSplineError::EmptyDomain:
                error(loc, label + " has an empty domain: knots " + std::to_string(p + 1) + " and " +
                               std::to_string(n + 1) + " are equal" +
                               (U.back() > U.front() ? withinTolerance(p, n) : " (all knots are equal)"));
                break;
        }
    }

    void declare(SwpObject obj) {
        if (!obj.anonymous()) {
            const auto it = names_.find(obj.name);
            if (it != names_.end()) {
                const SwpObject& first = model_.objects[it->second];
                error(obj.nameLoc, "name '" + obj.name + "' is already used by the " +
                                       std::string(keywordOf(first.kind)) + " at " + at(first.nameLoc));
            } else {
                names_.emplace(obj.name, model_.objects.size());
            }
        }
        model_.objects.push_back(std::move(obj));
    }

    /// Resolves srev/gcyl references to earlier curves (no forward references).
    void resolveReferences() {
        for (std::size_t i = 0; i < model_.objects.size() && !capped_; ++i) {
            SwpObject& obj = model_.objects[i];
            const std::string label = labelOf(obj);
            const KindFamily family = familyOf(obj.kind);
            if (family == KindFamily::Revolution || family == KindFamily::Cylinder) {
                resolvedProfile_[i] = resolve(obj.profile, i, label, "profile", true, true);
                if (family == KindFamily::Cylinder) (void)resolve(obj.sweep, i, label, "sweep", false, true);
                if (!obj.scaleCurve.name.empty()) resolveScaleCurve(obj, i, label);
                for (NameRef& hole : obj.holes)
                    if (resolve(hole, i, label, "hole", true) && !flawed(hole.object) &&
                        !curveCloses(model_.objects[hole.object]))
                        error(hole.loc, "the hole " + labelOf(model_.objects[hole.object]) + " of " + label +
                                            " ends away from where it starts; a hole must be a closed curve");
            }
            if (family == KindFamily::Lofted)
                for (NameRef& section : obj.sections) (void)resolve(section, i, label, "section", false);
            if (family == KindFamily::Extruded)
                for (NameRef& contour : obj.sections)
                    if (resolve(contour, i, label, "contour", true, true) && !flawed(contour.object) &&
                        !isFigure(model_.objects[contour.object].kind) && !curveCloses(model_.objects[contour.object]))
                        error(contour.loc, "the contour " + labelOf(model_.objects[contour.object]) + " of " + label +
                                               " ends away from where it starts; an extrusion's contours must be "
                                               "closed curves");
        }
        // caps=yes where the profile does not close: nothing to cap.
        for (const auto& [index, loc] : capsAsked_) {
            if (capped_ || index >= model_.objects.size()) break;
            const SwpObject& obj = model_.objects[index];
            if (!resolvedProfile_[index] || flawed(obj.profile.object)) continue;  // a loft, or reported already
            const SwpObject& profile = model_.objects[obj.profile.object];
            if (isFigure(profile.kind)) continue;  // its closed paths are capped, its open ones not
            if (!curveCloses(profile))
                error(loc, "caps=yes of " + labelOf(obj) + " needs a closed profile, but " + labelOf(profile) +
                               " ends away from where it starts; close it or drop caps=");
        }
    }

    /// scale=NAME: an earlier 2D curve whose control points run one way in
    /// x, so that its y is a function of its x.
    void resolveScaleCurve(SwpObject& obj, std::size_t user, const std::string& label) {
        if (!resolve(obj.scaleCurve, user, label, "scale curve", true)) return;
        const SwpObject& curve = model_.objects[obj.scaleCurve.object];
        const bool hermite = familyOf(curve.kind) == KindFamily::Hermite;
        const std::size_t stride = hermite ? 2 : 1;
        int direction = 0;
        bool oneWay = familyOf(curve.kind) != KindFamily::Circle && !curve.closed;
        for (std::size_t k = stride; oneWay && k < curve.points.size(); k += stride) {
            const double dx = curve.points[k].x - curve.points[k - stride].x;
            const int d = dx > 0.0 ? 1 : (dx < 0.0 ? -1 : 0);
            if (d == 0 || (direction != 0 && d != direction)) oneWay = false;
            direction = d;
        }
        if (!oneWay)
            error(obj.scaleCurve.loc, "the scale curve of " + label + ", " + labelOf(curve) +
                                          ", must be a graph: its points' x must strictly increase or decrease, "
                                          "so that its y is the scale at each fraction of the sweep");
    }

    /// Whether the reference now names its curve (ref.object); false after
    /// an error, or where the curve it names was abandoned on one.
    bool resolve(NameRef& ref, std::size_t user, const std::string& label, const char* role, bool mustBePlanar,
                 bool figureAllowed = false) {
        const std::string what = std::string("the ") + role + " of " + label;
        if (ref.name == ".") {
            error(ref.loc, what + " is '.', which is anonymous and cannot be referred to; give the curve a name");
            return false;
        }
        const auto it = names_.find(ref.name);
        if (it == names_.end()) {
            if (std::find(broken_.begin(), broken_.end(), ref.name) != broken_.end())
                return false;  // already reported where that curve broke
            std::string message = what + " refers to '" + ref.name + "', which is not defined";
            std::vector<std::string_view> curves;
            for (const auto& [name, index] : names_)
                if (index < user && !isSurface(model_.objects[index].kind)) curves.push_back(name);
            if (const auto suggestion = closestWord(ref.name, curves))
                message += " (did you mean '" + std::string(*suggestion) + "'?)";
            error(ref.loc, message);
            return false;
        }
        const SwpObject& target = model_.objects[it->second];
        const std::string where = at(target.nameLoc);
        if (it->second == user) {
            error(ref.loc, what + " refers to itself; it must name a curve defined before it");
            return false;
        }
        if (it->second > user) {
            error(ref.loc, what + " refers to '" + ref.name + "', which is defined only later, at " + where +
                               "; curves must be defined before the surfaces that use them");
            return false;
        }
        if (isFigure(target.kind)) {
            if (figureAllowed) {
                ref.object = it->second;
                return true;
            }
            error(ref.loc, what + " refers to '" + ref.name + "', the " + std::string(keywordOf(target.kind)) + " at " +
                               where + ", which is a figure of several paths; it must be one curve (a figure " +
                               "serves as the profile of an srev or a gcyl, the sweep of a gcyl, or the contours " +
                               "of an extrude)");
            return false;
        }
        if (isSurface(target.kind)) {
            error(ref.loc, what + " refers to '" + ref.name + "', the " + std::string(keywordOf(target.kind)) + " at " +
                               where + ", which is a surface, not a curve");
            return false;
        }
        if (mustBePlanar && !isPlanarCurve(target.kind)) {
            const std::string targetKeyword(keywordOf(target.kind));
            std::vector<std::string_view> planar;
            for (const ObjectKindInfo& row : objectKinds())
                if (isPlanarCurve(row.kind)) planar.push_back(row.keyword);
            std::string message = what + " must be a 2D curve (" + listOf(planar, "or") + "), but '" + ref.name +
                                  "' at " + where + " is a " + targetKeyword;
            bool flat = !target.points.empty();
            for (const Point3& p : target.points) flat = flat && p.z == 0.0;
            const ObjectKindInfo* twin = nullptr;
            for (const ObjectKindInfo& row : objectKinds())
                if (row.family == familyOf(target.kind) && isPlanarCurve(row.kind)) twin = &row;
            if (flat && twin) message += " (all its z are 0: write it as a " + std::string(twin->keyword) + ")";
            error(ref.loc, message);
            return false;
        }
        ref.object = it->second;
        return true;
    }

    Scanner in_;
    std::string_view file_;
    ParseResult result_;
    SwpModel model_;
    std::map<std::string, std::size_t, std::less<>> names_;
    std::string pendingName_;  ///< name of the object being parsed
    /// Where the value of each option of the current object stands.
    std::map<OptionKey, SourceLoc> optionValueLocs_;
    std::vector<std::string> broken_;  ///< names of objects abandoned on an error
    /// Objects (by index) that had errors of their own.
    std::vector<std::size_t> flawed_;
    /// Surfaces (by index) whose profile= resolved to a 2D curve.
    std::map<std::size_t, bool> resolvedProfile_;
    /// Objects (by index) where caps=yes was written, and where.
    std::vector<std::pair<std::size_t, SourceLoc>> capsAsked_;
    bool capped_ = false;                   ///< kMaxParseErrors reached
    std::size_t suppressedWarnings_ = 0;    ///< warnings past kMaxParseWarnings
    std::size_t suppressedExtensions_ = 0;  ///< extension notes past kMaxParseWarnings
    SourceLoc firstSuppressed_;
};

}  // namespace

ParseResult parseSwp(std::string_view text, std::string_view fileName) { return Parser(text, fileName).run(); }

}  // namespace swept
