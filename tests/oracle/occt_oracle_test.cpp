// swept's STEP and IGES files read by OpenCASCADE, another program's
// reader: every example object with an exact form and random NURBS curves
// and surfaces of degree 1 to 7, polynomial and rational, written by
// writeStep and writeIges, read back with STEPControl_Reader and
// IGESControl_Reader. The files must load with no fail and no warning,
// every curve and surface must be transferred with its name, and the
// read-back geometry must agree with swept's evaluation at the same
// parameters within 1e-9 (relative to max(1, |p|)). Sweeps and screws,
// approximated, must also be read back within their tolerance of the
// vertices of their dense meshes, at the vertices' own parameters.
//
// The read-back geometry is taken from the transferred shapes, as an
// application gets it: BRep_Tool::Curve of each edge and BRep_Tool::Surface
// of each face, bound to the entity they came from in the transfer process.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <BRep_Tool.hxx>
#include <Geom_Curve.hxx>
#include <Geom_Surface.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESData_IGESEntity.hxx>
#include <IGESGeom_BSplineCurve.hxx>
#include <IGESGeom_BSplineSurface.hxx>
#include <Interface_Check.hxx>
#include <Interface_CheckIterator.hxx>
#include <Interface_InterfaceModel.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Reader.hxx>
#include <StepGeom_BSplineCurve.hxx>
#include <StepGeom_BSplineCurveWithKnots.hxx>
#include <StepGeom_BSplineCurveWithKnotsAndRationalBSplineCurve.hxx>
#include <StepGeom_BSplineSurface.hxx>
#include <StepGeom_BSplineSurfaceWithKnots.hxx>
#include <StepGeom_BSplineSurfaceWithKnotsAndRationalBSplineSurface.hxx>
#include <StepGeom_CartesianPoint.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TransferBRep.hxx>
#include <Transfer_TransientProcess.hxx>
#include <XSControl_Reader.hxx>
#include <XSControl_TransferReader.hxx>
#include <XSControl_WorkSession.hxx>

#include "sweep_support.h"
#include "swept/curve/knot_vector.h"
#include "swept/io.h"
#include "swept/io/iges.h"
#include "swept/io/step.h"
#include "swept/mesh/mesh_export.h"
#include "swept/scene/exact_form.h"
#include "test_support.h"

