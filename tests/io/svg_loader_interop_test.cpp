// swept's SVG reading against three.js's SVGLoader (npm three 0.188.0, run by
// node through tests/interop/svg_loader.mjs with the DOM of @xmldom/xmldom),
// a reader written apart from svgpath: for every file of tests/data/svg and
// tests/data/svg/filled, every figure's fill rule, subpaths and pieces.
// Lines and Béziers must have the same control points within 1e-9. SVGLoader
// keeps an arc as one EllipseCurve where swept has n rational quadratics of
// equal parametric angle δ = Δ/n; the point of piece k at t lies at angle
//   θ(k, t) = θ1 + (k + 1/2) δ + 2 atan((2t - 1) tan(δ/4))
// (the rational quadratic with middle weight cos(δ/2) maps t to that angle
// of its unit-circle arc), which is EllipseCurve.getPoint(f) for
// f = (θ(k, t) - θ1) / Δ: at t = 0, 1/4, 1/2, 3/4, 1 of every piece the
// points must agree within 1e-9, against the arc in the element's user space
// mapped by the element's matrix, and against the EllipseCurve SVGLoader
// transformed itself where its transform is the image (see QUIRK in
// svg_loader.mjs: one of its steps gives another ellipse, which is then
// shown to be off; the other gives the right ellipse with its angles kept,
// so swept's points must lie on it). Where the readers differ by design:
//  - SVGLoader ignores the root's viewBox: its points are mapped here by the
//    viewBox transform (xMidYMid meet, what these files use) before comparing;
//  - it draws a rect's rounded corners as cubics with handles
//    1 - 0.551915024494 of the radius in (Spencer Mortensen's circle cubic,
//    radial error at most 1.96e-4 of the radius): their ends must be swept's
//    exactly and their middles within 2e-4 of the corner's chord of swept's;
//  - it joins an arc to the point before it by a LineCurve where the arc's
//    computed start differs from it in the last bits, and writes the
//    zero-length sides of a rect whose corners meet: lines of length at
//    most 1e-9 are left out on both sides;
//  - its S and T reflect the last control point of whatever curve came
//    before; SVG (and swept) only that of a curve of the same kind, else the
//    first control point is the current point: where the two differ there,
//    each must have followed its own rule, and the other points must agree;
//  - its half ellipses (every arc whose radii are scaled up is one) are
//    accurate to about √ε only: compared within 1e-6 of the chord;
//  - it marks a subpath closed only for Z and polygons (autoClose), not for
//    rects, circles and ellipses, which end where they start: those count
//    as closed, as SVG and swept have them; a closed subpath's last piece
//    in swept is the closing line where the ends are apart.
// Skipped without node or the packages, unless SWEPT_REQUIRE_INTEROP=1 asks
// for them: then a failure.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "swept/io/svg_read.h"
#include "test_support.h"

namespace swept::test {
namespace {

/// An EllipseCurve: getPoint(f) is c + R(rotation) (rx cos a, ry sin a),
/// a = start + f·delta.
struct LoaderEllipse {
    Point2 centre{0.0};
    double rx = 0.0, ry = 0.0, rotation = 0.0, start = 0.0, delta = 0.0;

    [[nodiscard]] Point2 at(double f) const {
        const double a = start + f * delta;
        const Point2 local{rx * std::cos(a), ry * std::sin(a)};
        const double c = std::cos(rotation), s = std::sin(rotation);
        return centre + Point2{c * local.x - s * local.y, s * local.x + c * local.y};
    }
    /// Distance-like residual of a point from the whole ellipse: the point
    /// in the ellipse's axes, (|q| - 1) scaled by the smaller radius (a
    /// lower bound's order of the true distance, 0 exactly on it).
    [[nodiscard]] double offEllipse(const Point2& p) const {
        const double c = std::cos(rotation), s = std::sin(rotation);
        const Point2 d = p - centre;
        const Point2 q{(c * d.x + s * d.y) / rx, (-s * d.x + c * d.y) / ry};
        return std::abs(glm::length(q) - 1.0) * std::min(rx, ry);
    }
};

struct LoaderCurve {
    char kind = 'L';          ///< L, Q, C or E
    std::vector<Point2> cp;   ///< L, Q, C: the control points; E: its ends (the user-space arc's, mapped)
    LoaderEllipse ellipse;    ///< E: after SVGLoader's transform
    LoaderEllipse before;     ///< E: in the element's user space
    std::string quirk = "-";  ///< E: see svg_loader.mjs
    std::vector<Point2> samples, beforeSamples;  ///< E: getPoint(j / 24)
};

struct LoaderSubpath {
    bool autoClose = false;
    std::vector<LoaderCurve> curves;
};

struct LoaderPath {
    std::string id, rule, element;
    double matrix[6] = {1, 0, 0, 1, 0, 0};  ///< SVG's matrix(a b c d e f)
    std::vector<LoaderSubpath> subpaths;

