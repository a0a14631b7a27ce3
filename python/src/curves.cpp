// swept.Curve and its kinds: construction from NumPy arrays, evaluation at
// arrays of parameters, frames, arc length, nearest points, curvature,
// continuity, boxes, split, degree elevation and flattening; swept.Easing.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "arrays.h"
#include "module.h"
#include "swept/curve/arc_length.h"
#include "swept/curve/batch.h"
#include "swept/curve/bezier_curve.h"
#include "swept/curve/chain_analysis.h"
#include "swept/curve/continuity.h"
#include "swept/curve/differential.h"
#include "swept/curve/easing.h"
#include "swept/curve/nearest.h"
#include "swept/frame/course_frames.h"
#include "swept/frame/frenet.h"
#include "swept/frame/rotation_minimizing.h"
#include "swept/math/number_text.h"
#include "swept/scene/object_kinds.h"
#include "swept/scene/swp_format.h"

namespace swept::python {

namespace {

/// Parameters from Python: a scalar or an array of any shape.
struct Params {
    Doubles values;
    bool scalar = false;
    std::vector<py::ssize_t> shape;  ///< of the array (empty for a scalar)
};

Params paramsOf(py::handle t, const char* what) {
    Params p;
    p.values = realArray(t, what);
    p.scalar = p.values.ndim() == 0;
    for (py::ssize_t k = 0; k < p.values.ndim(); ++k) p.shape.push_back(p.values.shape(k));
    return p;
}

std::string numberText(double v) { return shortestText(v); }

/// ValueError unless every parameter lies in the curve's domain.
void checkDomain(const Params& p, const Interval& d, const char* what) {
    const double* u = p.values.data();
    for (py::ssize_t i = 0; i < p.values.size(); ++i)
        if (!(u[i] >= d.lo && u[i] <= d.hi))
            throw py::value_error(std::string(what) + (p.scalar ? "" : "[" + std::to_string(i) + "]") + " = " +
                                  numberText(u[i]) + " is outside the curve's domain [" + numberText(d.lo) + ", " +
                                  numberText(d.hi) + "]");
}

Interval domainOfHandle(const CurveHandle& c) {
    return std::visit([](const auto& e) { return domainOf(e); }, c.exact);
}

/// Most samples a call samples a curve at: 2^27 (8 GiB of samples and
/// frames); a MemoryError, before anything is allocated, above it.
constexpr std::uint64_t kMaxSamples = std::uint64_t(1) << 27;

void checkSampleCount(const SwpObject& o, const BuildOptions& options) {
    const std::uint64_t count = sampleCountOf(o, options);
    if (count > kMaxSamples) {
        PyErr_SetString(PyExc_MemoryError,
                        (labelOf(o) + " would take " + std::to_string(count) + " samples, more than the " +
                         std::to_string(kMaxSamples) + " a call may take; lower steps or raise the tolerance")
                            .c_str());
        throw py::error_already_set();
    }
}

/// (t, points) of an object sampled as a model samples it, without the GIL.
py::tuple samplesOf(const SwpObject& o, const BuildOptions& options, int dims) {
    checkSampleCount(o, options);
    std::vector<CurveSample> samples;
    {
        py::gil_scoped_release release;
        samples = sampleObject(o, options);
    }
    py::array_t<double> u(static_cast<py::ssize_t>(samples.size()));
    std::vector<Point3> points;
    points.reserve(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
        u.mutable_data()[i] = samples[i].u;
        points.push_back(samples[i].position);
    }
    return py::make_tuple(u, pointsOut(points, dims));
}

/// Large batches run without the GIL.
constexpr py::ssize_t kReleaseGilAbove = 4096;

/// The shape of a result: the parameters' shape, then `tail`.
std::vector<py::ssize_t> withTail(std::vector<py::ssize_t> head, std::initializer_list<py::ssize_t> tail) {
    head.insert(head.end(), tail.begin(), tail.end());
    return head;
}

/// `out` as the array a result is written into: float64, C-contiguous,
/// writable and of exactly `shape`; TypeError or ValueError otherwise.
py::array outputArray(py::handle out, const std::vector<py::ssize_t>& shape) {
    if (!py::isinstance<py::array>(out)) throw py::type_error("out must be a NumPy array");
    py::array a = py::reinterpret_borrow<py::array>(out);
    if (!a.dtype().is(py::dtype::of<double>()))
        throw py::type_error("out must be float64, not " + std::string(py::str(a.dtype())));
    if (!(a.flags() & py::array::c_style)) throw py::value_error("out must be C-contiguous");
    if (!a.writeable()) throw py::value_error("out must be writable");
    bool same = a.ndim() == static_cast<py::ssize_t>(shape.size());
    for (std::size_t k = 0; same && k < shape.size(); ++k) same = a.shape(static_cast<py::ssize_t>(k)) == shape[k];
    if (!same) {
        std::string want = "(";
        for (std::size_t k = 0; k < shape.size(); ++k) want += (k ? ", " : "") + std::to_string(shape[k]);
        throw py::value_error("out must have shape " + want + (shape.size() == 1 ? ",)" : ")") + ", not " +
                              shapeText(a).substr(6));
    }
    return a;
}

py::array evaluate(const CurveHandle& c, py::handle t, int derivatives, py::handle into = py::none()) {
    if (derivatives < 0 || derivatives > 2)
        throw py::value_error("derivatives must be 0, 1 or 2, not " + std::to_string(derivatives));
    const Params p = paramsOf(t, "t");
    checkDomain(p, domainOfHandle(c), "t");
    std::vector<py::ssize_t> shape = withTail(p.shape, {c.dims});
    if (derivatives > 0) shape.insert(shape.begin(), derivatives + 1);
    py::array out = into.is_none() ? py::array(py::array_t<double>(shape)) : outputArray(into, shape);
    if (!into.is_none() && py::module_::import("numpy").attr("may_share_memory")(out, p.values).cast<bool>())
        throw py::value_error("out must not share memory with t");
    const Span<const double> u(p.values.data(), static_cast<std::size_t>(p.values.size()));
    double* data = static_cast<double*>(out.mutable_data());
    auto run = [&] { std::visit([&](const auto& e) { evaluateBatch(e, u, derivatives, c.dims, data); }, c.exact); };
    if (p.values.size() > kReleaseGilAbove) {
        py::gil_scoped_release release;
        run();
    } else {
        run();
    }
    return out;
}

/// A sample at u with its exact derivatives; the tangent from d1, or where
/// d1 vanishes from d2 (a cusp's direction), else the previous tangent.
CurveSample sampleAt(const CurveHandle& c, double u, const Vec3& previous) {
    CurveSample s;
    s.u = u;
    std::visit(
        [&](const auto& e) {
            s.position = evalAt(e, u);
            s.d1 = derivativeAt(e, u);
            s.d2 = secondDerivativeAt(e, u);
        },
        c.exact);
    const double l1 = glm::length(s.d1), l2 = glm::length(s.d2);
    s.tangent = l1 > 0.0 ? s.d1 / l1 : (l2 > 0.0 ? s.d2 / l2 : previous);
    s.tangentIn = s.tangent;
    return s;
}

/// Frames: origin, tangent, normal and binormal per parameter.
struct FramesResult {
    py::array_t<double> parameters, origins, tangents, normals, binormals;
    std::string kind;
};

py::array_t<double> vectorsOut(const std::vector<Frame>& frames, Vec3 Frame::*member, bool origin) {
    py::array_t<double> out(std::vector<py::ssize_t>{static_cast<py::ssize_t>(frames.size()), 3});
    double* p = out.mutable_data();
    for (const Frame& f : frames) {
        const Vec3 v = origin ? Vec3(f.origin) : f.*member;
        *p++ = v.x;
        *p++ = v.y;
        *p++ = v.z;
    }
    return out;
}

FramesResult framesOf(const CurveHandle& c, py::handle t, const std::string& kind, py::handle up) {
    std::optional<FrameMode> mode = parseFrameMode(kind);
    if (kind == "course") mode = FrameMode::Mit;
    if (!mode) throw py::value_error("kind must be 'rmf', 'frenet' or 'mit' (the course's rule), not '" + kind + "'");
    std::optional<Vec3> upVector;
    if (!up.is_none()) {
        int dims = 3;
        const Point3 v = onePoint(up, "up", dims);
        if (glm::length(v) == 0.0) throw py::value_error("up must not be the zero vector");
        upVector = Vec3(v);
    }
    std::vector<CurveSample> samples;
    if (t.is_none()) {
        SwpModel model;
        model.objects.push_back(c.object);
        BuildOptions options;
        checkSampleCount(c.object, options);
        SampledCurve sampled = sampleCurve(model, 0, options);
        samples = std::move(sampled.samples);
    } else {
        const Params p = paramsOf(t, "t");
        if (p.values.ndim() != 1) throw py::value_error("t must be a 1-D array of parameters");
        if (p.values.size() < 1) throw py::value_error("t must hold at least one parameter");
        checkDomain(p, domainOfHandle(c), "t");
        const double* u = p.values.data();
        for (py::ssize_t i = 1; i < p.values.size(); ++i)
            if (!(u[i] > u[i - 1]))
                throw py::value_error("t must increase: t[" + std::to_string(i) + "] = " + numberText(u[i]) +
                                      " follows " + numberText(u[i - 1]));
        Vec3 previous{1.0, 0.0, 0.0};
        for (py::ssize_t i = 0; i < p.values.size(); ++i) {
            samples.push_back(sampleAt(c, u[i], previous));
            previous = samples.back().tangent;
        }
    }
    std::vector<Frame> frames;
    if (*mode == FrameMode::Rmf) {
        RmfParams params;
        params.initialNormal = upVector;
        frames = rotationMinimizingFrames(samples, params).frames;
    } else if (*mode == FrameMode::Frenet) {
        frames = frenetFrames(samples, upVector).frames;
    } else {
        CourseFrameParams params;
        params.initialNormal = upVector;
        frames = courseFrames(samples, params).frames;
    }
    FramesResult r;
    r.kind = std::string(nameOf(*mode));
    r.parameters = py::array_t<double>(static_cast<py::ssize_t>(samples.size()));
    for (std::size_t i = 0; i < samples.size(); ++i) r.parameters.mutable_data()[i] = samples[i].u;
    r.origins = vectorsOut(frames, &Frame::tangent, true);
    r.tangents = vectorsOut(frames, &Frame::tangent, false);
    r.normals = vectorsOut(frames, &Frame::normal, false);
    r.binormals = vectorsOut(frames, &Frame::binormal, false);
    return r;
}

// ---- Arc length on the Bézier pieces, each integrated on its own ----

double lengthBetween(const CurveHandle& c, double t0, double t1, double tol) {
    const BezierChain& chain = c.chain;
    double total = 0.0;
    for (std::size_t k = 0; k < chain.pieceCount(); ++k) {
        const double a = std::max(t0, chain.breaks[k]), b = std::min(t1, chain.breaks[k + 1]);
        if (b > a) total += arcLength(chain, a, b, tol / static_cast<double>(chain.pieceCount()));
    }
    return total;
}

void checkTolerance(double tol, const char* what = "tolerance") {
    if (!(tol > 0.0) || !std::isfinite(tol)) throw py::value_error(std::string(what) + " must be a positive number");
}

/// The parameter where the arc length from the start is s, within tol of
/// it: the piece holding s, then Newton steps on s(t) kept in the piece's
/// bracket (bisection where a step leaves it).
double parameterAtLength(const CurveHandle& c, const std::vector<double>& cumulative, double s, double tol) {
    const BezierChain& chain = c.chain;
    std::size_t k =
        static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), s) - cumulative.begin());
    k = k == 0 ? 0 : std::min(k - 1, chain.pieceCount() - 1);
    double lo = chain.breaks[k], hi = chain.breaks[k + 1];
    const double target = s - cumulative[k];
    const double pieceLength = cumulative[k + 1] - cumulative[k];
    if (pieceLength <= 0.0) return lo;
    double t = lo + (hi - lo) * std::clamp(target / pieceLength, 0.0, 1.0);
    for (int iteration = 0; iteration < 100; ++iteration) {
        const double f = arcLength(chain, chain.breaks[k], t, tol * 1e-3) - target;
        if (std::abs(f) <= tol) break;
        if (f > 0.0)
            hi = t;
        else
            lo = t;
        const double speed = glm::length(derivativeAt(chain, t));
        double next = speed > 0.0 ? t - f / speed : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (next == t) break;
        t = next;
    }
    return t;
}

