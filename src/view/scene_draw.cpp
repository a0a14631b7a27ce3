#include "swept/view/scene_draw.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <iterator>
#include <utility>

#include <glm/geometric.hpp>

#include "swept/math/constants.h"
#include "swept/scene/object_kinds.h"
#include "swept/surface/sweep.h"
#include "swept/view/control_handles.h"

namespace swept {

namespace {

/// The layers by name, in the order the error message lists them.
struct LayerName {
    const char* name;
    bool ShowLayers::*flag;
};
constexpr LayerName kLayerNames[] = {
    {"surfaces", &ShowLayers::surfaces},
    {"wireframe", &ShowLayers::wireframe},
    {"normals", &ShowLayers::normals},
    {"curves", &ShowLayers::curves},
    {"frames", &ShowLayers::frames},
    {"controls", &ShowLayers::controls},
    {"grid", &ShowLayers::grid},
    {"axes", &ShowLayers::axes},
    {"orientation", &ShowLayers::orientation},
    {"shadow", &ShowLayers::shadow},
};

}  // namespace

std::optional<ShowLayers> parseShowLayers(const std::string& text, std::string& error) {
    ShowLayers show;
    for (const LayerName& layer : kLayerNames) show.*layer.flag = false;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t end = std::min(text.find(',', start), text.size());
        const std::string word = text.substr(start, end - start);
        const auto* layer = std::find_if(std::begin(kLayerNames), std::end(kLayerNames),
                                         [&](const LayerName& l) { return word == l.name; });
        if (layer != std::end(kLayerNames)) {
            show.*layer->flag = true;
        } else if (!word.empty() || text.empty()) {
            if (word.empty()) {
                error = "no layer named";
            } else {
                error = "unknown layer '" + word + "' (expected ";
                for (const LayerName& l : kLayerNames) error += std::string(&l == kLayerNames ? "" : ", ") + l.name;
                error += ")";
            }
            return std::nullopt;
        }
        start = end + 1;
    }
    return show;
}

