#include "model_pipeline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "swept/curve/chain_analysis.h"
#include "swept/io/obj.h"
#include "swept/io/svg.h"
#include "swept/mesh/check.h"
#include "swept/scene/object_kinds.h"
#include "swept/scene/swp_format.h"

namespace swept::fuzz {

namespace {

/// Most problems kept per model: the first few say what broke.
constexpr std::size_t kMaxProblems = 8;

/// Collects the non-finite numbers of one model's outputs.
class FiniteCheck {
public:
    explicit FiniteCheck(std::vector<std::string>& problems) : problems_(problems) {}

    void number(double v, const SwpObject& o, const char* what) {
        if (!std::isfinite(v))
            add(labelOf(o) + " (line " + std::to_string(o.loc.line) + "): " + what + " is " + std::to_string(v));
    }
    void vector(const Vec3& v, const SwpObject& o, const char* what) {
        for (int k = 0; k < 3; ++k) number(v[k], o, what);
    }
    void count(std::size_t n, const SwpObject& o, const char* what) {
        if (n > 0) add(labelOf(o) + " (line " + std::to_string(o.loc.line) + "): " + std::to_string(n) + " " + what);
    }
    void add(std::string problem) {
        if (problems_.size() < kMaxProblems) problems_.push_back(std::move(problem));
    }

private:
    std::vector<std::string>& problems_;
};

bool startsWith(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

/// Occurrences of "nan" or "inf", ignoring case, in `s`.
std::size_t nonFiniteWords(std::string_view s) {
    std::size_t n = 0;
    for (std::size_t i = 0; i + 3 <= s.size(); ++i) {
        const char a = lower(s[i]);
        if (a != 'n' && a != 'i') continue;
        const char b = lower(s[i + 1]), c = lower(s[i + 2]);
        if ((a == 'n' && b == 'a' && c == 'n') || (a == 'i' && b == 'n' && c == 'f')) {
            ++n;
            i += 2;
        }
    }
    return n;
}

/// The words of one line, split at blanks.
std::vector<std::string_view> words(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

/// Lines of text, without their line ends.
template <class F>
void forEachLine(std::string_view text, F&& f) {
    std::size_t pos = 0;
    while (pos < text.size()) {
        const std::size_t end = std::min(text.find('\n', pos), text.size());
        f(text.substr(pos, end - pos));
        pos = end + 1;
    }
}

/// The byte length of each line of the text, for checking columns.
std::vector<std::size_t> lineLengths(std::string_view text) {
    std::vector<std::size_t> out;
    std::size_t pos = 0;
    while (true) {
        const std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) {
            out.push_back(text.size() - pos);
            return out;
        }
        out.push_back(end - pos);
        pos = end + 1;
    }
}

/// Each diagnostic names the model and a place inside its text (a column
/// one past the end of a line is where something missing was expected).
void checkPlaces(std::string_view text, const std::vector<Diagnostic>& list, const char* kind,
                 std::vector<std::string>& problems) {
    const std::vector<std::size_t> lengths = lineLengths(text);
    for (const Diagnostic& d : list) {
        const auto line = static_cast<std::size_t>(d.loc.line);
        std::string problem;
        if (d.file != kModelName)
            problem = "names the file '" + d.file + "'";
        else if (d.message.empty())
            problem = "has no message";
        else if (d.loc.line < 1 || line > lengths.size())
            problem = "is on line " + std::to_string(d.loc.line) + " of " + std::to_string(lengths.size());
        else if (d.loc.column < 1 || static_cast<std::size_t>(d.loc.column) > lengths[line - 1] + 1)
            problem = "is at column " + std::to_string(d.loc.column) + " of a line of " +
                      std::to_string(lengths[line - 1]) + " bytes";
        if (!problem.empty() && problems.size() < kMaxProblems)
            problems.push_back(std::string(kind) + " '" + formatDiagnostic(d) + "' " + problem);
    }
}

/// What `swept info` prints about one curve (apps/swept/cmd_info.cpp).
void measureCurve(const SwpObject& o, const BuildOptions& options, FiniteCheck& check) {
    (void)describeKind(o);
    (void)sampleCountOf(o, options);
    const BezierChain chain = chainOfObject(o);
    check.number(chain.domain().lo, o, "the start of the domain");
    check.number(chain.domain().hi, o, "the end of the domain");
    for (const ChainJoint& j : analyzeJoints(chain)) {
        const JointContinuity& c = j.continuity;
        check.number(j.u, o, "a joint's parameter");
        if (c.level >= ContinuityLevel::C2) continue;
        check.number(c.gap, o, "a joint's gap");
        if (!c.regular) continue;
        check.number(c.tangentAngle, o, "a joint's tangent angle");
        check.number(c.speedRatio, o, "a joint's speed ratio");
        check.number(c.curvatureDifference, o, "a joint's curvature difference");
    }
    const Box3 box = chainBoundingBox(chain);
    // Within 1e-10 of the curve's size, as `swept info` asks.
    const double size = maxAbs(box.extent());
    check.number(chainArcLengthEstimate(chain, 1e-10 * (size > 0.0 ? size : 1.0)).length, o, "the arc length");
    check.vector(box.lo, o, "the bounding box");
    check.vector(box.hi, o, "the bounding box");
    const ChainCurvatureMax k = chainMaxCurvature(chain);
    check.number(k.u, o, "the parameter of the largest curvature");
    check.vector(k.position, o, "the point of the largest curvature");
    if (!k.cusp) {
        check.number(k.curvature, o, "the largest curvature");
        if (k.curvature > 0.0) check.number(1.0 / k.curvature, o, "the radius of the largest curvature");
    }
}

void checkSamples(const std::vector<CurveSample>& samples, const SwpObject& o, FiniteCheck& check) {
    for (const CurveSample& s : samples) {
        check.number(s.u, o, "a sample's parameter");
        check.vector(s.position, o, "a sample's position");
        check.vector(s.tangent, o, "a sample's tangent");
    }
}

/// What `swept sample` prints: frames of the curve on its own, or as the
/// sweep of a gcyl (with its frames= and up=).
void checkFrames(const SampledCurve& curve, const SwpObject& o, FiniteCheck& check) {
    checkSamples(curve.samples, o, check);
    for (const Frame& f : curve.frames) {
        check.vector(f.origin, o, "a frame's origin");
        check.vector(f.tangent, o, "a frame's tangent");
        check.vector(f.normal, o, "a frame's normal");
        check.vector(f.binormal, o, "a frame's binormal");
    }
}

/// What `swept build` and `swept check` do with a surface: build it, check
/// and judge the mesh, explain a failure, write its OBJ (here to memory).
void buildAndWrite(const SwpModel& model, std::size_t index, const BuildOptions& options, FiniteCheck& check) {
    const SwpObject& s = model.objects[index];
    const SurfaceMesh<float> surface = buildSurface<float>(model, index, options);
    const MeshCheck mesh = checkMesh(surface.mesh);
    check.number(mesh.area, s, "the mesh's area");
    check.number(mesh.signedVolume, s, "the mesh's volume");
    if (!judge(mesh, surface.closed).ok) (void)explainSurface(model, index, options, mesh);

    std::ostringstream text;
    ObjWriter writer(text, options.convention == Convention::Mit6837 ? ObjFlavor::Mit6837 : ObjFlavor::Swept);
    writer.comment("swept: " + labelOf(s) + " from " + std::string(kModelName));
    writer.write(surface.mesh, s.anonymous() ? std::string_view{} : std::string_view(s.name));
    if (!writer.finish()) check.add(labelOf(s) + ": writing its OBJ text to memory failed");
    check.count(nonFiniteInObj(text.str()), s, "non-finite numbers in its OBJ text");
}

/// What `swept svg --controls --samples` draws: every 2D curve.
void writeSvgOfCurves(const SwpModel& model, const BuildOptions& options, std::vector<std::string>& problems) {
    std::vector<SvgCurve> curves;
    for (std::size_t i = 0; i < model.objects.size(); ++i)
        if (isPlanarCurve(model.objects[i].kind)) curves.push_back(svgCurveOf(model, i, true, options));
    if (curves.empty()) return;
    SvgOptions svg;
    svg.controls = true;
    svg.samples = true;
    // The tolerance and the bound of `swept svg`.
    std::vector<BezierChain> chains;
    for (const SvgCurve& c : curves) chains.push_back(c.chain);
    svg.tolerance = options.tolerance ? *options.tolerance : svgDefaultTolerance(chains, svg);
    if (svgSegmentBound(chains, svg.tolerance) > kMaxSvgSegments) return;
    const std::size_t bad = nonFiniteInSvg(writeSvg(curves, svg));
    if (bad > 0 && problems.size() < kMaxProblems)
        problems.push_back(std::to_string(bad) + " non-finite numbers in the SVG text");
}

}  // namespace

BuildOptions optionsOfText(std::string_view text, const PipelineLimits& limits) {
    BuildOptions options;
    options.maxMemoryBytes = limits.objectBytes;
    forEachLine(text, [&](std::string_view line) {
        if (!startsWith(line, "# options:")) return;
        const std::vector<std::string_view> w = words(line.substr(10));
        for (std::size_t i = 0; i + 1 < w.size(); ++i) {
            if (w[i] == "--compat" && w[i + 1] == "mit6837") options.convention = Convention::Mit6837;
            if (w[i] == "--frames")
                if (const auto mode = parseFrameMode(w[i + 1])) options.frames = mode;
            if (w[i] == "--tolerance") {
                const std::string value(w[i + 1]);
                char* stop = nullptr;
                const double t = std::strtod(value.c_str(), &stop);
                if (stop == value.c_str() + value.size() && std::isfinite(t) && t > 0.0) options.tolerance = t;
            }
        }
    });
    return options;
}

void checkParse(std::string_view text, const ParseResult& parsed, std::vector<std::string>& problems) {
    auto problem = [&](std::string p) {
        if (problems.size() < kMaxProblems) problems.push_back(std::move(p));
    };
    if (parsed.model.has_value() == !parsed.errors.empty())
        problem(parsed.model ? "a model and errors" : "neither a model nor an error");
    if (parsed.errors.size() > kMaxParseErrors + 1)
        problem(std::to_string(parsed.errors.size()) + " errors, more than the cap of " +
                std::to_string(kMaxParseErrors));
    checkPlaces(text, parsed.errors, "error", problems);
    checkPlaces(text, parsed.warnings, "warning", problems);
    checkPlaces(text, parsed.extensions, "note", problems);
    if (!parsed.model) return;

    // parseSwp(formatSwp(m)) gives m again: the canonical text reads back
    // and formats to itself.
    const std::string canonical = formatSwp(*parsed.model);
    const ParseResult again = parseSwp(canonical, kModelName);
    if (!again.model) {
        problem("its formatSwp text does not parse: " +
                (again.errors.empty() ? std::string("no error") : formatDiagnostic(again.errors.front())));
        return;
    }
    if (again.model->objects.size() != parsed.model->objects.size() || formatSwp(*again.model) != canonical)
        problem("its formatSwp text reads back as a different model");
}

PipelineReport runPipeline(std::string_view text, const PipelineLimits& limits) {
    PipelineReport report;
    const BuildOptions options = optionsOfText(text, limits);
    ParseResult parsed = parseSwp(text, kModelName);
    checkParse(text, parsed, report.problems);
    if (!parsed.model) {
        report.errors = std::move(parsed.errors);
        return report;
    }
    const SwpModel& model = *parsed.model;
    report.errors = checkMemoryBudget(model, std::string(kModelName), options);
    checkPlaces(text, report.errors, "budget error", report.problems);
    if (!report.errors.empty()) return report;
    report.accepted = true;

    FiniteCheck check(report.problems);
    for (const SwpObject& o : model.objects)
        if (isCurve(o.kind)) measureCurve(o, options, check);

    std::uint64_t total = 0;
    for (std::size_t i = 0; i < model.objects.size(); ++i) total += estimatedBytes(model, i, options);
    if (total > limits.totalBytes) {
        report.overTotalBudget = true;
        return report;
    }
    for (std::size_t i = 0; i < model.objects.size(); ++i) {
        const SwpObject& o = model.objects[i];
        if (isCurve(o.kind)) {
            checkFrames(sampleCurve(model, i, options), o, check);
            if (options.tolerance) {
                // `swept flatten`: one step per piece, the rest by distance.
                SwpObject byDistance = o;
                byDistance.steps = 1;
                checkSamples(sampleObject(byDistance, options), o, check);
            }
        } else if (isSurface(o.kind)) {
            // A figure's paths (text, svg) are read from files, which the
            // pipeline does not read: a surface over one builds from none.
            if (o.kind == ObjectKind::Gcyl && !isFigure(model.objects[o.sweep.object].kind))
                checkFrames(sampleCurve(model, o.sweep.object, options, &o), o, check);
            buildAndWrite(model, i, options, check);
        }
    }
    writeSvgOfCurves(model, options, report.problems);
    return report;
}

int fuzzOneInput(const char* target, const std::uint8_t* data, std::size_t size,
                 std::vector<std::string> (*check)(std::string_view text)) {
    if (size > kMaxInputBytes) return -1;
    const std::vector<std::string> problems = check(std::string_view(reinterpret_cast<const char*>(data), size));
    if (problems.empty()) return 0;
    for (const std::string& p : problems) std::fprintf(stderr, "%s: %s\n", target, p.c_str());
    __builtin_trap();
}

std::size_t nonFiniteInObj(std::string_view obj) {
    std::size_t n = 0;
    forEachLine(obj, [&](std::string_view line) {
        if (!startsWith(line, "o ") && !startsWith(line, "#")) n += nonFiniteWords(line);
    });
    return n;
}

std::size_t nonFiniteInSvg(std::string_view svg) {
    // The attributes that hold a curve's name, escaped (id) or as written
    // (data-name): a curve may be called "nan".
    constexpr std::string_view kNames[] = {" id=\"", " data-name=\""};
    std::size_t n = 0;
    std::size_t pos = 0;
    while (true) {
        std::size_t at = std::string_view::npos, length = 0;
        for (const std::string_view marker : kNames) {
            const std::size_t found = svg.find(marker, pos);
            if (found < at) at = found, length = marker.size();
        }
        n += nonFiniteWords(svg.substr(pos, at == std::string_view::npos ? std::string_view::npos : at - pos));
        if (at == std::string_view::npos) return n;
        const std::size_t close = svg.find('"', at + length);
        if (close == std::string_view::npos) return n;
        pos = close + 1;
    }
}

}  // namespace swept::fuzz
