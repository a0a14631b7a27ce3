// swept info, flatten, svg and ease: the curve toolkit from the command line.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>

#include "commands.h"
#include "model_input.h"
#include "swept/curve/chain_analysis.h"
#include "swept/curve/easing.h"
#include "swept/io/svg.h"
#include "swept/sampling/chain_sampling.h"
#include "swept/scene/object_kinds.h"

namespace swept::cli {

namespace {

std::string shortest(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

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

}  // namespace

int runInfo(const InfoArgs& args, std::ostream& out, std::ostream& err) {
    const std::optional<Loaded> m = load(args.model, err);
    if (!m) return kBadInput;
    std::vector<std::size_t> curves;
    if (!args.curve.empty()) {
        const auto index = findCurve(*m, args.curve, "info", err);
        if (!index) return kBadUsage;
        curves.push_back(*index);
    } else {
        for (std::size_t i = 0; i < m->model.objects.size(); ++i)
            if (isCurve(m->model.objects[i].kind)) curves.push_back(i);
    }
    if (curves.empty()) {
        err << m->name << ": the model has no curves\n";
        return kBadInput;
    }
    for (std::size_t i : curves) {
        const SwpObject& o = m->model.objects[i];
        const bool planar = isPlanarCurve(o.kind);
        const BezierChain chain = chainOfObject(o);
        out << labelOf(o) << " (line " << o.loc.line << "): " << describeKind(o) << '\n';
        out << "  degree " << chain.degree() << (chain.rational() ? " (rational)" : "") << ", " << chain.pieceCount()
            << (chain.pieceCount() == 1 ? " piece" : " pieces") << ", u in [" << readable(chain.domain().lo) << ", "
            << readable(chain.domain().hi) << "], " << sampleCountOf(o, m->options) << " samples\n";
        reportJoints(analyzeJoints(chain), out);
        out << "  arc length " << readable(chainArcLength(chain, 1e-10)) << '\n';
        const ChainBox box = chainBoundingBox(chain);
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

int runFlatten(const FlattenArgs& args, std::ostream& out, std::ostream& err) {
    const std::optional<Loaded> m = load(args.model, err);
    if (!m) return kBadInput;
    const auto index = findCurve(*m, args.curve, "flatten", err);
    if (!index) return kBadUsage;
    // Purely by distance: one step per piece, as many vertices as the
    // tolerance asks for.
    SwpObject o = m->model.objects[*index];
    o.steps = 1;
    const std::vector<CurveSample> samples = sampleObject(o, m->options);
    std::string csv = "i,u,x,y,z\n";
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const CurveSample& s = samples[i];
        csv += std::to_string(i) + ',' + shortest(s.u) + ',' + shortest(s.position.x) + ',' + shortest(s.position.y) +
               ',' + shortest(s.position.z) + '\n';
    }
    if (!args.model.quiet)
        err << m->name << ": " << labelOf(o) << ": " << samples.size() - 1 << " segments within "
            << shortest(*m->options.tolerance) << '\n';
    return writeText(csv, args.output, args.model.quiet, out, err);
}

int runSvg(const SvgArgs& args, std::ostream& out, std::ostream& err) {
    const std::optional<Loaded> m = load(args.model, err);
    if (!m) return kBadInput;
    std::vector<std::size_t> chosen;
    for (const std::string& spec : args.curves) {
        const auto index = findCurve(*m, spec, "svg", err);
        if (!index) return kBadUsage;
        if (!isPlanarCurve(m->model.objects[*index].kind)) {
            err << "swept svg: " << labelOf(m->model.objects[*index]) << " is a 3D curve; SVG draws the 2D ones\n";
            return kBadUsage;
        }
        chosen.push_back(*index);
    }
    if (args.curves.empty())
        for (std::size_t i = 0; i < m->model.objects.size(); ++i)
            if (isPlanarCurve(m->model.objects[i].kind)) chosen.push_back(i);
    if (chosen.empty()) {
        err << m->name << ": the model has no 2D curves to draw; nothing written\n";
        return kBadInput;
    }
    std::vector<SvgCurve> curves;
    for (std::size_t i : chosen) {
        const SwpObject& o = m->model.objects[i];
        SvgCurve c;
        c.name = o.anonymous() ? "curve-" + std::to_string(i + 1) : o.name;
        c.chain = chainOfObject(o);
        if (familyOf(o.kind) == KindFamily::Hermite) {
            for (std::size_t k = 0; k < o.points.size(); k += 2) c.controlPolygon.push_back(o.points[k]);
        } else if (familyOf(o.kind) != KindFamily::Circle) {
            c.controlPolygon = o.points;
        }
        if (args.samples)
            for (const CurveSample& s : sampleObject(o, m->options)) c.samples.push_back(s.position);
        curves.push_back(std::move(c));
    }
    SvgOptions options;
    options.controls = args.controls;
    options.samples = args.samples;
    if (m->options.tolerance) options.tolerance = *m->options.tolerance;
    return writeText(writeSvg(curves, options), args.output, args.model.quiet, out, err);
}

int runEase(const EaseArgs& args, std::ostream& out, std::ostream& err) {
    std::optional<CubicBezierEasing> easing = presetEasing(args.values.front());
    std::size_t first = 1;
    auto number = [&](const std::string& text, double& v) {
        const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
        return r.ec == std::errc() && r.ptr == text.data() + text.size() && std::isfinite(v);
    };
    if (!easing) {
        double c[4];
        if (args.values.size() < 4) {
            err << "swept ease: expected X1 Y1 X2 Y2 or a preset (ease, ease-in, ease-out, ease-in-out, linear), "
                   "found '"
                << args.values.front() << "'\n";
            return kBadUsage;
        }
        for (int k = 0; k < 4; ++k)
            if (!number(args.values[static_cast<std::size_t>(k)], c[k])) {
                err << "swept ease: '" << args.values[static_cast<std::size_t>(k)] << "' is not a number\n";
                return kBadUsage;
            }
        easing = makeCubicBezierEasing(c[0], c[1], c[2], c[3]);
        if (!easing) {
            err << "swept ease: x1 and x2 must lie in [0, 1] (CSS cubic-bezier), found " << args.values[0] << " and "
                << args.values[2] << '\n';
            return kBadUsage;
        }
        first = 4;
    }
    std::vector<double> xs;
    for (std::size_t k = first; k < args.values.size(); ++k) {
        double x = 0.0;
        if (!number(args.values[k], x)) {
            err << "swept ease: x value '" << args.values[k] << "' is not a number\n";
            return kBadUsage;
        }
        xs.push_back(x);
    }
    if (xs.empty())
        for (int i = 0; i < args.samples; ++i) xs.push_back(static_cast<double>(i) / (args.samples - 1));
    std::string text = "x,y\n";
    for (double x : xs) text += shortest(x) + ',' + shortest(easing->y(x)) + '\n';
    out << text;
    return out ? kOk : kBadInput;
}

}  // namespace swept::cli