namespace {

glm::vec3 toFloat(const Point3& p) noexcept { return glm::vec3(p); }

/// 1, 2 or 5 times a power of ten, the nearest at or above x (> 0).
double niceStep(double x) noexcept {
    const double p = std::pow(10.0, std::floor(std::log10(x)));
    const double m = x / p;
    return (m <= 1.0 ? 1.0 : m <= 2.0 ? 2.0 : m <= 5.0 ? 5.0 : 10.0) * p;
}

/// One sampled curve waiting for the box to be known, placed where its
/// surface puts it.
struct CurveItem {
    std::size_t object = 0;
    SampledCurve sampled;
    std::optional<ProfilePlacement> placement;
    [[nodiscard]] Point3 place(const Point3& p) const noexcept {
        return placement ? placeProfilePoint(*placement, p) : p;
    }
};

void addSegment(DrawLines& lines, const glm::vec3& a, const glm::vec3& b, const Rgba& color) {
    lines.points.push_back(a);
    lines.points.push_back(b);
    lines.colors.push_back(color);
    lines.colors.push_back(color);
}

/// The median length of the mesh's triangle edges (each edge counted once
/// per triangle); 0 for a mesh without triangles.
double medianEdgeLength(const Mesh& mesh) {
    std::vector<double> lengths;
    lengths.reserve(mesh.indices.size());
    for (std::size_t c = 0; c + 2 < mesh.indices.size(); c += 3)
        for (int k = 0; k < 3; ++k) {
            const glm::vec3& a = mesh.positions[mesh.indices[c + k]];
            const glm::vec3& b = mesh.positions[mesh.indices[c + (k + 1) % 3]];
            lengths.push_back(double(glm::length(b - a)));
        }
    if (lengths.empty()) return 0.0;
    auto mid = lengths.begin() + std::ptrdiff_t(lengths.size() / 2);
    std::nth_element(lengths.begin(), mid, lengths.end());
    return *mid;
}

/// The distinct (position, normal) pairs of a mesh's corners, in order.
std::vector<std::uint64_t> normalPairs(const Mesh& mesh) {
    std::vector<std::uint64_t> pairs;
    if (mesh.normalIndices.empty()) {
        for (std::uint32_t v = 0; v < mesh.positions.size() && v < mesh.normals.size(); ++v)
            pairs.push_back((std::uint64_t(v) << 32) | v);
        return pairs;
    }
    pairs.resize(mesh.indices.size());
    for (std::size_t c = 0; c < mesh.indices.size(); ++c)
        pairs[c] = (std::uint64_t(mesh.indices[c]) << 32) | mesh.normalIndex(c);
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    return pairs;
}

/// Vertex normals as segments `length` long, every k-th pair so that at most
/// `most` are drawn (pairs run along the mesh's rings, so every k-th is
/// spread over the whole surface).
DrawLines vertexNormals(const Mesh& mesh, float length, std::size_t most, const Rgba& color) {
    DrawLines lines;
    lines.topology = DrawLines::Topology::Segments;
    lines.colors = {color};
    if (mesh.normals.empty()) return lines;
    const std::vector<std::uint64_t> pairs = normalPairs(mesh);
    const std::size_t stride = most == 0 ? pairs.size() + 1 : (pairs.size() + most - 1) / most;
    lines.points.reserve(2 * (pairs.size() / std::max<std::size_t>(stride, 1) + 1));
    for (std::size_t k = 0; k < pairs.size(); k += std::max<std::size_t>(stride, 1)) {
        const auto p = std::uint32_t(pairs[k] >> 32), n = std::uint32_t(pairs[k] & 0xffffffffu);
        lines.points.push_back(mesh.positions[p]);
        lines.points.push_back(mesh.positions[p] + length * mesh.normals[n]);
    }
    return lines;
}

/// The ground's height along the up axis and the two axes across it.
struct Ground {
    int up = 1, a = 0, b = 2;  // coordinates: up, and the plane's two
};

Ground groundOf(UpAxis up) noexcept { return up == UpAxis::Z ? Ground{2, 0, 1} : Ground{1, 0, 2}; }

glm::vec3 groundPoint(const Ground& g, double a, double b, double h) noexcept {
    glm::vec3 p(0.0f);
    p[g.a] = float(a);
    p[g.b] = float(b);
    p[g.up] = float(h);
    return p;
}

/// A soft shadow under the box: an ellipse over the box's footprint, 15 %
/// larger, darkest at the centre and fading to nothing at its rim
/// (opacity (1 - r^2)^2, r the ellipse's radius fraction).
void addShadow(DrawList& list, const Box3& box, const Ground& g, const Rgba& color) {
    const Point3 c = box.center();
    const double ra = std::max(0.575 * (box.hi[g.a] - box.lo[g.a]), 1e-9);
    const double rb = std::max(0.575 * (box.hi[g.b] - box.lo[g.b]), 1e-9);
    const double h = box.lo[g.up];
    constexpr int kRings = 12, kSectors = 64;
    DrawShade shade;
    auto vertex = [&](int ring, int sector) {
        const double r = double(ring) / kRings, t = kTwoPi * sector / kSectors;
        shade.points.push_back(groundPoint(g, c[g.a] + r * ra * std::cos(t), c[g.b] + r * rb * std::sin(t), h));
        Rgba k = color;
        k.a = float(color.a * (1.0 - r * r) * (1.0 - r * r));
        shade.colors.push_back(k);
    };
    for (int ring = 0; ring < kRings; ++ring)
        for (int sector = 0; sector < kSectors; ++sector) {
            vertex(ring, sector);
            vertex(ring + 1, sector);
            vertex(ring + 1, sector + 1);
            if (ring == 0) continue;
            vertex(ring, sector);
            vertex(ring + 1, sector + 1);
            vertex(ring, sector + 1);
        }
    list.shades.push_back(std::move(shade));
}

void addGrid(DrawList& list, const Box3& box, const Ground& g, const DrawPalette& palette) {
    const Point3 c = box.center();
    const double size =
        std::max({box.hi[g.a] - box.lo[g.a], box.hi[g.b] - box.lo[g.b], 0.5 * (box.hi[g.up] - box.lo[g.up]), 1e-6});
    const double step = niceStep(size / 8.0);
    const auto half = int(std::ceil(0.75 * size / step));
    const double a0 = std::round(c[g.a] / step) * step, b0 = std::round(c[g.b] / step) * step;
    const double h = box.lo[g.up];
    DrawLines grid;
    grid.topology = DrawLines::Topology::Segments;
    for (int k = -half; k <= half; ++k) {
        const double a = a0 + k * step, b = b0 + k * step;
        const bool majorA = std::fmod(std::abs(std::round(a / step)), 5.0) == 0.0;
        const bool majorB = std::fmod(std::abs(std::round(b / step)), 5.0) == 0.0;
        const double lo = -half * step, hi = half * step;
        addSegment(grid, groundPoint(g, a, b0 + lo, h), groundPoint(g, a, b0 + hi, h),
                   majorA ? palette.gridMajor : palette.grid);
        addSegment(grid, groundPoint(g, a0 + lo, b, h), groundPoint(g, a0 + hi, b, h),
                   majorB ? palette.gridMajor : palette.grid);
    }
    list.lines.push_back(std::move(grid));
}

}  // namespace