namespace swept::test {
namespace {

/// What a reader gave back: each curve and surface entity's name and the
/// geometry of the shape transferred from it, in file order.
/// The numbers of a curve or surface entity as the reader parsed them: the
/// full knot vectors (the distinct knots repeated by their multiplicities),
/// the weights (none for a STEP polynomial entity), the control points'
/// coordinates (u-major for a surface).
struct Numbers {
    std::vector<double> knotsU, knotsV, weights, coordinates;
};

/// Where the numbers read differ from those written, bit for bit ("" where
/// they do not).
std::string numbersDifference(const Numbers& read, const Numbers& written) {
    auto compare = [](const char* what, const std::vector<double>& a, const std::vector<double>& b) -> std::string {
        if (a.size() != b.size())
            return std::string(what) + ": " + std::to_string(a.size()) + " read, " + std::to_string(b.size()) +
                   " written";
        for (std::size_t k = 0; k < a.size(); ++k)
            if (std::memcmp(&a[k], &b[k], sizeof(double)) != 0)
                return std::string(what) + " " + std::to_string(k) + ": " + shortestText(a[k]) + " read, " +
                       shortestText(b[k]) + " written";
        return "";
    };
    for (const std::string& d :
         {compare("knot in u", read.knotsU, written.knotsU), compare("knot in v", read.knotsV, written.knotsV),
          compare("weight", read.weights, written.weights),
          compare("coordinate", read.coordinates, written.coordinates)})
        if (!d.empty()) return d;
    return "";
}

enum class Format { Step, Iges };

/// The numbers a writer puts in the file: IGES gives every entity its
/// weights, STEP only a rational one.
Numbers numbersOf(const Nurbs& c, Format format) {
    Numbers n;
    n.knotsU = snapKnots(c.knots);
    const bool polynomial =
        std::all_of(c.weights.begin(), c.weights.end(), [&](double w) { return w == c.weights[0]; });
    if (format == Format::Iges || !polynomial) n.weights = c.weights;
    for (const Point3& p : c.points) n.coordinates.insert(n.coordinates.end(), {p.x, p.y, p.z});
    return n;
}

Numbers numbersOf(const NurbsSurface& s, Format format) {
    Numbers n;
    n.knotsU = snapKnots(s.knotsU);
    n.knotsV = snapKnots(s.knotsV);
    if (s.rational() || format == Format::Iges)
        n.weights = s.rational() ? s.weights : std::vector<double>(s.points.size(), 1.0);
    for (const Point3& p : s.points) n.coordinates.insert(n.coordinates.end(), {p.x, p.y, p.z});
    return n;
}

struct ReadBack {
    bool done = false;
    /// The load check list's (the file's) and the transfer's messages.
    std::vector<std::string> loadMessages, transferMessages;
    std::vector<std::string> curveNames, surfaceNames;
    std::vector<Numbers> curveNumbers, surfaceNumbers;
    std::vector<Handle(Geom_Curve)> curves;  // null where nothing was transferred
    std::vector<std::pair<double, double>> curveRanges;
    std::vector<Handle(Geom_Surface)> surfaces;
};

void collectChecks(const Interface_CheckIterator& checks, std::vector<std::string>& messages) {
    for (checks.Start(); checks.More(); checks.Next()) {
        const Handle(Interface_Check)& c = checks.Value();
        for (int k = 1; k <= c->NbFails(); ++k) messages.push_back(std::string("fail: ") + c->CFail(k));
        for (int k = 1; k <= c->NbWarnings(); ++k) messages.push_back(std::string("warning: ") + c->CWarning(k));
    }
}

/// The first edge's curve (with its range) and the first face's surface of
/// the shape bound to `entity`, if any.
void takeShape(const Handle(Transfer_TransientProcess) & process, const Handle(Standard_Transient) & entity,
               bool surface, ReadBack& r) {
    const TopoDS_Shape shape = TransferBRep::ShapeResult(process, entity);
    if (surface) {
        Handle(Geom_Surface) s;
        if (!shape.IsNull())
            if (TopExp_Explorer e(shape, TopAbs_FACE); e.More()) s = BRep_Tool::Surface(TopoDS::Face(e.Current()));
        r.surfaces.push_back(s);
        return;
    }
    Handle(Geom_Curve) c;
    double first = 0.0, last = 0.0;
    if (!shape.IsNull())
        if (TopExp_Explorer e(shape, TopAbs_EDGE); e.More())
            c = BRep_Tool::Curve(TopoDS::Edge(e.Current()), first, last);
    r.curves.push_back(c);
    r.curveRanges.emplace_back(first, last);
}

std::string tempPath(const std::string& name) {
    static const std::string dir = makeTempDir();
    return dir + "/" + name;
}

std::string nameOf(const Handle(TCollection_HAsciiString) & s) { return s.IsNull() ? "" : s->ToCString(); }

/// An entity as the checks see it: a curve or a surface, with its name.
struct Geometry {
    bool surface = false;
    std::string name;
    Numbers numbers;
};

/// Reads the text as a file with `reader`, collects its messages, transfers
/// it, and takes the entities `classify` calls curves and surfaces, with
/// the shapes transferred from them.
template <class Classify>
ReadBack readWith(XSControl_Reader& reader, const std::string& text, const std::string& file, Classify classify) {
    const std::string path = writeFile(tempPath(""), file, text);
    ReadBack r;
    r.done = reader.ReadFile(path.c_str()) == IFSelect_RetDone;
    if (!r.done) return r;
    collectChecks(reader.WS()->ModelCheckList(), r.loadMessages);
    reader.TransferRoots();
    const Handle(Transfer_TransientProcess) process = reader.WS()->TransferReader()->TransientProcess();
    collectChecks(process->CheckList(false), r.transferMessages);
    const Handle(Interface_InterfaceModel) model = reader.Model();
    for (int k = 1; k <= model->NbEntities(); ++k) {
        const Handle(Standard_Transient) entity = model->Value(k);
        const std::optional<Geometry> g = classify(entity);
        if (!g) continue;
        (g->surface ? r.surfaceNames : r.curveNames).push_back(g->name);
        (g->surface ? r.surfaceNumbers : r.curveNumbers).push_back(g->numbers);
        takeShape(process, entity, g->surface, r);
    }
    return r;
}

/// The full knot vector of distinct knots and their multiplicities.
template <class Knot, class Multiplicity>
std::vector<double> fullKnots(int count, Knot knot, Multiplicity multiplicity) {
    std::vector<double> U;
    for (int k = 1; k <= count; ++k) U.insert(U.end(), static_cast<std::size_t>(multiplicity(k)), knot(k));
    return U;
}

void addCoordinates(std::vector<double>& to, const Handle(StepGeom_CartesianPoint) & p) {
    for (int k = 1; k <= 3; ++k) to.push_back(p->CoordinatesValue(k));
}

Numbers stepNumbers(const Handle(StepGeom_BSplineCurve) & c) {
    Numbers n;
    for (int i = 1; i <= c->NbControlPointsList(); ++i) addCoordinates(n.coordinates, c->ControlPointsListValue(i));
    Handle(StepGeom_BSplineCurveWithKnots) knots = Handle(StepGeom_BSplineCurveWithKnots)::DownCast(c);
    if (const auto r = Handle(StepGeom_BSplineCurveWithKnotsAndRationalBSplineCurve)::DownCast(c); !r.IsNull()) {
        knots = r->BSplineCurveWithKnots();
        for (int i = 1; i <= r->NbWeightsData(); ++i) n.weights.push_back(r->WeightsDataValue(i));
    }
    if (!knots.IsNull())
        n.knotsU = fullKnots(
            knots->NbKnots(), [&](int k) { return knots->KnotsValue(k); },
            [&](int k) { return knots->KnotMultiplicitiesValue(k); });
    return n;
}

Numbers stepNumbers(const Handle(StepGeom_BSplineSurface) & s) {
    Numbers n;
    for (int i = 1; i <= s->NbControlPointsListI(); ++i)
        for (int j = 1; j <= s->NbControlPointsListJ(); ++j)
            addCoordinates(n.coordinates, s->ControlPointsListValue(i, j));
    Handle(StepGeom_BSplineSurfaceWithKnots) knots = Handle(StepGeom_BSplineSurfaceWithKnots)::DownCast(s);
    if (const auto r = Handle(StepGeom_BSplineSurfaceWithKnotsAndRationalBSplineSurface)::DownCast(s); !r.IsNull()) {
        knots = r->BSplineSurfaceWithKnots();
        for (int i = 1; i <= r->NbWeightsDataI(); ++i)
            for (int j = 1; j <= r->NbWeightsDataJ(); ++j) n.weights.push_back(r->WeightsDataValue(i, j));
    }
    if (!knots.IsNull()) {
        n.knotsU = fullKnots(
            knots->NbUKnots(), [&](int k) { return knots->UKnotsValue(k); },
            [&](int k) { return knots->UMultiplicitiesValue(k); });
        n.knotsV = fullKnots(
            knots->NbVKnots(), [&](int k) { return knots->VKnotsValue(k); },
            [&](int k) { return knots->VMultiplicitiesValue(k); });
    }
    return n;
}

ReadBack readStep(const std::string& text, const std::string& file) {
    STEPControl_Reader reader;
    return readWith(reader, text, file, [](const Handle(Standard_Transient) & entity) -> std::optional<Geometry> {
        if (const Handle(StepGeom_BSplineCurve) c = Handle(StepGeom_BSplineCurve)::DownCast(entity); !c.IsNull())
            return Geometry{false, nameOf(c->Name()), stepNumbers(c)};
        if (const Handle(StepGeom_BSplineSurface) s = Handle(StepGeom_BSplineSurface)::DownCast(entity); !s.IsNull())
            return Geometry{true, nameOf(s->Name()), stepNumbers(s)};
        return std::nullopt;
    });
}

void addCoordinates(std::vector<double>& to, const gp_Pnt& p) { to.insert(to.end(), {p.X(), p.Y(), p.Z()}); }

Numbers igesNumbers(const Handle(IGESGeom_BSplineCurve) & c) {
    Numbers n;
    const int last = c->UpperIndex(), p = c->Degree();
    for (int k = -p; k <= last + 1; ++k) n.knotsU.push_back(c->Knot(k));
    for (int i = 0; i <= last; ++i) {
        n.weights.push_back(c->Weight(i));
        addCoordinates(n.coordinates, c->Pole(i));
    }
    return n;
}

Numbers igesNumbers(const Handle(IGESGeom_BSplineSurface) & s) {
    Numbers n;
    for (int k = -s->DegreeU(); k <= s->UpperIndexU() + 1; ++k) n.knotsU.push_back(s->KnotU(k));
    for (int k = -s->DegreeV(); k <= s->UpperIndexV() + 1; ++k) n.knotsV.push_back(s->KnotV(k));
    for (int i = 0; i <= s->UpperIndexU(); ++i)
        for (int j = 0; j <= s->UpperIndexV(); ++j) {
            n.weights.push_back(s->Weight(i, j));
            addCoordinates(n.coordinates, s->Pole(i, j));
        }
    return n;
}

ReadBack readIges(const std::string& text, const std::string& file) {
    IGESControl_Reader reader;  // (defines the IGES parameters)
    // OCCT's default (1) raises a C0 B-spline to C1 by splitting it at its
    // C0 knots, into pieces on their own parameters; 0 takes it as it is.
    EXPECT_TRUE(Interface_Static::SetIVal("read.iges.bspline.continuity", 0));
    return readWith(reader, text, file, [](const Handle(Standard_Transient) & entity) -> std::optional<Geometry> {
        if (const Handle(IGESGeom_BSplineCurve) c = Handle(IGESGeom_BSplineCurve)::DownCast(entity); !c.IsNull())
            return Geometry{false, nameOf(c->NameValue()), igesNumbers(c)};
        if (const Handle(IGESGeom_BSplineSurface) s = Handle(IGESGeom_BSplineSurface)::DownCast(entity); !s.IsNull())
            return Geometry{true, nameOf(s->NameValue()), igesNumbers(s)};
        return std::nullopt;
    });
}

/// Parameters across a domain: the ends and 7 inside each span.
std::vector<double> sampleParameters(int p, const std::vector<double>& U) {
    const std::vector<double> breaks = domainBreakpoints(p, U);
    std::vector<double> t;
    for (std::size_t k = 0; k + 1 < breaks.size(); ++k)
        for (int s = 0; s < 8; ++s) t.push_back(breaks[k] + (breaks[k + 1] - breaks[k]) * s / 8.0);
    t.push_back(breaks.back());
    return t;
}

double relativeError(const Point3& expected, const gp_Pnt& got, double scale) {
    const Point3 g{got.X() / scale, got.Y() / scale, got.Z() / scale};
    return maxAbs(g - expected) / std::max(1.0, maxAbs(expected));
}

/// The objects' curves and surfaces in writing order, with their names.
struct Expected {
    std::vector<const Nurbs*> curves;
    std::vector<const NurbsSurface*> surfaces;
    std::vector<std::string> curveNames, surfaceNames;
};

Expected expectedOf(const std::vector<ExactForm>& objects) {
    Expected e;
    for (const ExactForm& o : objects) {
        if (!o.exists()) continue;
        for (const Nurbs& c : o.curves) e.curves.push_back(&c), e.curveNames.push_back(o.name);
        for (const NurbsSurface& s : o.surfaces) e.surfaces.push_back(&s), e.surfaceNames.push_back(o.name);
    }
    return e;
}

/// Whether a surface is only C0 somewhere inside its domain (a knot there
/// of multiplicity >= the degree), as Geom_BSplineSurface::Continuity sees it.
bool onlyC0(const NurbsSurface& s) {
    auto c0 = [](int p, const std::vector<double>& U) {
        const std::vector<double> breaks = domainBreakpoints(p, U);
        for (std::size_t k = 1; k + 1 < breaks.size(); ++k)
            if (knotMultiplicity(U, breaks[k]) >= static_cast<std::size_t>(p)) return true;
        return false;
    };
    return c0(s.degreeU, s.knotsU) || c0(s.degreeV, s.knotsV);
}

/// Whether a surface's boundary curves meet across u or across v.
bool closesSomeWay(const NurbsSurface& s) {
    const Interval u = s.domainU(), v = s.domainV();
    bool closedU = true, closedV = true;
    for (int k = 0; k <= 16; ++k) {
        const double a = u.lo + (u.hi - u.lo) * k / 16.0, b = v.lo + (v.hi - v.lo) * k / 16.0;
        closedU = closedU && maxAbs(s.eval(u.lo, b) - s.eval(u.hi, b)) <= 1e-12;
        closedV = closedV && maxAbs(s.eval(a, v.lo) - s.eval(a, v.hi)) <= 1e-12;
    }
    return closedU || closedV;
}

/// The notices IGESToBRep gives while transferring good surfaces, about
/// the geometry rather than the file: "Surface is made periodic." for each
/// closed one (it converts them, IGES_1221) and "Resulting Geom_Surface is
/// C0-continuous." for each C0 one (IGES_1250).
std::vector<std::string> igesNotices(const std::vector<ExactForm>& objects) {
    std::vector<std::string> notices;
    for (const NurbsSurface* s : expectedOf(objects).surfaces) {
        if (closesSomeWay(*s)) notices.push_back("warning: Surface is made periodic.");
        if (onlyC0(*s)) notices.push_back("warning: Resulting Geom_Surface is C0-continuous.");
    }
    std::sort(notices.begin(), notices.end());
    return notices;
}

std::string lines(const std::vector<std::string>& messages) {
    std::string text;
    for (const std::string& m : messages) text += m + "\n";
    return text;
}

/// The checks of the file comment on what was read back: no message at all
/// while loading, and none but `notices` (in any order) while transferring;
/// `scale` is the reader's millimetres per model unit. Every entity must
/// also hold, as the reader parsed it, exactly the
/// numbers written, bit for bit (the transfer may then rework them: OCCT
/// makes closed curves and surfaces periodic, and clamps unclamped ones).
void checkReadBack(const ReadBack& r, const std::vector<ExactForm>& objects, const std::string& what, Format format,
                   double scale = 1.0, std::vector<std::string> notices = {}) {
    ASSERT_TRUE(r.done) << what;
    EXPECT_TRUE(r.loadMessages.empty()) << what << "\n" << lines(r.loadMessages);
    std::vector<std::string> transfer = r.transferMessages;
    std::sort(transfer.begin(), transfer.end());
    EXPECT_EQ(transfer, notices) << what << "\n" << lines(r.transferMessages);
    const Expected e = expectedOf(objects);
    ASSERT_EQ(r.curves.size(), e.curves.size()) << what;
    ASSERT_EQ(r.surfaces.size(), e.surfaces.size()) << what;
    EXPECT_EQ(r.curveNames, e.curveNames) << what;
    EXPECT_EQ(r.surfaceNames, e.surfaceNames) << what;
    for (std::size_t k = 0; k < e.curves.size(); ++k) {
        const Nurbs& c = *e.curves[k];
        ASSERT_FALSE(r.curves[k].IsNull()) << what << ": curve " << k << " not transferred";
        const Interval d = c.domain();
        EXPECT_NEAR(r.curveRanges[k].first, d.lo, 1e-12 * std::max(1.0, std::abs(d.lo))) << what << " curve " << k;
        EXPECT_NEAR(r.curveRanges[k].second, d.hi, 1e-12 * std::max(1.0, std::abs(d.hi))) << what << " curve " << k;
        double worst = 0.0;
        for (const double t : sampleParameters(c.degree, c.knots))
            worst = std::max(worst, relativeError(c.eval(t), r.curves[k]->Value(t), scale));
        EXPECT_LE(worst, 1e-9) << what << ": curve " << k << " of degree " << c.degree;
        EXPECT_EQ(numbersDifference(r.curveNumbers[k], numbersOf(c, format)), "") << what << ": curve " << k;
    }
    for (std::size_t k = 0; k < e.surfaces.size(); ++k) {
        const NurbsSurface& s = *e.surfaces[k];
        ASSERT_FALSE(r.surfaces[k].IsNull()) << what << ": surface " << k << " not transferred";
        double u0 = 0, u1 = 0, v0 = 0, v1 = 0;
        r.surfaces[k]->Bounds(u0, u1, v0, v1);
        EXPECT_NEAR(u0, s.domainU().lo, 1e-12 * std::max(1.0, std::abs(u0))) << what << " surface " << k;
        EXPECT_NEAR(u1, s.domainU().hi, 1e-12 * std::max(1.0, std::abs(u1))) << what << " surface " << k;
        EXPECT_NEAR(v0, s.domainV().lo, 1e-12 * std::max(1.0, std::abs(v0))) << what << " surface " << k;
        EXPECT_NEAR(v1, s.domainV().hi, 1e-12 * std::max(1.0, std::abs(v1))) << what << " surface " << k;
        double worst = 0.0;
        for (const double u : sampleParameters(s.degreeU, s.knotsU))
            for (const double v : sampleParameters(s.degreeV, s.knotsV))
                worst = std::max(worst, relativeError(s.eval(u, v), r.surfaces[k]->Value(u, v), scale));
        EXPECT_LE(worst, 1e-9) << what << ": surface " << k << " of degrees " << s.degreeU << ", " << s.degreeV;
        EXPECT_EQ(numbersDifference(r.surfaceNumbers[k], numbersOf(s, format)), "") << what << ": surface " << k;
    }
}

/// A description longer than a record or a STEP string holds.
const std::string kLongDescription =
    "Exact geometry; sweeps approximated within 0.01 (Bézier's \xE2\x88\x82 it's " + std::string(300, 'x') + ")";

StepOptions stepOptions() {
    StepOptions options;
    options.description = kLongDescription;
    options.fileName = "a file, named 'so'.stp";
    options.timeStamp = "2026-12-24T03:00:00";
    return options;
}

IgesOptions igesOptions() {
    IgesOptions options;
    options.description = kLongDescription;
    options.fileName = std::string(100, 'f') + ", named 'so'.igs";
    options.timeStamp = "20261224.030000";
    return options;
}

std::string stepText(const std::vector<ExactForm>& objects, const StepOptions& options = stepOptions()) {
    std::ostringstream out;
    EXPECT_TRUE(writeStep(out, objects, options));
    return out.str();
}

std::string igesText(const std::vector<ExactForm>& objects, const IgesOptions& options = igesOptions()) {
    std::ostringstream out;
    EXPECT_TRUE(writeIges(out, objects, options));
    return out.str();
}

/// The tolerance the examples' sweeps and screws are approximated within.
constexpr double kExampleTolerance = 1e-5;

/// The exact forms of every object of examples/NAME that has one, sweeps
/// and screws approximated within kExampleTolerance.
std::vector<ExactForm> exampleForms(const std::string& name, std::size_t& none) {
    const std::string path = std::string(SWEPT_SOURCE_DIR) + "/examples/" + name;
    const std::optional<std::string> text = readFile(path);
    EXPECT_TRUE(text.has_value()) << path;
    ParseResult parsed = parseSwp(text.value_or(""), name);
    EXPECT_TRUE(parsed.model.has_value()) << name;
    SwpModel model = parsed.model.value_or(SwpModel{});
    EXPECT_TRUE(loadModelFiles(model, path).empty()) << name;
    std::vector<ExactForm> forms;
    for (std::size_t k = 0; k < model.objects.size(); ++k) {
        ExactForm f = exactFormOf(model, k, {}, kExampleTolerance);
        if (f.exists())
            forms.push_back(std::move(f));
        else
            ++none;
    }
    return forms;
}

const char* const kExamples[] = {"bottle.swp", "curve-kinds.swp", "de-casteljau.swp", "demo.swp", "knot.swp",
                                 "ribbon.swp", "screw.swp",       "teapot.swp",       "vase.swp", "vase-and-knot.swp",
                                 "washer.swp", "nameplate.swp",   "coin.swp",         "glyph.swp"};

TEST(OcctStepOracle, ExampleObjectsReadBackExactly) {
    std::size_t written = 0, none = 0;
    for (const char* name : kExamples) {
        const std::vector<ExactForm> forms = exampleForms(name, none);
        written += forms.size();
        checkReadBack(readStep(stepText(forms), "example.stp"), forms, name, Format::Step);
    }
    EXPECT_GT(written, 20u);
    RecordProperty("objects", static_cast<int>(written));
    RecordProperty("without_exact_form", static_cast<int>(none));
}

TEST(OcctIgesOracle, ExampleObjectsReadBackExactly) {
    std::size_t written = 0, none = 0;
    for (const char* name : kExamples) {
        const std::vector<ExactForm> forms = exampleForms(name, none);
        written += forms.size();
        checkReadBack(readIges(igesText(forms), "example.igs"), forms, name, Format::Iges, 1.0, igesNotices(forms));
    }
    EXPECT_GT(written, 20u);
}

/// What `swept build -o FILE` wrote for examples/NAME: its exact forms as
/// the CLI turns them by default (y-up models, z-up for CAD) and scaled.
std::vector<ExactForm> cliForms(const std::string& name, double scale) {
    std::size_t none = 0;
    std::vector<ExactForm> forms = exampleForms(name, none);
    for (ExactForm& f : forms) orientForExport(f, UpAxis::Y, UpAxis::Z, scale);
    return forms;
}

TEST(OcctCliOracle, BuildWritesStepAndIgesThatReadBackAsTheFormsTurnedZUp) {
    const std::string model = std::string(SWEPT_SOURCE_DIR) + "/examples/vase-and-knot.swp";
    for (const char* extension : {"step", "stp", "igs", "iges"}) {
        SCOPED_TRACE(extension);
        const std::string path = tempPath(std::string("cli.") + extension);
        const RunResult r = runSwept({"build", model, "-o", path, "--scale", "2", "--tolerance", "1e-5"});
        ASSERT_EQ(r.status, 0) << r.err;
        // The sweep has no exact form: approximated, and said so.
        EXPECT_NE(r.err.find("gcyl 'tube': note: no exact NURBS form; approximated within 1e-05"), std::string::npos)
            << r.err;
        const std::string text = readFile(path).value_or("");
        const std::vector<ExactForm> forms = cliForms("vase-and-knot.swp", 2.0);
        ASSERT_EQ(forms.size(), 5u);  // profile, vase, section, path, tube
        const bool step = extension[0] == 's';
        if (step) {
            // In the file's unit: the model's scaled by 2.
            EXPECT_NE(text.find("approximated by NURBS surfaces: gcyl ''tube'' within 2e-05 mm"), std::string::npos);
            checkReadBack(readStep(text, "cli.stp"), forms, "cli STEP", Format::Step);
        } else {
            checkReadBack(readIges(text, "cli.igs"), forms, "cli IGES", Format::Iges, 1.0, igesNotices(forms));
        }
    }
}

TEST(OcctOracle, ApproximatedSweepsAndScrewsReadBackWithinTheirTolerance) {
    // The read-back surfaces, evaluated by OCCT at the parameters of the
    // mesh's vertices, come within the tolerance of every vertex.
    ParseResult parsed = parseSwp(kSweeps, "sweeps.swp");
    ASSERT_TRUE(parsed.model.has_value());
    const SwpModel& model = *parsed.model;
    for (const char* name : {"knot", "pipe", "ring", "screw", "leftScrew"}) {
        SCOPED_TRACE(name);
        const std::size_t k = model.find(name).value_or(0);
        const double tolerance = 1e-5;
        const std::vector<ExactForm> forms{exactFormOf(model, k, {}, tolerance)};
        ASSERT_TRUE(forms[0].exists()) << forms[0].none;
        const MeshParameters at = meshParameters(model, k);
        const SurfaceMesh<double> mesh = buildSurface<double>(model, k, {});
        for (const bool step : {true, false}) {
            const ReadBack r = step ? readStep(stepText(forms), "sweep.stp") : readIges(igesText(forms), "sweep.igs");
            checkReadBack(r, forms, name, step ? Format::Step : Format::Iges, 1.0,
                          step ? std::vector<std::string>{} : igesNotices(forms));
            std::vector<Point3> points;
            for (const Handle(Geom_Surface) & s : r.surfaces) {
                if (s.IsNull()) continue;
                double u0 = 0, u1 = 0, v0 = 0, v1 = 0;
                s->Bounds(u0, u1, v0, v1);
                for (const double u : at.u)
                    for (const double v : at.v)
                        if (u >= u0 && u <= u1 && v >= v0 && v <= v1) {
                            const gp_Pnt p = s->Value(u, v);
                            points.emplace_back(p.X(), p.Y(), p.Z());
                        }
            }
            EXPECT_LE(farthestVertex(mesh.mesh, points), tolerance) << (step ? "STEP" : "IGES");
        }
    }
}

/// Random curves and surfaces of degree 1 to 7, polynomial and rational,
/// clamped and unclamped, one object each, some with names that need
/// escaping or are long.
std::vector<ExactForm> randomForms(std::uint64_t seed) {
    Rng rng(seed);
    std::vector<ExactForm> forms;
    const char* const names[] = {"c", "it's", "Bézier ∂", "", "a,b;c"};
    for (int k = 0; k < 40; ++k) {
        ExactForm f;
        f.name = k == 7 ? std::string(150, 'n') : names[k % 5] + std::to_string(k);  // one longer than a record
        RandomSplineShape shape;
        shape.maxDegree = 7;
        if (k % 2 == 0) {
            f.curves.push_back(randomNurbs(rng, k % 4 == 0, shape));
        } else {
            const Nurbs a = randomNurbs(rng, false, shape), b = randomNurbs(rng, false, shape);
            NurbsSurface s{a.degree, b.degree, a.knots, b.knots, {}, {}};
            for (std::size_t n = 0; n < s.countU() * s.countV(); ++n) {
                s.points.push_back(rng.point(-1.0, 1.0));
                if (k % 4 == 1) s.weights.push_back(std::exp(rng.uniform(std::log(0.25), std::log(4.0))));
            }
            f.surfaces.push_back(std::move(s));
        }
        forms.push_back(std::move(f));
    }
    return forms;
}

TEST(OcctStepOracle, RandomNurbsReadBackExactly) {
    checkReadBack(readStep(stepText(randomForms(12)), "random.stp"), randomForms(12), "random", Format::Step);
}

TEST(OcctIgesOracle, RandomNurbsReadBackExactly) {
    const std::vector<ExactForm> forms = randomForms(12);
    checkReadBack(readIges(igesText(forms), "random.igs"), forms, "random", Format::Iges, 1.0, igesNotices(forms));
}

/// The units and the millimetres in each.
const std::pair<LengthUnit, double> kUnits[] = {{LengthUnit::Micron, 0.001},
                                                {LengthUnit::Centimetre, 10.0},
                                                {LengthUnit::Inch, 25.4},
                                                {LengthUnit::Foot, 304.8},
                                                {LengthUnit::Metre, 1000.0}};

TEST(OcctStepOracle, UnitsScaleToTheReadersMillimetres) {
    const std::vector<ExactForm> forms = randomForms(5);
    for (const auto& [unit, mm] : kUnits) {
        StepOptions options = stepOptions();
        options.unit = unit;
        checkReadBack(readStep(stepText(forms, options), "unit.stp"), forms, "unit", Format::Step, mm);
    }
}

TEST(OcctIgesOracle, UnitsScaleToTheReadersMillimetres) {
    const std::vector<ExactForm> forms = randomForms(5);
    for (const auto& [unit, mm] : kUnits) {
        IgesOptions options = igesOptions();
        options.unit = unit;
        checkReadBack(readIges(igesText(forms, options), "unit.igs"), forms, "unit", Format::Iges, mm,
                      igesNotices(forms));
    }
}

}  // namespace
}  // namespace swept::test