std::vector<double> pieceLengths(const CurveHandle& c, double tol) {
    std::vector<double> cumulative{0.0};
    for (std::size_t k = 0; k < c.chain.pieceCount(); ++k)
        cumulative.push_back(cumulative.back() + lengthBetween(c, c.chain.breaks[k], c.chain.breaks[k + 1], tol));
    return cumulative;
}

// ---- Split and degree elevation on the Bézier pieces ----

/// A piece in homogeneous coordinates (w P, w); weight 1 for a polynomial one.
std::vector<glm::dvec4> homogeneous(const BezierPiece& piece) {
    std::vector<glm::dvec4> h;
    for (std::size_t i = 0; i < piece.cp.size(); ++i) {
        const double w = piece.rational() ? piece.weights[i] : 1.0;
        h.emplace_back(w * piece.cp[i], w);
    }
    return h;
}

BezierPiece fromHomogeneous(const std::vector<glm::dvec4>& h, bool rational) {
    BezierPiece piece;
    for (const glm::dvec4& q : h) {
        piece.cp.push_back(Point3(q) / q.w);
        if (rational) piece.weights.push_back(q.w);
    }
    return piece;
}

std::shared_ptr<CurveHandle> curveLike(const BezierChain& chain, const CurveHandle& like) {
    return curveOfChain(chain, like.object, like.dims);
}

