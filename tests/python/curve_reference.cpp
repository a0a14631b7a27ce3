// The C++ library's answers for one curve of a model, for the Python tests
// to compare the bindings with (tests/python/test_against_cxx.py):
//
//   curve_reference MODEL.swp NAME [T ...]
//
// prints, one item a line, every number with 17 significant digits:
//   domain LO HI
//   eval T X Y Z DX DY DZ DDX DDY DDZ CURVATURE     (for each T)
//   length L                                        (the whole curve, tol 1e-9)
//   box LOX LOY LOZ HIX HIY HIZ
//   joint U LEVEL                                   (each joint)
//   sample U X Y Z                                  (the model's samples)
//   flat U X Y Z                                    (flattened within 1e-3)
//   nearest QX QY QZ T DISTANCE                     (for the query points (1, 1, 0) and (-1, 2, 0.5))
// The evaluation goes through the curve's own form: the B-spline or NURBS of
// nurbsOfObject (weights 1 as a BSpline), else its Bézier chain.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <variant>

#include "swept/curve/chain_analysis.h"
#include "swept/curve/differential.h"
#include "swept/curve/nearest.h"
#include "swept/io/read_file.h"
#include "swept/scene/build.h"
#include "swept/scene/object_kinds.h"
#include "swept/scene/swp_parse.h"

using namespace swept;

namespace {

void print(const char* tag, std::initializer_list<double> values) {
    std::printf("%s", tag);
    for (double v : values) std::printf(" %.17g", v);
    std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: curve_reference MODEL.swp NAME [T ...]\n");
        return 2;
    }
    const auto text = readFile(argv[1]);
    if (!text) {
        std::fprintf(stderr, "%s\n", text.error().message.c_str());
        return 1;
    }
    const ParseResult parsed = parseSwp(*text, argv[1]);
    if (!parsed.model) {
        for (const Diagnostic& d : parsed.errors) std::fprintf(stderr, "%s\n", formatDiagnostic(d).c_str());
        return 1;
    }
    const SwpModel& model = *parsed.model;
    const auto index = model.find(argv[2]);
    if (!index) {
        std::fprintf(stderr, "no object %s\n", argv[2]);
        return 1;
    }
    const SwpObject& o = model.objects[*index];
    const BezierChain chain = chainOfObject(o);
    std::variant<BSpline, Nurbs, BezierChain> exact = chain;
    const KindFamily family = familyOf(o.kind);
    if (family == KindFamily::BSpline || family == KindFamily::Nurbs) {
        Nurbs n = nurbsOfObject(o);
        bool ones = true;
        for (double w : n.weights) ones = ones && w == 1.0;
        if (ones)
            exact = BSpline{n.degree, n.knots, n.points};
        else
            exact = n;
    }
    std::visit(
        [&](const auto& c) {
            const Interval d = domainOf(c);
            print("domain", {d.lo, d.hi});
            for (int i = 3; i < argc; ++i) {
                const double t = std::strtod(argv[i], nullptr);
                const Point3 p = evalAt(c, t);
                const Vec3 d1 = derivativeAt(c, t), d2 = secondDerivativeAt(c, t);
                print("eval", {t, p.x, p.y, p.z, d1.x, d1.y, d1.z, d2.x, d2.y, d2.z, curvature(d1, d2)});
            }
            for (const Point3& q : {Point3(1.0, 1.0, 0.0), Point3(-1.0, 2.0, 0.5)}) {
                Point3 query = q;
                if (isPlanarCurve(o.kind)) query.z = 0.0;
                const Nearest n = nearestPoint(c, query);
                print("nearest", {query.x, query.y, query.z, n.t, std::sqrt(n.distanceSquared)});
            }
        },
        exact);
    print("length", {chainArcLength(chain, 1e-9)});
    const Box3 box = chainBoundingBox(chain);
    print("box", {box.lo.x, box.lo.y, box.lo.z, box.hi.x, box.hi.y, box.hi.z});
    for (const ChainJoint& j : analyzeJoints(chain))
        std::printf("joint %.17g %s\n", j.u, std::string(nameOf(j.continuity.level)).c_str());
    for (const CurveSample& s : sampleObject(o)) print("sample", {s.u, s.position.x, s.position.y, s.position.z});
    SwpObject flat = o;
    flat.steps = 1;
    BuildOptions options;
    options.tolerance = 1e-3;
    for (const CurveSample& s : sampleObject(flat, options))
        print("flat", {s.u, s.position.x, s.position.y, s.position.z});
    return 0;
}