    [[nodiscard]] Point2 apply(const Point2& p) const {
        return {matrix[0] * p.x + matrix[2] * p.y + matrix[4], matrix[1] * p.x + matrix[3] * p.y + matrix[5]};
    }
};

std::vector<Point2> readPairs(std::istringstream& in) {
    std::vector<Point2> points;
    for (double x = 0, y = 0; in >> x >> y;) points.push_back({x, y});
    return points;
}

LoaderEllipse readEllipse(std::istringstream& in) {
    LoaderEllipse e;
    in >> e.centre.x >> e.centre.y >> e.rx >> e.ry >> e.rotation >> e.start >> e.delta;
    return e;
}

/// SVGLoader's reading of a file, its lines of length at most 1e-9 and its
/// empty subpaths left out.
std::vector<LoaderPath> loaderPaths(const std::string& file) {
    const std::string script = std::string(SWEPT_SOURCE_DIR) + "/tests/interop/svg_loader.mjs";
    const std::optional<std::string> out = commandOutput("node '" + script + "' '" + file + "'");
    EXPECT_TRUE(out) << "svg_loader.mjs failed on " << file;
    std::istringstream lines(out.value_or(""));
    std::vector<LoaderPath> paths;
    std::string line;
    while (std::getline(lines, line)) {
        std::istringstream in(line);
        std::string op;
        in >> op;
        if (op == "path") {
            paths.emplace_back();
            in >> paths.back().id >> paths.back().rule >> paths.back().element;
            if (paths.back().id == "-") paths.back().id.clear();
            continue;
        }
        if (paths.empty()) continue;
        LoaderPath& p = paths.back();
        if (op == "matrix") {
            for (double& m : p.matrix) in >> m;
        } else if (op == "subpath") {
            int autoClose = 0;
            in >> autoClose;
            p.subpaths.push_back({autoClose != 0, {}});
        } else if (op == "L" || op == "Q" || op == "C") {
            LoaderCurve c;
            c.kind = op[0];
            c.cp = readPairs(in);
            if (c.kind == 'L' && glm::length(c.cp[1] - c.cp[0]) <= 1e-9) continue;
            p.subpaths.back().curves.push_back(c);
        } else if (op == "E") {
            LoaderCurve c;
            c.kind = 'E';
            c.ellipse = readEllipse(in);
            in >> c.quirk;
            p.subpaths.back().curves.push_back(c);
        } else if (op == "S") {
            p.subpaths.back().curves.back().samples = readPairs(in);
        } else if (op == "U") {
            p.subpaths.back().curves.back().before = readEllipse(in);
        } else if (op == "V") {
            p.subpaths.back().curves.back().beforeSamples = readPairs(in);
        } else {
            ADD_FAILURE() << file << ": svg_loader.mjs printed " << line;
        }
    }
    for (LoaderPath& p : paths)
        for (LoaderSubpath& s : p.subpaths)
            for (LoaderCurve& c : s.curves)
                if (c.kind == 'E') c.cp = {p.apply(c.before.at(0.0)), p.apply(c.before.at(1.0))};
    for (LoaderPath& p : paths)
        p.subpaths.erase(std::remove_if(p.subpaths.begin(), p.subpaths.end(),
                                        [](const LoaderSubpath& s) { return s.curves.empty(); }),
                         p.subpaths.end());
    return paths;
}

/// The root's viewBox transform, V(x, y) = (sx x + tx, sy y + ty), for
/// xMidYMid meet (the default, and what the corpus uses); the identity
/// without a viewBox or without both width and height (readSvg's rule).
struct ViewBox {
    double s = 1.0, tx = 0.0, ty = 0.0;
};

ViewBox viewBoxOf(const std::string& text, const SvgRead& read) {
    const std::size_t open = text.find("<svg");
    const std::string tag = open == std::string::npos ? "" : text.substr(open, text.find('>', open) - open);
    const std::size_t at = tag.find("viewBox=\"");
    if (at == std::string::npos || read.width <= 0.0 || read.height <= 0.0) return {};
    EXPECT_EQ(tag.find("preserveAspectRatio"), std::string::npos) << "only xMidYMid meet is mapped here";
    std::string numbers = tag.substr(at + 9, tag.find('"', at + 9) - at - 9);
    std::replace(numbers.begin(), numbers.end(), ',', ' ');
    std::istringstream in(numbers);
    double x = 0, y = 0, w = 1, h = 1;
    in >> x >> y >> w >> h;
    const double s = std::min(read.width / w, read.height / h);
    return {s, (read.width - s * w) / 2.0 - s * x, (read.height - s * h) / 2.0 - s * y};
}

bool isZeroLine(const BezierPiece& p) {
    return p.degree() == 1 && !p.rational() && glm::length(p.cp[1] - p.cp[0]) <= 1e-9;
}

/// The largest differences seen, for the report.
struct Agreement {
    double points = 0.0;         ///< control points and arc points, against the user-space arc mapped
    double halfTurns = 0.0;      ///< the same for half ellipses, over the chord (see kHalfTurnTolerance)
    double transformed = 0.0;    ///< arc points against SVGLoader's own transformed EllipseCurve
    double onEllipse = 0.0;      ///< arc points off SVGLoader's ellipse where it kept the angles
    double corners = 0.0;        ///< rect corners' middles against SVGLoader's cubics, over the chord
    double quirkOff = INFINITY;  ///< the least error of an arc SVGLoader's transform gets wrong
    std::size_t pieces = 0, arcs = 0, quirks = 0, smooth = 0;
};

/// SVGLoader's arc of a half ellipse (|Δ| = 180°, as every arc whose radii
/// are scaled up to reach its end is): it finds the centre through
/// sqrt(max(0, pq)) with pq = 0 up to rounding, and the angles through
/// acos of a cosine near -1, and both turn a rounding error ε into about
/// √ε (1.5e-8): there its points are compared within 1e-6 of the chord.
constexpr double kHalfTurnTolerance = 1e-6;

/// Compares one subpath; `toModel` maps a point of SVGLoader's into swept's
/// model space.
template <class ToModel>
void compareSubpath(const LoaderPath& path, const LoaderSubpath& want, const FigurePath& got, ToModel toModel,
                    Agreement& agreement) {
    std::vector<BezierPiece> pieces;
    for (const BezierPiece& p : got.chain.pieces)
        if (!isZeroLine(p)) pieces.push_back(p);
    const bool shapeElement = path.element == "rect" || path.element == "circle" || path.element == "ellipse";
    EXPECT_EQ(got.closed, want.autoClose || shapeElement);
    const Point2 first = want.curves.front().cp.front(), last = want.curves.back().cp.back();
    const bool closingLine = got.closed && glm::length(toModel(last) - toModel(first)) > 1e-9;
    std::size_t k = 0;
    const auto distance = [&](const Point3& a, const Point2& b) { return glm::length(a - toModel(b)); };
    const auto near = [&](const Point3& a, const Point2& b, const char* what, double tol = 1e-9) {
        const double d = distance(a, b);
        if (tol == 1e-9) agreement.points = std::max(agreement.points, d);
        EXPECT_LE(d, tol) << what << " of piece " << k << ": " << a.x << " " << a.y;
    };
    // SVGLoader starts a curve where the one before ended, as it computed
    // it: after a half ellipse, within that arc's tolerance.
    double startTol = 1e-9;
    bool previousSmoothQuirk = false;
    for (std::size_t ci = 0; ci < want.curves.size(); ++ci) {
        const LoaderCurve& c = want.curves[ci];
        ASSERT_LT(k, pieces.size()) << "swept has fewer pieces";
        if (c.kind != 'E') {
            const BezierPiece& p = pieces[k];
            bool smoothQuirk = false;
            if (c.kind == 'C' && p.rational() && p.degree() == 2) {
                // A rect's corner: SVGLoader's cubic against swept's exact arc.
                ASSERT_EQ(path.element, "rect") << "a cubic for an arc, piece " << k;
                near(p.cp.front(), c.cp.front(), "corner start", startTol);
                near(p.cp.back(), c.cp.back(), "corner end");
                const double chord = glm::length(p.cp.back() - p.cp.front());
                const Point2 cubicMiddle = 0.125 * (c.cp[0] + c.cp[3]) + 0.375 * (c.cp[1] + c.cp[2]);
                const double off = glm::length(bernsteinPoint(p, 0.5) - toModel(cubicMiddle)) / chord;
                agreement.corners = std::max(agreement.corners, off);
                EXPECT_LE(off, 2e-4) << "corner middle of piece " << k;
            } else {
                ASSERT_EQ(p.cp.size(), c.cp.size()) << "piece " << k << " of kind " << c.kind;
                EXPECT_FALSE(p.rational()) << "piece " << k;
                // S and T: SVG reflects the previous control point only after
                // a curve of the same kind (C or S for S, Q or T for T), else
                // the first control point is the current point; SVGLoader
                // reflects the last one of whatever curve came before. Where
                // swept's first control point is the current point or its own
                // reflection and SVGLoader's is its own, each followed its rule.
                if (c.kind != 'L' && ci > 0 && k > 0 && distance(p.cp[1], c.cp[1]) > 1e-9) {
                    const LoaderCurve& before = want.curves[ci - 1];
                    const BezierPiece& sweptBefore = pieces[k - 1];
                    const bool loaderReflects =
                        (before.kind == 'Q' || before.kind == 'C') &&
                        glm::length(c.cp[1] - (2.0 * c.cp[0] - before.cp[before.cp.size() - 2])) <= 1e-9;
                    const Point3 sweptReflection = 2.0 * p.cp[0] - sweptBefore.cp[sweptBefore.cp.size() - 2];
                    const bool sweptFollowsSvg =
                        glm::length(p.cp[1] - p.cp[0]) <= 1e-9 ||
                        (sweptBefore.degree() == p.degree() && glm::length(p.cp[1] - sweptReflection) <= 1e-9);
                    smoothQuirk =
                        loaderReflects && sweptFollowsSvg && (before.cp.size() != c.cp.size() || previousSmoothQuirk);
                }
                for (std::size_t i = 0; i < c.cp.size(); ++i)
                    if (!(smoothQuirk && i == 1)) near(p.cp[i], c.cp[i], "control point", i == 0 ? startTol : 1e-9);
                agreement.smooth += smoothQuirk ? 1 : 0;
            }
            previousSmoothQuirk = smoothQuirk;
            startTol = 1e-9;
            ++k;
            ++agreement.pieces;
            continue;
        }
        previousSmoothQuirk = false;
        // getPoint as reimplemented here is SVGLoader's own.
        ASSERT_EQ(c.samples.size(), 25u);
        ASSERT_EQ(c.beforeSamples.size(), 25u);
        for (int j = 0; j <= 24; ++j) {
            EXPECT_LE(glm::length(c.ellipse.at(j / 24.0) - c.samples[std::size_t(j)]), 1e-9) << "sample " << j;
            EXPECT_LE(glm::length(c.before.at(j / 24.0) - c.beforeSamples[std::size_t(j)]), 1e-9) << "sample " << j;
        }
        // The tolerance: 1e-9, or for a half ellipse 1e-6 of the chord.
        const double chord = distance(pieces[k].cp.front(), path.apply(c.before.at(1.0)));
        const bool halfTurn = std::abs(std::abs(c.before.delta) - M_PI) < 1e-6;
        const double tol = halfTurn ? kHalfTurnTolerance * chord : 1e-9;
        // swept's pieces of this arc: n = ceil(|Δ| / 90°) (or the next count,
        // where Δ is a multiple of 90° up to the last bits), the last one
        // ending where the arc ends.
        const Point3 end = toModel(path.apply(c.before.at(1.0)));
        const int n0 = static_cast<int>(std::ceil(std::abs(c.before.delta) / (M_PI / 2.0) - 1e-9));
        int n = 0;
        for (int candidate : {n0, n0 + 1}) {
            if (k + std::size_t(candidate) > pieces.size()) continue;
            bool ok = glm::length(pieces[k + std::size_t(candidate) - 1].cp.back() - end) <= tol;
            for (int i = 0; i < candidate; ++i) ok = ok && pieces[k + std::size_t(i)].rational();
            if (ok) {
                n = candidate;
                break;
            }
        }
        ASSERT_GT(n, 0) << "no run of rational pieces from piece " << k << " ends where the arc does";
        const double delta = c.before.delta, step = delta / n;
        double worstTransformed = 0.0;
        for (int i = 0; i < n; ++i, ++k) {
            const BezierPiece& p = pieces[k];
            for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
                const double f = (i + 0.5) / n + 2.0 * std::atan((2.0 * t - 1.0) * std::tan(step / 4.0)) / delta;
                const Point3 q = bernsteinPoint(p, t);
                const double d = distance(q, path.apply(c.before.at(f)));
                if (halfTurn)
                    agreement.halfTurns = std::max(agreement.halfTurns, d / chord);
                else
                    agreement.points = std::max(agreement.points, d);
                EXPECT_LE(d, tol) << "arc point of piece " << k << " at " << t << ": " << q.x << " " << q.y;
                worstTransformed = std::max(worstTransformed, distance(q, c.ellipse.at(f)));
                if (c.quirk == "skew-angles-kept") {
                    // The model point back in SVGLoader's space, then on its ellipse.
                    const Point3 zero = toModel({0.0, 0.0}), ex = toModel({1.0, 0.0}) - zero,
                                 ey = toModel({0.0, 1.0}) - zero;
                    const Point2 inLoader{(q.x - zero.x) / ex.x, (q.y - zero.y) / ey.y};
                    const double off = c.ellipse.offEllipse(inLoader) * std::abs(ex.x);
                    if (!halfTurn) agreement.onEllipse = std::max(agreement.onEllipse, off);
                    EXPECT_LE(off, tol) << "arc point off SVGLoader's ellipse, piece " << k;
                }
            }
            ++agreement.pieces;
        }
        ++agreement.arcs;
        startTol = tol;
        if (c.quirk == "-") {
            agreement.transformed = std::max(agreement.transformed, halfTurn ? 0.0 : worstTransformed);
            EXPECT_LE(worstTransformed, tol) << "SVGLoader's transformed arc ending at piece " << k;
        } else {
            ++agreement.quirks;
            if (c.quirk == "noskew-nonuniform") agreement.quirkOff = std::min(agreement.quirkOff, worstTransformed);
        }
    }
    if (closingLine) {
        ASSERT_LT(k, pieces.size()) << "no closing line";
        near(pieces[k].cp.front(), last, "closing line start", startTol);
        near(pieces[k].cp.back(), first, "closing line end");
        ++k;
    }
    EXPECT_EQ(k, pieces.size()) << "swept has more pieces";
}

TEST(SvgReadInterop, EveryPieceAsThreeSvgLoaderReadsIt) {
    SWEPT_REQUIRE_NODE_PACKAGE("three", "0.188.0");
    SWEPT_REQUIRE_NODE_PACKAGE("@xmldom/xmldom", "0.9.12");
    const std::vector<std::string> names = svgCorpus(true);
    const std::vector<std::filesystem::path> files(names.begin(), names.end());
    ASSERT_GE(files.size(), 8u);
    Agreement agreement;
    for (const std::filesystem::path& file : files) {
        SCOPED_TRACE(file.filename().string());
        const std::optional<std::string> text = readFile(file.string());
        ASSERT_TRUE(text);
        const SvgRead read = readSvg(*text, file.filename().string());
        ASSERT_TRUE(read.errors.empty()) << formatDiagnostic(read.errors.front());
        const ViewBox v = viewBoxOf(*text, read);
        const auto toModel = [&](const Point2& p) { return Point3{v.s * p.x + v.tx, -(v.s * p.y + v.ty), 0.0}; };
        const std::vector<LoaderPath> expected = loaderPaths(file.string());
        ASSERT_EQ(read.figures.size(), expected.size());
        for (std::size_t f = 0; f < expected.size(); ++f) {
            const Figure& got = read.figures[f];
            const LoaderPath& want = expected[f];
            SCOPED_TRACE(want.id);
            EXPECT_EQ(got.name, want.id);
            EXPECT_EQ(got.rule == FillRule::EvenOdd ? "evenodd" : "nonzero", want.rule);
            ASSERT_EQ(got.paths.size(), want.subpaths.size());
            for (std::size_t s = 0; s < want.subpaths.size(); ++s) {
                SCOPED_TRACE("subpath " + std::to_string(s));
                compareSubpath(want, want.subpaths[s], got.paths[s], toModel, agreement);
            }
        }
    }
    EXPECT_GT(agreement.pieces, 150u);
    EXPECT_GT(agreement.arcs, 30u);
    // The quirk is real where it is named: SVGLoader's ellipse is off.
    EXPECT_GT(agreement.quirks, 0u);
    EXPECT_GT(agreement.quirkOff, 1e-3);
    EXPECT_GT(agreement.smooth, 0u);
    std::printf(
        "SVGLoader: %zu pieces (%zu arcs), largest difference %s, half ellipses %s of the chord; "
        "own transformed arcs %s; on its ellipse where it kept the angles %s; rect corners %s of the "
        "chord; %zu S/T after another kind; %zu arcs it transforms by a quirk, the least off by %s\n",
        agreement.pieces, agreement.arcs, scientific(agreement.points).c_str(), scientific(agreement.halfTurns).c_str(),
        scientific(agreement.transformed).c_str(), scientific(agreement.onEllipse).c_str(),
        scientific(agreement.corners).c_str(), agreement.smooth, agreement.quirks,
        scientific(agreement.quirkOff).c_str());
}

}  // namespace
}  // namespace swept::test