std::pair<std::shared_ptr<CurveHandle>, std::shared_ptr<CurveHandle>> split(const CurveHandle& c, double u) {
    const Interval d = domainOfHandle(c);
    if (!(u > d.lo && u < d.hi))
        throw py::value_error("t = " + numberText(u) + " must lie inside the domain (" + numberText(d.lo) + ", " +
                              numberText(d.hi) + ")");
    const BezierChain& chain = c.chain;
    const ChainParam at = locate(chain, u);
    BezierChain left, right;
    for (std::size_t k = 0; k < at.piece; ++k) {
        left.pieces.push_back(chain.pieces[k]);
        left.breaks.push_back(chain.breaks[k]);
    }
    if (at.t > 0.0) {
        // de Casteljau subdivision (bezier_curve.h's splitAt) of the homogeneous points.
        const auto [l, r] = splitAt(BezierCurve<glm::dvec4>{homogeneous(chain.pieces[at.piece])}, at.t);
        const bool rational = chain.pieces[at.piece].rational();
        left.pieces.push_back(fromHomogeneous(l.cp, rational));
        left.breaks.push_back(chain.breaks[at.piece]);
        right.pieces.push_back(fromHomogeneous(r.cp, rational));
        right.breaks.push_back(u);
    } else {
        right.pieces.push_back(chain.pieces[at.piece]);
        right.breaks.push_back(u);
    }
    left.breaks.push_back(u);
    for (std::size_t k = at.piece + 1; k < chain.pieceCount(); ++k) {
        right.pieces.push_back(chain.pieces[k]);
        right.breaks.push_back(chain.breaks[k]);
    }
    right.breaks.push_back(chain.breaks.back());
    return {curveLike(left, c), curveLike(right, c)};
}

std::shared_ptr<CurveHandle> elevate(const CurveHandle& c, int times) {
    if (times < 0) throw py::value_error("times must be 0 or more, not " + std::to_string(times));
    if (times > kMaxBSplineDegree - c.chain.degree())
        throw py::value_error("the degree would be " + std::to_string(std::int64_t(c.chain.degree()) + times) +
                              ", above " + std::to_string(kMaxBSplineDegree) + ", the highest swept takes");
    BezierChain e = c.chain;
    for (BezierPiece& piece : e.pieces) {
        // Every piece to the highest degree, then `times` more.
        const int target = c.chain.degree() + times;
        std::vector<glm::dvec4> h = homogeneous(piece);
        BezierCurve<glm::dvec4> b{h};
        b = elevateDegree(b, target - piece.degree());
        piece = fromHomogeneous(b.cp, piece.rational());
    }
    return curveLike(e, c);
}

// ---- Construction ----

SwpObject baseObject(const std::string& name, std::uint32_t steps, const std::optional<double>& tolerance,
                     const std::optional<std::string>& frames, py::handle up) {
    checkName(name);
    SwpObject o;
    o.name = name;
    if (steps < 1) throw py::value_error("steps must be at least 1");
    o.steps = steps;
    if (tolerance) {
        checkTolerance(*tolerance);
        o.tolerance = tolerance;
    }
    if (frames) {
        o.frames = parseFrameMode(*frames);
        if (!o.frames) throw py::value_error("frames must be 'rmf', 'frenet' or 'mit', not '" + *frames + "'");
    }
    if (!up.is_none()) {
        int dims = 3;
        o.up = Vec3(onePoint(up, "up", dims));
    }
    return o;
}

ObjectKind byDims(int dims, ObjectKind two, ObjectKind three) { return dims == 2 ? two : three; }

KnotMode knotsInto(SwpObject& o, py::handle knots) {
    if (py::isinstance<py::str>(knots)) {
        const std::string mode = knots.cast<std::string>();
        if (mode == "clamped") return KnotMode::Clamped;
        if (mode == "uniform") return KnotMode::Uniform;
        if (mode == "closed") return KnotMode::Closed;
        throw py::value_error("knots must be 'clamped', 'uniform', 'closed' or an array of knots, not '" + mode + "'");
    }
    o.knots = numberList(knots, "knots", 1);
    return KnotMode::Explicit;
}

CatmullRomParam catmullParam(const std::string& name) {
    if (name == "uniform") return CatmullRomParam::Uniform;
    if (name == "chordal") return CatmullRomParam::Chordal;
    if (name == "centripetal") return CatmullRomParam::Centripetal;
    throw py::value_error("param must be 'uniform', 'chordal' or 'centripetal', not '" + name + "'");
}