std::vector<std::size_t> orientationFaults(const Mesh& mesh) {
    std::vector<std::size_t> faces;
    const std::size_t nf = mesh.triangleCount();
    const bool normals = mesh.normalIndices.empty() ? mesh.normals.size() == mesh.positions.size()
                                                    : mesh.normalIndices.size() <= mesh.indices.size();
    for (const std::uint32_t i : mesh.indices)
        if (i >= mesh.positions.size()) return faces;  // not a mesh to judge face by face
    // Inverted: the geometric normal against the mean of the vertex normals.
    for (std::size_t f = 0; f < nf && normals; ++f) {
        const glm::dvec3 a(mesh.positions[mesh.indices[3 * f]]), b(mesh.positions[mesh.indices[3 * f + 1]]),
            d(mesh.positions[mesh.indices[3 * f + 2]]);
        glm::dvec3 mean(0.0);
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t n = mesh.normalIndex(3 * f + std::size_t(k));
            if (n < mesh.normals.size()) mean += glm::dvec3(mesh.normals[n]);
        }
        if (glm::dot(glm::cross(b - a, d - a), mean) < 0.0) faces.push_back(f);
    }
    if (!faces.empty()) return faces;
    // Misoriented: a directed edge (from, to) used by two faces.
    std::vector<std::pair<std::uint64_t, std::size_t>> edges;
    edges.reserve(mesh.indices.size());
    for (std::size_t f = 0; f < nf; ++f)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t from = mesh.indices[3 * f + std::size_t(k)];
            const std::uint32_t to = mesh.indices[3 * f + std::size_t(k + 1) % 3];
            if (from != to) edges.push_back({std::uint64_t(from) << 32 | to, f});
        }
    std::sort(edges.begin(), edges.end());
    for (std::size_t e = 1; e < edges.size(); ++e)
        if (edges[e].first == edges[e - 1].first) {
            faces.push_back(edges[e - 1].second);
            faces.push_back(edges[e].second);
        }
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
    return faces;
}

