// swept info: what each curve of a model is, and its measures.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

#include "model_input.h"
#include "swept/curve/chain_analysis.h"
#include "swept/io/printable.h"
#include "swept/sampling/chain_sampling.h"
#include "swept/scene/object_kinds.h"

namespace swept::cli {

namespace {

struct InfoArgs {
    ModelArgs model;
    std::string curve;  ///< "" for every curve
};

/// 10 significant digits: for measures people read.
std::string readable(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

std::string pointText(const Point3& p, bool planar) {
    std::string s = "(" + readable(p.x) + ", " + readable(p.y);
    if (!planar) s += ", " + readable(p.z);
    return s + ")";
}

void reportJoints(const std::vector<ChainJoint>& joints, std::ostream& out) {
    if (joints.empty()) {
        out << "  joints: none (one piece)\n";
        return;
    }
    std::map<ContinuityLevel, std::size_t> counts;
    for (const ChainJoint& j : joints) ++counts[j.continuity.level];
    out << "  joints: " << joints.size();
    for (const auto& [level, n] : counts) out << ", " << n << " " << nameOf(level);
    out << " (tolerance " << kDefaultContinuityTolerance << ", relative)\n";
    for (const ChainJoint& j : joints) {
        const JointContinuity& c = j.continuity;
        out << "    u = " << readable(j.u) << (j.closing ? " (closing)" : "") << ": " << nameOf(c.level);
        if (c.level < ContinuityLevel::C2) {
            out << " (gap " << readable(c.gap);
            if (c.regular)
                out << ", tangent angle " << readable(c.tangentAngle * 180.0 / M_PI) << " deg, speed ratio "
                    << readable(c.speedRatio) << ", curvature difference " << readable(c.curvatureDifference);
            else
                out << ", a side stands still";
            out << ")";
        }
        out << '\n';
    }
}

/// A figure: where it comes from, its paths, its pieces by degree, its box.
void describeFigure(const SwpObject& o, const BuildOptions& options, std::ostream& out) {
    out << labelOf(o) << " (line " << o.loc.line << "): " << describeKind(o) << '\n';
    if (o.kind == ObjectKind::Text)
        out << "  font " << printableText(o.fontFile) << ", " << o.glyphs << (o.glyphs == 1 ? " glyph" : " glyphs")
            << " at size " << readable(o.size) << '\n';
    else
        out << "  file " << printableText(o.file) << (o.id.empty() ? "" : ", element '" + printableText(o.id) + "'")
            << '\n';
    std::size_t closed = 0;
    std::array<std::size_t, 4> byDegree{};
    std::size_t higher = 0, rational = 0;
    Box3 box;
    for (const FigurePath& path : o.figure.paths) {
        closed += path.closed ? 1 : 0;
        for (const BezierPiece& piece : path.chain.pieces) {
            const int p = piece.degree();
            if (p >= 1 && p <= 3)
                ++byDegree[std::size_t(p)];
            else
                ++higher;
            rational += piece.rational() ? 1 : 0;
        }
        const Box3 b = chainBoundingBox(path.chain);
        if (!b.empty()) box.include(b.lo), box.include(b.hi);
    }
    const std::size_t paths = o.figure.paths.size();
    out << "  " << paths
        << (o.kind == ObjectKind::Text ? (paths == 1 ? " contour" : " contours") : (paths == 1 ? " path" : " paths"))
        << " (" << closed << " closed), fill rule " << (o.figure.rule == FillRule::EvenOdd ? "evenodd" : "nonzero")
        << '\n';
    out << "  segments: " << byDegree[1] << " lines, " << byDegree[2] << " quadratics, " << byDegree[3] << " cubics";
    if (higher > 0) out << ", " << higher << " of higher degree";
    if (rational > 0) out << " (" << rational << " rational: arcs of conics)";
    out << "; " << sampleCountOf(o, options) << " samples\n";
    if (!box.empty()) out << "  bounding box " << pointText(box.lo, true) << " to " << pointText(box.hi, true) << '\n';
}

/// One model's description; exit status.
int describeModel(const InfoArgs& args, const ModelArgs& input, std::ostream& out, std::ostream& err) {
    // What info computes per curve (its Bézier pieces, a few numbers) is
    // small beside the parsed model, which is already held: there is no
    // budget to check, and no --max-memory.
    const std::optional<Loaded> m = load(input, err);
    if (!m) return kBadInput;
    std::vector<std::size_t> curves;
    if (!args.curve.empty()) {
        const std::optional<std::size_t> figure = m->model.find(args.curve);
        const auto index =
            figure && isFigure(m->model.objects[*figure].kind) ? figure : findCurve(*m, args.curve, "info", err);
        if (!index) return kBadUsage;
        curves.push_back(*index);
    } else {
        for (std::size_t i = 0; i < m->model.objects.size(); ++i)
            if (!isSurface(m->model.objects[i].kind)) curves.push_back(i);
    }
    if (curves.empty()) {
        err << m->name << ": the model has no curves\n";
        return kBadInput;
    }
    for (std::size_t i : curves) {
        const SwpObject& o = m->model.objects[i];
        if (isFigure(o.kind)) {
            describeFigure(o, m->options, out);
            continue;
        }
        const bool planar = isPlanarCurve(o.kind);
        const BezierChain chain = chainOfObject(o);
        out << labelOf(o) << " (line " << o.loc.line << "): " << describeKind(o) << '\n';
        out << "  degree " << chain.degree() << (chain.rational() ? " (rational)" : "") << ", " << chain.pieceCount()
            << (chain.pieceCount() == 1 ? " piece" : " pieces") << ", u in [" << readable(chain.domain().lo) << ", "
            << readable(chain.domain().hi) << "], " << sampleCountOf(o, m->options) << " samples\n";
        reportJoints(analyzeJoints(chain), out);
        const Box3 box = chainBoundingBox(chain);
        // Within 1e-10 of the curve's size: the same digits at any scale.
        const double size = maxAbs(box.extent());
        const double tol = 1e-10 * (size > 0.0 ? size : 1.0);
        const ArcLengthEstimate length = chainArcLengthEstimate(chain, tol);
        if (!length.converged) {
            err << m->name << ": " << labelOf(o) << ": the arc length did not converge to " << readable(tol)
                << " within the work bound\n";
            return kBadInput;
        }
        out << "  arc length " << readable(length.length) << '\n';
        out << "  bounding box " << pointText(box.lo, planar) << " to " << pointText(box.hi, planar) << '\n';
        const ChainCurvatureMax k = chainMaxCurvature(chain);
        if (k.cusp)
            out << "  largest curvature: a cusp (the curve stops and turns back) at u = " << readable(k.u) << ", "
                << pointText(k.position, planar) << '\n';
        else
            out << "  largest curvature " << readable(k.curvature) << " (radius "
                << (k.curvature > 0.0 ? readable(1.0 / k.curvature) : std::string("infinite"))
                << ") at u = " << readable(k.u) << ", " << pointText(k.position, planar) << '\n';
    }
    return out ? kOk : kBadInput;
}

/// Every model given, one after another, each headed by its name when
/// there are several (as head(1) heads files); the worst status.
int runInfo(const InfoArgs& args, std::ostream& out, std::ostream& err) {
    int status = kOk;
    const bool several = args.model.models.size() > 1;
    for (std::size_t k = 0; k < args.model.models.size(); ++k) {
        ModelArgs input = args.model;
        input.model = args.model.models[k];
        if (several) out << (k > 0 ? "\n" : "") << "==> " << printableText(input.model) << " <==\n";
        status = std::max(status, describeModel(args, input, out, err));
    }
    return status;
}

}  // namespace

RunCommand setUpInfo(CLI::App& cmd) {
    auto args = withModelOptions<InfoArgs>(cmd, kTolerance | kSeveralModels);
    cmd.get_option("--tolerance")
        ->description(
            "count the samples (the 'samples' of each curve) as if every curve were sampled within this "
            "distance (model units), overriding tolerance= in the model; STEPS remains a minimum");
    cmd.add_option("--curve", args->curve, std::string("only this curve, in every model: ") + kCurveHelp);
    return modelCommand(args, runInfo);
}

}  // namespace swept::cli