std::shared_ptr<CurveHandle> checkedCurve(SwpObject o) {
    return curveOf(checkedModel({std::move(o)}, "<python>")->model.objects[0]);
}

#define SWEPT_CURVE_OPTIONS                                                              \
    py::arg("steps") = 16, py::arg("name") = "curve", py::arg("tolerance") = py::none(), \
    py::arg("frames") = py::none(), py::arg("up") = py::none()

/// A kind made from its points alone (and the options every curve takes):
/// the 2D or the 3D keyword by the points' columns.
template <class H>
void bindPointsKind(py::module_& m, const char* name, const char* doc, ObjectKind two, ObjectKind three) {
    py::class_<H, CurveHandle, std::shared_ptr<H>>(m, name, doc)
        .def(py::init([two, three](py::handle points, std::uint32_t steps, const std::string& objectName,
                                   std::optional<double> tolerance, std::optional<std::string> frames, py::handle up) {
                 SwpObject o = baseObject(objectName, steps, tolerance, frames, up);
                 int dims = 3;
                 o.points = pointArray(points, "points", dims);
                 o.kind = byDims(dims, two, three);
                 return asKind<H>(checkedCurve(std::move(o)));
             }),
             py::arg("points"), SWEPT_CURVE_OPTIONS);
}

std::string reprOf(py::object self) {
    const CurveHandle& c = self.cast<const CurveHandle&>();
    std::ostringstream s;
    const Interval d = domainOfHandle(c);
    s << "<swept." << std::string(py::str(self.get_type().attr("__name__"))) << " '" << c.object.name
      << "': " << describeKind(c.object) << ", ";
    if (c.object.kind == ObjectKind::Circ)
        s << "radius " << numberText(c.object.radius);
    else
        s << c.object.points.size() << " points";
    s << ", " << c.dims << "D, degree " << c.chain.degree() << ", domain [" << numberText(d.lo) << ", "
      << numberText(d.hi) << "]>";
    return s.str();
}

}  // namespace

std::shared_ptr<CurveHandle> curveOfChain(const BezierChain& chain, const SwpObject& like, int dims) {
    const Nurbs n = nurbsOfChain(chain);
    SwpObject o;
    o.name = like.name;
    o.steps = like.steps;
    o.tolerance = like.tolerance;
    o.frames = like.frames;
    o.up = like.up;
    o.degree = static_cast<std::uint32_t>(n.degree);
    o.points = n.points;
    o.knotMode = KnotMode::Explicit;
    o.knots = n.knots;
    const bool rational = !weightsAreEqual(n.weights) || (!n.weights.empty() && n.weights.front() != 1.0);
    if (rational) o.weights = n.weights;
    if (dims == 2)
        o.kind = rational ? ObjectKind::Nurbs2 : ObjectKind::BSpline2;
    else
        o.kind = rational ? ObjectKind::Nurbs3 : ObjectKind::BSpline3;
    return curveOf(checkedModel({o}, "<python>")->model.objects[0]);
}

std::shared_ptr<CurveHandle> curveOf(SwpObject object) {
    std::shared_ptr<CurveHandle> c;
    switch (familyOf(object.kind)) {
        case KindFamily::CourseBezier:
            c = std::make_shared<CourseBezierCurve>();
            break;
        case KindFamily::CourseBSpline:
            c = std::make_shared<CourseBSplineCurve>();
            break;
        case KindFamily::Circle:
            c = std::make_shared<CircleCurve>();
            break;
        case KindFamily::Bezier:
            c = std::make_shared<BezierCurveHandle>();
            break;
        case KindFamily::BSpline:
            c = std::make_shared<BSplineCurve>();
            break;
        case KindFamily::Nurbs:
            c = std::make_shared<NurbsCurve>();
            break;
        case KindFamily::Hermite:
            c = std::make_shared<HermiteCurve>();
            break;
        case KindFamily::CatmullRom:
            c = std::make_shared<CatmullRomCurve>();
            break;
        case KindFamily::Interpolating:
            c = std::make_shared<NaturalSplineCurve>();
            break;
        case KindFamily::Conic:
            c = std::make_shared<ConicCurve>();
            break;
        default:
            throw py::type_error("object '" + object.name + "' is not a curve");
    }
    c->dims = isPlanarCurve(object.kind) ? 2 : 3;
    const KindFamily family = familyOf(object.kind);
    c->chain = chainOfObject(object);
    if (family == KindFamily::BSpline || family == KindFamily::Nurbs) {
        Nurbs n = nurbsOfObject(object);
        if (weightsAreEqual(n.weights) && (n.weights.empty() || n.weights.front() == 1.0))
            c->exact = BSpline{n.degree, std::move(n.knots), std::move(n.points)};
        else
            c->exact = std::move(n);
    } else {
        c->exact = c->chain;
    }
    c->object = std::move(object);
    return c;
}