void markOrientationFaults(DrawList& list, std::size_t mesh, const std::vector<std::size_t>& faces,
                           const DrawPalette& palette) {
    if (faces.empty() || mesh >= list.meshes.size()) return;
    DrawMesh faulty = list.meshes[mesh];
    Mesh& keep = list.meshes[mesh].mesh;
    Mesh& bad = faulty.mesh;
    const bool normals = !keep.normalIndices.empty(), uvs = !keep.uvIndices.empty();
    if (normals) indexEveryNormal(keep);  // faces move: each needs its own
    bad.indices.clear();
    bad.normalIndices.clear();
    bad.uvIndices.clear();
    std::vector<char> isBad(keep.triangleCount(), 0);
    for (const std::size_t f : faces)
        if (f < isBad.size()) isBad[f] = 1;
    // The kept faces move down in place (face f to slot kept <= f, so no
    // face is overwritten before it is read); the faulty ones are appended.
    std::size_t kept = 0;
    for (std::size_t f = 0; f < isBad.size(); ++f) {
        if (isBad[f]) {
            for (std::size_t k = 0; k < 3; ++k) {
                bad.indices.push_back(keep.indices[3 * f + k]);
                if (normals) bad.normalIndices.push_back(keep.normalIndices[3 * f + k]);
                if (uvs) bad.uvIndices.push_back(keep.uvIndices[3 * f + k]);
            }
            continue;
        }
        for (std::size_t k = 0; k < 3; ++k) {
            keep.indices[3 * kept + k] = keep.indices[3 * f + k];
            if (normals) keep.normalIndices[3 * kept + k] = keep.normalIndices[3 * f + k];
            if (uvs) keep.uvIndices[3 * kept + k] = keep.uvIndices[3 * f + k];
        }
        ++kept;
    }
    keep.indices.resize(3 * kept);
    if (normals) keep.normalIndices.resize(3 * kept);
    if (uvs) keep.uvIndices.resize(3 * kept);
    faulty.front = faulty.back = palette.surfaceBack;
    list.meshes.push_back(std::move(faulty));
}

std::optional<ProfilePlacement> profilePlacement(const SwpModel& model, std::size_t curve, const BuildOptions& build,
                                                 const std::vector<std::size_t>& hidden) {
    for (std::size_t i = 0; i < model.objects.size(); ++i) {
        const SwpObject& s = model.objects[i];
        const KindFamily family = familyOf(s.kind);
        if (!isSurface(s.kind) || s.profile.object != curve) continue;
        if (family != KindFamily::Revolution && family != KindFamily::Cylinder) continue;
        if (std::find(hidden.begin(), hidden.end(), i) != hidden.end()) continue;
        ProfilePlacement p;
        p.surface = i;
        if (family == KindFamily::Revolution) {
            p.axis = s.axis;
            p.direction = s.axisDirection.value_or(Vec3(0.0));
            return p;
        }
        if (isFigure(model.objects[s.sweep.object].kind)) continue;  // many paths: no one place
        const SampledCurve sweep = sampleCurve(model, s.sweep.object, build, &s);
        if (sweep.frames.empty()) continue;
        p.revolution = false;
        p.frame = sweep.frames.front();
        return p;
    }
    return std::nullopt;
}

Point3 placeProfilePoint(const ProfilePlacement& placement, const Point3& p) noexcept {
    if (!placement.revolution) return placeInFrame(p, placement.frame);
    return placement.direction != Vec3(0.0) ? placeOnRevolution(p, placement.direction)
                                            : placeOnRevolution(p, placement.axis);
}

