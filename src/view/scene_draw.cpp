#include "swept/view/scene_draw.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <iterator>
#include <utility>

#include <glm/geometric.hpp>

#include "swept/view/control_handles.h"

namespace swept {

namespace {

/// The layers by name, in the order the error message lists them.
struct LayerName {
    const char* name;
    bool ShowLayers::*flag;
};
constexpr LayerName kLayerNames[] = {
    {"surfaces", &ShowLayers::surfaces}, {"wireframe", &ShowLayers::wireframe}, {"normals", &ShowLayers::normals},
    {"curves", &ShowLayers::curves},     {"frames", &ShowLayers::frames},       {"controls", &ShowLayers::controls},
    {"grid", &ShowLayers::grid},         {"axes", &ShowLayers::axes},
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

/// One sampled curve waiting for the box to be known.
struct CurveItem {
    std::size_t object = 0;
    SampledCurve sampled;
};

void addSegment(DrawLines& lines, const glm::vec3& a, const glm::vec3& b, const Rgba& color) {
    lines.points.push_back(a);
    lines.points.push_back(b);
    lines.colors.push_back(color);
    lines.colors.push_back(color);
}

DrawLines vertexNormals(const Mesh& mesh, float length, const Rgba& color) {
    DrawLines lines;
    lines.topology = DrawLines::Topology::Segments;
    lines.colors = {color};
    auto add = [&](std::uint32_t p, std::uint32_t n) {
        lines.points.push_back(mesh.positions[p]);
        lines.points.push_back(mesh.positions[p] + length * mesh.normals[n]);
    };
    if (mesh.normals.empty()) return lines;
    if (mesh.normalIndices.empty()) {
        lines.points.reserve(2 * mesh.positions.size());
        for (std::uint32_t v = 0; v < mesh.positions.size() && v < mesh.normals.size(); ++v) add(v, v);
        return lines;
    }
    std::vector<std::uint64_t> pairs(mesh.indices.size());
    for (std::size_t c = 0; c < mesh.indices.size(); ++c)
        pairs[c] = (std::uint64_t(mesh.indices[c]) << 32) | mesh.normalIndices[c];
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    lines.points.reserve(2 * pairs.size());
    for (const std::uint64_t key : pairs) add(std::uint32_t(key >> 32), std::uint32_t(key & 0xffffffffu));
    return lines;
}

void addGrid(DrawList& list, const Box3& box, const DrawPalette& palette) {
    const Point3 c = box.center();
    const double size = std::max({box.hi.x - box.lo.x, box.hi.z - box.lo.z, 0.5 * (box.hi.y - box.lo.y), 1e-6});
    const double step = niceStep(size / 8.0);
    const auto half = int(std::ceil(0.75 * size / step));
    const double x0 = std::round(c.x / step) * step, z0 = std::round(c.z / step) * step;
    const auto y = float(box.lo.y);
    DrawLines grid;
    grid.topology = DrawLines::Topology::Segments;
    for (int k = -half; k <= half; ++k) {
        const double x = x0 + k * step, z = z0 + k * step;
        const bool majorX = std::fmod(std::abs(std::round(x / step)), 5.0) == 0.0;
        const bool majorZ = std::fmod(std::abs(std::round(z / step)), 5.0) == 0.0;
        const double lo = -half * step, hi = half * step;
        addSegment(grid, {float(x), y, float(z0 + lo)}, {float(x), y, float(z0 + hi)},
                   majorX ? palette.gridMajor : palette.grid);
        addSegment(grid, {float(x0 + lo), y, float(z)}, {float(x0 + hi), y, float(z)},
                   majorZ ? palette.gridMajor : palette.grid);
    }
    list.lines.push_back(std::move(grid));
}

void addAxes(DrawList& list, const Box3& box, const DrawPalette& palette) {
    const double extent = std::max({std::abs(box.lo.x), std::abs(box.hi.x), std::abs(box.lo.y), std::abs(box.hi.y),
                                    std::abs(box.lo.z), std::abs(box.hi.z), 1e-6});
    const auto len = float(1.1 * extent);
    DrawLines axes;
    axes.topology = DrawLines::Topology::Segments;
    const glm::vec3 o(0.0f);
    addSegment(axes, o, {len, 0.0f, 0.0f}, palette.axisX);
    addSegment(axes, o, {0.0f, len, 0.0f}, palette.axisY);
    addSegment(axes, o, {0.0f, 0.0f, len}, palette.axisZ);
    list.lines.push_back(std::move(axes));
}

}  // namespace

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
        if (isCurve(o.kind)) {
            for (const Point3& p : handlesOf(o)) box.include(p);
            if (!wantCurves) continue;
            CurveItem item;
            item.object = i;
            item.sampled = sampleCurve(model, i, build);
            for (const CurveSample& s : item.sampled.samples) box.include(s.position);
            curves.push_back(std::move(item));
            continue;
        }
        if (!wantMeshes) continue;
        SurfaceReport report;
        report.object = i;
        try {
            SurfaceMesh<float> surface = buildSurface<float>(model, i, build);
            if (options.checkMeshes) {
                report.verdict = judge(checkMesh(surface.mesh), surface.closed);
                report.checked = true;
            }
            for (const glm::vec3& p : surface.mesh.positions) box.include(Point3(p));
            DrawMesh m;
            m.object = i;
            m.mesh = std::move(surface.mesh);
            m.front = selected(i) ? pal.surfaceSelected : pal.surfaceFront;
            m.back = pal.surfaceBack;
            m.filled = show.surfaces;
            m.wireframe = show.wireframe;
            list.meshes.push_back(std::move(m));
        } catch (const std::exception& e) {
            report.verdict.ok = false;
            report.error = e.what();
        }
        out.surfaces.push_back(std::move(report));
    }
    list.bounds = box;
    const double diagonal = box.empty() ? 1.0 : std::max(glm::length(box.hi - box.lo), 1e-9);

    if (show.normals) {
        const auto length = float(options.normalLength * diagonal);
        for (const DrawMesh& m : list.meshes) {
            DrawLines lines = vertexNormals(m.mesh, length, pal.normal);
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
            const std::vector<Point3> handles = handlesOf(o);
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
            point.points = {toFloat(handleOf(o, *options.selectedPoint))};
            point.colors = {pal.selectedPoint};
            point.sizePixels = 1.6f * options.controlPointPixels;
            point.shape = DrawPoints::Shape::Disc;
            list.points.push_back(std::move(point));
        }
    }

    if (show.grid) addGrid(list, box.empty() ? Box3{Point3(-1.0), Point3(1.0)} : box, pal);
    if (show.axes) addAxes(list, box.empty() ? Box3{Point3(-1.0), Point3(1.0)} : box, pal);
    return out;
}

}  // namespace swept