void bindCurves(py::module_& m) {
    using Handle = std::shared_ptr<CurveHandle>;

    py::class_<FramesResult>(m, "Frames",
                             "Frames along a curve: per parameter an origin (the curve's point) and the unit "
                             "tangent, normal and binormal, each an (n, 3) array.")
        .def_readonly("parameters", &FramesResult::parameters)
        .def_readonly("origins", &FramesResult::origins)
        .def_readonly("tangents", &FramesResult::tangents)
        .def_readonly("normals", &FramesResult::normals)
        .def_readonly("binormals", &FramesResult::binormals)
        .def_readonly("kind", &FramesResult::kind)
        .def("__len__", [](const FramesResult& f) { return f.parameters.size(); })
        .def("__repr__", [](const FramesResult& f) {
            return "<swept.Frames: " + std::to_string(f.parameters.size()) + " " + f.kind + " frames>";
        });

    py::class_<JointContinuity>(m, "JointContinuity")
        .def_property_readonly("level", [](const JointContinuity& j) { return std::string(nameOf(j.level)); })
        .def_readonly("c0", &JointContinuity::c0)
        .def_readonly("g1", &JointContinuity::g1)
        .def_readonly("c1", &JointContinuity::c1)
        .def_readonly("g2", &JointContinuity::g2)
        .def_readonly("c2", &JointContinuity::c2)
        .def_readonly("regular", &JointContinuity::regular)
        .def_readonly("gap", &JointContinuity::gap)
        .def_readonly("tangent_angle", &JointContinuity::tangentAngle)
        .def_readonly("speed_ratio", &JointContinuity::speedRatio)
        .def("__repr__", [](const JointContinuity& j) {
            return "<swept.JointContinuity " + std::string(nameOf(j.level)) + ": gap " + numberText(j.gap) +
                   ", tangent angle " + numberText(j.tangentAngle) + ">";
        });
    py::class_<ChainJoint>(m, "Joint", "A joint between two pieces of a curve and how smooth it is there.")
        .def_readonly("parameter", &ChainJoint::u)
        .def_readonly("closing", &ChainJoint::closing)
        .def_property_readonly("level", [](const ChainJoint& j) { return std::string(nameOf(j.continuity.level)); })
        .def_readonly("continuity", &ChainJoint::continuity)
        .def("__repr__", [](const ChainJoint& j) {
            return "<swept.Joint at " + numberText(j.u) + ": " + std::string(nameOf(j.continuity.level)) +
                   (j.closing ? ", closing" : "") + ">";
        });

    py::class_<CurveHandle, Handle> curve(m, "Curve", R"doc(
A curve of the SWP format: made by one of the kinds (BSpline, Nurbs, Bezier,
CourseBezier, CourseBSpline, Hermite, CatmullRom, NaturalSpline, Circle,
Conic), or taken from a Model. Curves made from Python are checked by the
model parser itself, so a curve means the same here as in a .swp file.

Arrays in and out have 2 columns for the planar kinds (made from (n, 2)
points) and 3 otherwise. Parameters outside the domain raise ValueError.)doc");
    curve
        .def_property_readonly(
            "kind", [](const CurveHandle& c) { return std::string(keywordOf(c.object.kind)); },
            "The SWP keyword of the kind: 'bspline3', 'bez2', ...")
        .def_property_readonly("name", [](const CurveHandle& c) { return c.object.name; })
        .def_property_readonly(
            "dims", [](const CurveHandle& c) { return c.dims; }, "2 or 3")
        .def_property_readonly("steps", [](const CurveHandle& c) { return c.object.steps; })
        .def_property_readonly(
            "degree", [](const CurveHandle& c) { return c.chain.degree(); }, "The highest degree of its pieces.")
        .def_property_readonly("rational", [](const CurveHandle& c) { return c.chain.rational(); })
        .def_property_readonly(
            "domain",
            [](const CurveHandle& c) {
                const Interval d = domainOfHandle(c);
                return py::make_tuple(d.lo, d.hi);
            },
            "(lo, hi): the parameters the curve takes.")
        .def_property_readonly(
            "points", [](const CurveHandle& c) { return pointsOut(c.object.points, c.dims); },
            "The control points (for hermite: point, tangent, point, ...), a copy, (n, dims).")
        .def_property_readonly(
            "knots",
            [](const CurveHandle& c) -> py::object {
                if (const auto* b = std::get_if<BSpline>(&c.exact)) return py::cast(b->knots);
                if (const auto* n = std::get_if<Nurbs>(&c.exact)) return py::cast(n->knots);
                return py::none();
            },
            "A B-spline's or NURBS's knot vector as evaluated (a closed one's periodic knots); None for other kinds.")
        .def_property_readonly(
            "weights",
            [](const CurveHandle& c) -> py::object {
                if (const auto* n = std::get_if<Nurbs>(&c.exact)) return py::cast(n->weights);
                return py::none();
            },
            "A rational B-spline's weights as evaluated; None where every weight is 1.")
        .def_property_readonly(
            "closed", [](const CurveHandle& c) { return curveCloses(c.object); }, "Whether it ends where it starts.")
        .def_property_readonly("piece_count", [](const CurveHandle& c) { return c.chain.pieceCount(); })
        .def_property_readonly(
            "breaks", [](const CurveHandle& c) { return py::cast(c.chain.breaks); },
            "The parameters where its Bézier pieces meet, ends included.")
        .def(
            "evaluate",
            [](const CurveHandle& c, py::handle t, int derivatives, py::handle out) {
                return evaluate(c, t, derivatives, out);
            },
            py::arg("t"), py::arg("derivatives") = 0, py::arg("out") = py::none(), R"doc(
C(t) at a parameter or an array of them (any shape S): an array S + (dims,).
With derivatives=1 or 2, an array (derivatives + 1,) + S + (dims,): C, C'
and C'' (exact, from the curve's own derivative, never finite differences).
out: a float64 C-contiguous array of that shape to write into (and return)
instead of a new one. Large arrays are evaluated without the GIL.)doc")
        .def(
            "__call__", [](const CurveHandle& c, py::handle t) { return evaluate(c, t, 0); }, py::arg("t"),
            "C(t): the same as evaluate(t).")
        .def(
            "derivative",
            [](const CurveHandle& c, py::handle t, int order) {
                if (order < 1 || order > 2) throw py::value_error("order must be 1 or 2");
                py::array all = evaluate(c, t, order);
                return py::array(all[py::int_(order)]);
            },
            py::arg("t"), py::arg("order") = 1, "C'(t) (order=1) or C''(t) (order=2).")
        .def(
            "curvature",
            [](const CurveHandle& c, py::handle t, bool signedCurvature) {
                if (signedCurvature && c.dims != 2)
                    throw py::value_error("signed curvature is defined for planar curves only");
                const Params p = paramsOf(t, "t");
                checkDomain(p, domainOfHandle(c), "t");
                py::array_t<double> out(p.shape);
                double* o = out.mutable_data();
                const double* u = p.values.data();
                std::visit(
                    [&](const auto& e) {
                        for (py::ssize_t i = 0; i < p.values.size(); ++i) {
                            const Vec3 d1 = derivativeAt(e, u[i]), d2 = secondDerivativeAt(e, u[i]);
                            o[i] =
                                signedCurvature ? swept::signedCurvature(Vec2(d1), Vec2(d2)) : swept::curvature(d1, d2);
                        }
                    },
                    c.exact);
                return out;
            },
            py::arg("t"), py::arg("signed") = false,
            "|C' x C''| / |C'|^3 at each parameter; with signed=True (planar curves) positive where it turns "
            "left. 0 where the speed vanishes.")
        .def(
            "max_curvature",
            [](const CurveHandle& c) {
                const ChainCurvatureMax k = chainMaxCurvature(c.chain);
                return py::make_tuple(k.u, pointOut(k.position, c.dims), k.curvature, k.cusp);
            },
            "(t, point, curvature, cusp): where the curvature is largest; cusp is True where the speed vanishes "
            "there (the curvature is then unbounded).")
        .def(
            "frames",
            [](const CurveHandle& c, py::handle t, const std::string& kind, py::handle up) {
                return framesOf(c, t, kind, up);
            },
            py::arg("t") = py::none(), py::arg("kind") = "rmf", py::arg("up") = py::none(), R"doc(
Frames at the increasing parameters t (by default at the curve's own
samples, STEPS per piece): kind 'rmf' (rotation-minimizing, double
reflection), 'frenet', or 'mit' (the course's recursion). up: the
direction of the first normal.)doc")
        .def(
            "sample",
            [](const CurveHandle& c, std::optional<std::uint32_t> steps, std::optional<double> tolerance) {
                SwpObject o = c.object;
                if (steps) {
                    if (*steps < 1) throw py::value_error("steps must be at least 1");
                    o.steps = *steps;
                }
                BuildOptions options;
                if (tolerance) {
                    checkTolerance(*tolerance);
                    options.tolerance = tolerance;
                }
                return samplesOf(o, options, c.dims);
            },
            py::arg("steps") = py::none(), py::arg("tolerance") = py::none(),
            "(t, points): the curve sampled as a model samples it, STEPS per piece (steps= overrides), and with "
            "a tolerance as many more as keep the polyline within it.")
        .def(
            "flatten",
            [](const CurveHandle& c, double tolerance) {
                checkTolerance(tolerance);
                SwpObject o = c.object;
                o.steps = 1;
                BuildOptions options;
                options.tolerance = tolerance;
                return samplesOf(o, options, c.dims);
            },
            py::arg("tolerance"),
            "(t, points): a polyline within `tolerance` of the curve, guaranteed, with as few vertices as that "
            "allows (what `swept flatten` writes).")
        .def(
            "arc_length",
            [](const CurveHandle& c, std::optional<double> t0, std::optional<double> t1, double tolerance) {
                checkTolerance(tolerance);
                const Interval d = domainOfHandle(c);
                const double a = t0.value_or(d.lo), b = t1.value_or(d.hi);
                for (double v : {a, b})
                    if (!(v >= d.lo && v <= d.hi))
                        throw py::value_error("t = " + numberText(v) + " is outside the curve's domain [" +
                                              numberText(d.lo) + ", " + numberText(d.hi) + "]");
                if (a == d.lo && b == d.hi) return chainArcLength(c.chain, tolerance);
                if (a > b) return -lengthBetween(c, b, a, tolerance);
                return lengthBetween(c, a, b, tolerance);
            },
            py::arg("t0") = py::none(), py::arg("t1") = py::none(), py::arg("tolerance") = 1e-9,
            "The length from t0 to t1 (the whole curve by default), by adaptive Gauss-Legendre quadrature on each "
            "Bézier piece, within `tolerance`.")
        .def(
            "parameter_at_length",
            [](const CurveHandle& c, py::handle s, double tolerance) {
                checkTolerance(tolerance);
                const Params p = paramsOf(s, "s");
                const std::vector<double> cumulative = pieceLengths(c, tolerance * 1e-3);
                const double total = cumulative.back();
                py::array_t<double> out(p.shape);
                const double* in = p.values.data();
                // A length up to the tolerance past the end (arc_length() of the
                // whole curve, summed another way) means the end.
                for (py::ssize_t i = 0; i < p.values.size(); ++i)
                    if (!(in[i] >= 0.0 && in[i] <= total + tolerance))
                        throw py::value_error("s = " + numberText(in[i]) + " is outside [0, " + numberText(total) +
                                              "], the curve's length");
                double* o = out.mutable_data();
                for (py::ssize_t i = 0; i < p.values.size(); ++i)
                    o[i] = parameterAtLength(c, cumulative, std::min(in[i], total), tolerance);
                return out;
            },
            py::arg("s"), py::arg("tolerance") = 1e-9,
            "The inverse of arc length: the parameter at each arc length s from the start (0 <= s <= length), "
            "the length there within `tolerance` of s.")
        .def(
            "nearest",
            [](const CurveHandle& c, py::handle q) {
                const Doubles a = realArray(q, "point");
                const bool many = a.ndim() == 2;
                int dims = 3;
                std::vector<Point3> queries =
                    many ? pointArray(q, "point", dims) : std::vector<Point3>{onePoint(q, "point", dims)};
                if (dims != c.dims)
                    throw py::value_error("point has " + std::to_string(dims) + " coordinates; the curve has " +
                                          std::to_string(c.dims));
                py::array_t<double> t(static_cast<py::ssize_t>(queries.size()));
                py::array_t<double> distance(static_cast<py::ssize_t>(queries.size()));
                std::vector<Point3> points;
                for (std::size_t i = 0; i < queries.size(); ++i) {
                    const Nearest n = std::visit([&](const auto& e) { return nearestPoint(e, queries[i]); }, c.exact);
                    t.mutable_data()[i] = n.t;
                    distance.mutable_data()[i] = std::sqrt(n.distanceSquared);
                    points.push_back(std::visit([&](const auto& e) { return evalAt(e, n.t); }, c.exact));
                }
                if (!many) return py::make_tuple(t.at(0), pointOut(points[0], c.dims), distance.at(0));
                return py::make_tuple(t, pointsOut(points, c.dims), distance);
            },
            py::arg("point"),
            "(t, point, distance): the curve's point nearest to a point (dims,), by a global search refined by "
            "Newton's method; for points (n, dims), arrays of each.")
        .def(
            "continuity", [](const CurveHandle& c, double tolerance) { return analyzeJoints(c.chain, tolerance); },
            py::arg("tolerance") = kDefaultContinuityTolerance,
            "Every joint of its Bézier pieces (and the closing one where it ends where it starts) with the highest "
            "continuity that holds there: 'C0', 'G1', 'C1', 'G2', 'C2' or 'none'.")
        .def(
            "bounding_box",
            [](const CurveHandle& c) {
                const Box3 box = chainBoundingBox(c.chain);
                return py::make_tuple(pointOut(box.lo, c.dims), pointOut(box.hi, c.dims));
            },
            "(lo, hi): the tight axis-aligned box of the curve (not of its control points).")
        .def(
            "split",
            [](const CurveHandle& c, double t) {
                auto halves = split(c, t);
                return py::make_tuple(halves.first, halves.second);
            },
            py::arg("t"),
            "Two curves, on [lo, t] and [t, hi], that together are this one exactly, with the same parameter: "
            "B-splines (NURBS for a rational curve) on explicit knots.")
        .def(
            "elevate", [](const CurveHandle& c, int times) { return elevate(c, times); }, py::arg("times") = 1,
            "The same curve with its degree raised by `times`, as a B-spline (or NURBS) on explicit knots.")
        .def(
            "to_swp",
            [](const CurveHandle& c) {
                SwpModel model;
                model.objects.push_back(c.object);
                return formatSwp(model);
            },
            "The curve as SWP text, the way a model file writes it.")
        .def("__repr__", &reprOf);

    // ---- The kinds ----

    bindPointsKind<CourseBezierCurve>(m, "CourseBezier",
                                      "The course's piecewise cubic Bézier (bez2, bez3): 3k+1 points.",
                                      ObjectKind::Bez2, ObjectKind::Bez3);
    bindPointsKind<CourseBSplineCurve>(m, "CourseBSpline",
                                       "The course's uniform cubic B-spline (bsp2, bsp3): at least 4 points.",
                                       ObjectKind::Bsp2, ObjectKind::Bsp3);
    py::class_<BezierCurveHandle, CurveHandle, std::shared_ptr<BezierCurveHandle>>(
        m, "Bezier", "A piecewise Bézier curve of any degree p: p*k+1 points, piece i on [i, i+1].")
        .def(py::init([](py::handle points, std::uint32_t degree, std::uint32_t steps, const std::string& name,
                         std::optional<double> tolerance, std::optional<std::string> frames, py::handle up) {
                 SwpObject o = baseObject(name, steps, tolerance, frames, up);
                 int dims = 3;
                 o.points = pointArray(points, "points", dims);
                 o.degree = degree;
                 o.kind = byDims(dims, ObjectKind::Bezier2, ObjectKind::Bezier3);
                 return asKind<BezierCurveHandle>(checkedCurve(std::move(o)));
             }),
             py::arg("points"), py::arg("degree") = 3, SWEPT_CURVE_OPTIONS);
    py::class_<BSplineCurve, CurveHandle, std::shared_ptr<BSplineCurve>>(m, "BSpline", R"doc(
A B-spline of any degree. knots: 'clamped' (the curve meets its end points;
spans of unit length, so the domain is [0, n - degree]), 'uniform'
(0, 1, ..., n + degree), 'closed' (a periodic loop), or an array of
n + degree + 1 non-decreasing knots.)doc")
        .def(py::init([](py::handle points, std::uint32_t degree, py::handle knots, std::uint32_t steps,
                         const std::string& name, std::optional<double> tolerance, std::optional<std::string> frames,
                         py::handle up) {
                 SwpObject o = baseObject(name, steps, tolerance, frames, up);
                 int dims = 3;
                 o.points = pointArray(points, "points", dims);
                 o.degree = degree;
                 o.knotMode = knotsInto(o, knots);
                 o.kind = byDims(dims, ObjectKind::BSpline2, ObjectKind::BSpline3);
                 return asKind<BSplineCurve>(checkedCurve(std::move(o)));
             }),
             py::arg("points"), py::arg("degree") = 3, py::arg("knots") = "clamped", SWEPT_CURVE_OPTIONS);
    py::class_<NurbsCurve, CurveHandle, std::shared_ptr<NurbsCurve>>(
        m, "Nurbs", "A rational B-spline: a BSpline with a positive weight per point.")
        .def(py::init([](py::handle points, py::handle weights, std::uint32_t degree, py::handle knots,
                         std::uint32_t steps, const std::string& name, std::optional<double> tolerance,
                         std::optional<std::string> frames, py::handle up) {
                 SwpObject o = baseObject(name, steps, tolerance, frames, up);
                 int dims = 3;
                 o.points = pointArray(points, "points", dims);
                 o.weights = numberList(weights, "weights", 1);
                 o.degree = degree;
                 o.knotMode = knotsInto(o, knots);
                 o.kind = byDims(dims, ObjectKind::Nurbs2, ObjectKind::Nurbs3);
                 return asKind<NurbsCurve>(checkedCurve(std::move(o)));
             }),
             py::arg("points"), py::arg("weights"), py::arg("degree") = 3, py::arg("knots") = "clamped",
             SWEPT_CURVE_OPTIONS);
    py::class_<HermiteCurve, CurveHandle, std::shared_ptr<HermiteCurve>>(
        m, "Hermite", "A cubic Hermite spline through the points with the given tangents there.")
        .def(py::init([](py::handle points, py::handle tangents, std::uint32_t steps, const std::string& name,
                         std::optional<double> tolerance, std::optional<std::string> frames, py::handle up) {
                 SwpObject o = baseObject(name, steps, tolerance, frames, up);
                 int dims = 3, tangentDims = 3;
                 const std::vector<Point3> p = pointArray(points, "points", dims);
                 const std::vector<Point3> v = pointArray(tangents, "tangents", tangentDims);
                 if (v.size() != p.size() || tangentDims != dims)
                     throw py::value_error("tangents must have the shape of points");
                 for (std::size_t i = 0; i < p.size(); ++i) {
                     o.points.push_back(p[i]);
                     o.points.push_back(v[i]);
                 }
                 o.kind = byDims(dims, ObjectKind::Hermite2, ObjectKind::Hermite3);
                 return asKind<HermiteCurve>(checkedCurve(std::move(o)));
             }),
             py::arg("points"), py::arg("tangents"), SWEPT_CURVE_OPTIONS);
    py::class_<CatmullRomCurve, CurveHandle, std::shared_ptr<CatmullRomCurve>>(
        m, "CatmullRom",
        "A Catmull-Rom spline through the points: param 'uniform', 'chordal' or "
        "'centripetal'; closed=True for a loop.")
        .def(py::init([](py::handle points, const std::string& param, bool closed, std::uint32_t steps,
                         const std::string& name, std::optional<double> tolerance, std::optional<std::string> frames,
                         py::handle up) {
                 SwpObject o = baseObject(name, steps, tolerance, frames, up);
                 int dims = 3;
                 o.points = pointArray(points, "points", dims);
                 o.param = catmullParam(param);
                 o.closed = closed;
                 o.kind = byDims(dims, ObjectKind::Catmull2, ObjectKind::Catmull3);
                 return asKind<CatmullRomCurve>(checkedCurve(std::move(o)));
             }),
             py::arg("points"), py::arg("param") = "centripetal", py::arg("closed") = false, SWEPT_CURVE_OPTIONS);
    py::class_<NaturalSplineCurve, CurveHandle, std::shared_ptr<NaturalSplineCurve>>(
        m, "NaturalSpline",
        "The natural cubic spline (C2) through the points; closed=True for the "
        "periodic one.")
        .def(py::init([](py::handle points, bool closed, std::uint32_t steps, const std::string& name,
                         std::optional<double> tolerance, std::optional<std::string> frames, py::handle up) {
                 SwpObject o = baseObject(name, steps, tolerance, frames, up);
                 int dims = 3;
                 o.points = pointArray(points, "points", dims);
                 o.closed = closed;
                 o.kind = byDims(dims, ObjectKind::Interp2, ObjectKind::Interp3);
                 return asKind<NaturalSplineCurve>(checkedCurve(std::move(o)));
             }),
             py::arg("points"), py::arg("closed") = false, SWEPT_CURVE_OPTIONS);
    py::class_<CircleCurve, CurveHandle, std::shared_ptr<CircleCurve>>(
        m, "Circle", "A circle in the xy-plane (circ), exact: four rational quadratic quarters.")
        .def(py::init([](double radius, py::handle center, std::uint32_t steps, const std::string& name,
                         std::optional<double> tolerance, std::optional<std::string> frames, py::handle up) {
                 SwpObject o = baseObject(name, steps, tolerance, frames, up);
                 if (!std::isfinite(radius)) throw py::value_error("radius must be finite");
                 o.radius = radius;
                 int dims = 2;
                 const Point3 c = onePoint(center, "center", dims);
                 if (dims != 2) throw py::value_error("center must be a 2D point");
                 o.center = Point2(c);
                 o.kind = ObjectKind::Circ;
                 return asKind<CircleCurve>(checkedCurve(std::move(o)));
             }),
             py::arg("radius"), py::arg("center") = py::make_tuple(0.0, 0.0), SWEPT_CURVE_OPTIONS);
    py::class_<ConicCurve, CurveHandle, std::shared_ptr<ConicCurve>>(
        m, "Conic",
        "A conic arc (conic2): a rational quadratic Bézier through 3 planar points, the "
        "middle one of weight w (w < 1 an ellipse, 1 a parabola, > 1 a hyperbola).")
        .def(py::init([](py::handle points, double w, std::uint32_t steps, const std::string& name,
                         std::optional<double> tolerance, std::optional<std::string> frames, py::handle up) {
                 SwpObject o = baseObject(name, steps, tolerance, frames, up);
                 int dims = 2;
                 o.points = pointArray(points, "points", dims);
                 if (dims != 2) throw py::value_error("a conic's points are 2D: shape (3, 2)");
                 if (!std::isfinite(w)) throw py::value_error("w must be finite");
                 o.weights = {1.0, w, 1.0};
                 o.kind = ObjectKind::Conic2;
                 return asKind<ConicCurve>(checkedCurve(std::move(o)));
             }),
             py::arg("points"), py::arg("w"), SWEPT_CURVE_OPTIONS);

    // ---- CSS easing ----

    py::class_<CubicBezierEasing>(m, "Easing", R"doc(
A CSS cubic-bezier() timing function: Easing(x1, y1, x2, y2), or a preset
by name: Easing('ease'), 'ease-in', 'ease-out', 'ease-in-out', 'linear'.
Called on progress x in [0, 1] (an array of any shape) it gives y.)doc")
        .def(py::init([](double x1, double y1, double x2, double y2) {
                 const auto e = makeCubicBezierEasing(x1, y1, x2, y2);
                 if (!e) throw py::value_error("x1 and x2 must lie in [0, 1] and every value be finite");
                 return *e;
             }),
             py::arg("x1"), py::arg("y1"), py::arg("x2"), py::arg("y2"))
        .def(py::init([](const std::string& name) {
                 const auto e = presetEasing(name);
                 if (!e)
                     throw py::value_error("'" + name +
                                           "' is not a preset: ease, ease-in, ease-out, ease-in-out or linear");
                 return *e;
             }),
             py::arg("name"))
        .def(
            "__call__",
            [](const CubicBezierEasing& e, py::handle x) {
                const Params p = paramsOf(x, "x");
                const double* in = p.values.data();
                for (py::ssize_t i = 0; i < p.values.size(); ++i)
                    if (!(in[i] >= 0.0 && in[i] <= 1.0))
                        throw py::value_error("x = " + numberText(in[i]) + " is outside [0, 1]");
                py::array_t<double> out(p.shape);
                for (py::ssize_t i = 0; i < p.values.size(); ++i) out.mutable_data()[i] = e.y(in[i]);
                return out;
            },
            py::arg("x"))
        .def_readonly("x1", &CubicBezierEasing::x1)
        .def_readonly("y1", &CubicBezierEasing::y1)
        .def_readonly("x2", &CubicBezierEasing::x2)
        .def_readonly("y2", &CubicBezierEasing::y2)
        .def("__repr__", [](const CubicBezierEasing& e) {
            return "swept.Easing(" + numberText(e.x1) + ", " + numberText(e.y1) + ", " + numberText(e.x2) + ", " +
                   numberText(e.y2) + ")";
        });
}

}  // namespace swept::python