SceneDraw buildSceneDraw(const SwpModel& model, const BuildOptions& build, const DrawOptions& options) {
    SceneDraw out;
    DrawList& list = out.list;
    const ShowLayers& show = options.show;
    const DrawPalette& pal = options.palette;
    const std::size_t n = model.objects.size();
    std::vector<bool> hidden(n, false);
    for (const std::size_t h : options.hidden)
        if (h < n) hidden[h] = true;
    auto selected = [&](std::size_t i) { return options.selectedObject && *options.selectedObject == i; };

    // Geometry first: the box it spans sets the length of frames and normals.
    Box3 box;
    std::vector<CurveItem> curves;
    const bool wantMeshes = show.surfaces || show.wireframe || show.normals;
    const bool wantCurves = show.curves || show.frames || show.controls;
    for (std::size_t i = 0; i < n; ++i) {
        if (hidden[i]) continue;
        const SwpObject& o = model.objects[i];
        if (isFigure(o.kind)) {  // its paths as drawn, in the plane z = 0
            for (const SampledPath& path : sampleFigure(o, build)) {
                DrawLines strip;
                strip.object = i;
                for (const CurveSample& c : path.samples) {
                    box.include(c.position);
                    strip.points.push_back(toFloat(c.position));
                }
                strip.colors = {selected(i) ? pal.highlight : pal.curve};
                if (show.curves) list.lines.push_back(std::move(strip));
            }
            continue;
        }
        if (isCurve(o.kind)) {
            CurveItem item;
            item.object = i;
            if (options.placeProfiles) item.placement = profilePlacement(model, i, build, options.hidden);
            for (const Point3& p : handlesOf(o)) box.include(item.place(p));
            if (!wantCurves) continue;
            item.sampled = sampleCurve(model, i, build);
            if (item.placement) {
                // The samples and their frames moved with the profile: the
                // placement is affine, so vectors move by its linear part.
                const Point3 origin = item.place(Point3(0.0));
                auto turn = [&](const Vec3& v) { return item.place(Point3(v)) - origin; };
                for (CurveSample& s : item.sampled.samples) s.position = item.place(s.position);
                for (Frame& f : item.sampled.frames) {
                    f.origin = item.place(f.origin);
                    f.normal = turn(f.normal);
                    f.binormal = turn(f.binormal);
                    f.tangent = turn(f.tangent);
                }
            }
            for (const CurveSample& s : item.sampled.samples) box.include(s.position);
            curves.push_back(std::move(item));
            continue;
        }
        if (!wantMeshes) continue;
        SurfaceReport report;
        report.object = i;
        try {
            SurfaceMesh<float> surface = buildSurface<float>(model, i, build);
            MeshCheck check;
            if (options.checkMeshes) {
                check = checkMesh(surface.mesh);
                report.verdict = judge(check, surface.closed);
                report.checked = true;
            }
            for (const glm::vec3& p : surface.mesh.positions) box.include(Point3(p));
            DrawMesh m;
            m.object = i;
            m.mesh = std::move(surface.mesh);
            m.front = selected(i) ? pal.surfaceSelected : pal.surfaceFront;
            m.back = show.orientation ? pal.surfaceBack : m.front;
            m.filled = show.surfaces;
            m.wireframe = show.wireframe;
            list.meshes.push_back(std::move(m));
            if (check.invertedFaces > 0 || check.misorientedEdges > 0)
                markOrientationFaults(list, list.meshes.size() - 1, orientationFaults(list.meshes.back().mesh), pal);
        } catch (const std::exception& e) {
            report.verdict.ok = false;
            report.error = e.what();
        }
        out.surfaces.push_back(std::move(report));
    }
    list.bounds = box;
    const double diagonal = box.empty() ? 1.0 : std::max(glm::length(box.hi - box.lo), 1e-9);

    if (show.normals) {
        for (const DrawMesh& m : list.meshes) {
            const auto length = float(options.normalLength * medianEdgeLength(m.mesh));
            DrawLines lines = vertexNormals(m.mesh, length, options.maxNormals, pal.normal);
            lines.object = m.object;
            list.lines.push_back(std::move(lines));
        }
    }

    const auto frameLength = float(options.frameLength * diagonal);
    for (const CurveItem& c : curves) {
        const SwpObject& o = model.objects[c.object];
        const bool sel = selected(c.object);
        if (show.curves) {
            DrawLines strip;
            strip.object = c.object;
            strip.points.reserve(c.sampled.samples.size());
            for (const CurveSample& s : c.sampled.samples) strip.points.push_back(toFloat(s.position));
            strip.colors = {sel ? pal.highlight : pal.curve};
            list.lines.push_back(std::move(strip));
        }
        if (show.frames) {
            DrawLines axes;
            axes.object = c.object;
            axes.topology = DrawLines::Topology::Segments;
            axes.points.reserve(6 * c.sampled.frames.size());
            axes.colors.reserve(6 * c.sampled.frames.size());
            for (const Frame& f : c.sampled.frames) {
                const glm::vec3 origin = toFloat(f.origin);
                addSegment(axes, origin, origin + frameLength * glm::vec3(f.normal), pal.frameNormal);
                addSegment(axes, origin, origin + frameLength * glm::vec3(f.binormal), pal.frameBinormal);
                addSegment(axes, origin, origin + frameLength * glm::vec3(f.tangent), pal.frameTangent);
            }
            list.lines.push_back(std::move(axes));
        }
        if (show.controls && !o.points.empty()) {
            // The control polygon; for a Hermite spline the polygon of its
            // points and a segment from each point to its tangent's handle.
            std::vector<Point3> handles = handlesOf(o);
            for (Point3& p : handles) p = c.place(p);
            DrawLines polygon;
            polygon.object = c.object;
            if (isTangentItem(o, 1)) {
                polygon.topology = DrawLines::Topology::Segments;
                for (std::size_t i = 0; i + 1 < handles.size(); i += 2) {
                    polygon.points.push_back(toFloat(handles[i]));
                    polygon.points.push_back(toFloat(handles[i + 1]));
                    if (i + 2 < handles.size()) {
                        polygon.points.push_back(toFloat(handles[i]));
                        polygon.points.push_back(toFloat(handles[i + 2]));
                    }
                }
            } else {
                for (const Point3& p : handles) polygon.points.push_back(toFloat(p));
            }
            polygon.colors = {sel ? pal.highlight : pal.controlPolygon};
            list.lines.push_back(std::move(polygon));

            DrawPoints points;
            points.object = c.object;
            points.sizePixels = options.controlPointPixels;
            for (const Point3& p : handles) points.points.push_back(toFloat(p));
            points.colors.assign(o.points.size(), sel ? pal.highlight : pal.controlPoint);
            if (sel && options.selectedPoint && *options.selectedPoint < o.points.size())
                points.colors[*options.selectedPoint] = pal.selectedPoint;
            list.points.push_back(std::move(points));
        }
    }

    // The selected control point, larger and over everything else.
    if (show.controls && options.selectedObject && options.selectedPoint && *options.selectedObject < n &&
        !hidden[*options.selectedObject]) {
        const SwpObject& o = model.objects[*options.selectedObject];
        if (isCurve(o.kind) && *options.selectedPoint < o.points.size()) {
            DrawPoints point;
            point.object = *options.selectedObject;
            const CurveItem* item = nullptr;
            for (const CurveItem& c : curves)
                if (c.object == *options.selectedObject) item = &c;
            const Point3 p = handleOf(o, *options.selectedPoint);
            point.points = {toFloat(item ? item->place(p) : p)};
            point.colors = {pal.selectedPoint};
            point.sizePixels = 1.6f * options.controlPointPixels;
            point.shape = DrawPoints::Shape::Disc;
            list.points.push_back(std::move(point));
        }
    }

    const Box3 ground = box.empty() ? Box3{Point3(-1.0), Point3(1.0)} : box;
    if (show.grid) addGrid(list, ground, groundOf(options.up), pal);
    if (show.shadow && !list.meshes.empty()) addShadow(list, ground, groundOf(options.up), pal.shadow);
    list.gizmo.shown = show.axes;
    list.gizmo.x = pal.axisX;
    list.gizmo.y = pal.axisY;
    list.gizmo.z = pal.axisZ;
    return out;
}

}  // namespace swept
