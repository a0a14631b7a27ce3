#include "swept/scene/budget.h"

#include "sweep_within.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "swept/frame/frame.h"
#include "swept/math/box.h"
#include "swept/math/saturating.h"
#include "swept/mesh/check.h"
#include "swept/sampling/curve_sample.h"
#include "swept/scene/object_kinds.h"

namespace swept {

void MemoryEstimate::consider(const MemoryPart& part) {
    if (part.bytes > largest_.bytes || largest_.what.empty()) largest_ = part;
    if (part.object && (part.bytes > largestObject_.bytes || largestObject_.what.empty())) largestObject_ = part;
}

void MemoryEstimate::hold(MemoryPart part) {
    held_ = saturatingAdd(held_, part.bytes);
    consider(part);
}

void MemoryEstimate::peak(MemoryPart part) {
    consider(part);
    if (part.bytes > peak_.bytes) peak_ = std::move(part);
}

void MemoryEstimate::addBaseline(std::uint64_t bytes) { baseline_ = saturatingAdd(baseline_, bytes); }

std::uint64_t MemoryEstimate::bytes() const noexcept {
    return saturatingAdd(saturatingAdd(baseline_, held_), peak_.bytes);
}

std::uint64_t SurfaceMemory::peak() const noexcept { return saturatingAdd(mesh, std::max(building, checking)); }

std::uint64_t SurfaceMemory::peakWhenSearched() const noexcept {
    return saturatingAdd(mesh, std::max({building, checking, searching}));
}

namespace {

// Sizes of what the generators allocate per element (src/surface): a float
// position or normal, a uv, an index; a profile point of makeProfile.
constexpr double kVec3f = 12.0, kVec2f = 8.0, kIndex = 4.0;
constexpr double kProfilePoint = 64.0;
constexpr double kSample = sizeof(CurveSample), kFrame = sizeof(Frame);

/// What makeProfile will make of a curve's samples, told from its Bézier
/// pieces: whether it closes (its end meets its start), and how many of
/// its joints may be creases (tangents that differ on the two sides).
struct ProfileShape {
    bool closed = false;
    std::uint64_t creases = 0;
};

/// The direction in the xy-plane in which a piece leaves its start (or
/// arrives at its end): along its first (last) control point that differs.
Vec2 endDirection(const BezierPiece& piece, bool atEnd) {
    const std::size_t n = piece.cp.size();
    const Point3& end = atEnd ? piece.cp[n - 1] : piece.cp[0];
    for (std::size_t k = 1; k < n; ++k) {
        const Point3& next = atEnd ? piece.cp[n - 1 - k] : piece.cp[k];
        const Vec3 d = atEnd ? end - next : next - end;
        const Vec2 planar{d.x, d.y};
        const double len = glm::length(planar);
        if (len > 0.0) return planar / len;
    }
    return {1.0, 0.0};
}

double planarReach(const Vec3& v) { return std::max(std::abs(v.x), std::abs(v.y)); }

/// Whether a chain ends where it starts, within 1e-9 of its extent, as
/// `reach` measures distances (in the plane for a profile, in space for a
/// sweep).
bool endsMeet(const BezierChain& chain, double (*reach)(const Vec3&)) {
    const Point3 start = chain.pieces.front().cp.front(), end = chain.pieces.back().cp.back();
    double extent = 0.0;
    for (const BezierPiece& piece : chain.pieces)
        for (const Point3& p : piece.cp) extent = std::max(extent, reach(p - start));
    return reach(end - start) <= 1e-9 * extent;
}

bool differ(const Vec2& a, const Vec2& b) {
    // makeProfile marks a crease above 1e-6; a little less here, so that the
    // estimate keeps the crease's normals whenever rounding might make one.
    return std::max(std::abs(a.x - b.x), std::abs(a.y - b.y)) > 1e-7;
}

ProfileShape profileShape(const SwpObject& o, Convention convention) {
    ProfileShape shape;
    if (convention == Convention::Mit6837) return shape;  // every sample kept, one tangent each
    if (familyOf(o.kind) == KindFamily::Circle) {
        shape.closed = true;
        return shape;
    }
    if (isFigure(o.kind)) {  // at most a crease at every joint; capped where any path closes
        for (const FigurePath& path : o.figure.paths) {
            shape.creases += path.chain.pieceCount();
            shape.closed = shape.closed || path.closed;
        }
        return shape;
    }
    const BezierChain chain = chainOfObject(o);
    if (chain.pieces.empty() || chain.pieces.front().cp.empty()) return shape;
    for (std::size_t k = 1; k < chain.pieces.size(); ++k)
        if (differ(endDirection(chain.pieces[k - 1], true), endDirection(chain.pieces[k], false))) ++shape.creases;
    shape.closed = endsMeet(chain, planarReach);
    if (shape.closed && differ(endDirection(chain.pieces.back(), true), endDirection(chain.pieces.front(), false)))
        ++shape.creases;
    return shape;
}

/// Whether a sweep keeps its ends apart (and so gets caps): its curve ends
/// away from its start. Where it closes, its last frame meets its first in
/// every frame mode (rotation-minimizing frames spread the twist, the
/// course's rule corrects the loop, Frenet's frames are periodic), and the
/// surface wraps around instead.
bool sweepStaysOpen(const SwpModel& model, std::size_t gcyl) {
    const SwpObject& sweep = model.objects[model.objects[gcyl].sweep.object];
    if (familyOf(sweep.kind) == KindFamily::Circle) return false;
    if (isFigure(sweep.kind))
        return std::any_of(sweep.figure.paths.begin(), sweep.figure.paths.end(),
                           [](const FigurePath& path) { return !path.closed; });
    const BezierChain chain = chainOfObject(sweep);
    if (chain.pieces.empty() || chain.pieces.front().cp.empty()) return true;
    return !endsMeet(chain, [](const Vec3& v) { return maxAbs(v); });
}

}  // namespace

bool curveCloses(const SwpObject& curve) { return profileShape(curve, Convention::Swept).closed; }

std::uint64_t curveBytes(const SwpObject& curve, const BuildOptions& options, bool withFrames) {
    const double samples = double(sampleCountOf(curve, options));
    return saturatingCount(samples * (kSample + (withFrames ? kFrame : 0.0)));
}

std::uint64_t modelBytes(const SwpModel& model) {
    double bytes = double(model.objects.capacity() * sizeof(SwpObject));
    for (const SwpObject& o : model.objects)
        bytes += double(o.points.capacity() * sizeof(Point3) + o.pointText.capacity() * sizeof(PointSpan) +
                        (o.knots.capacity() + o.weights.capacity()) * sizeof(double) + o.name.capacity());
    for (const SwpObject& o : model.objects)  // a figure's pieces: about 4 points and 4 weights each
        for (const FigurePath& path : o.figure.paths)
            bytes += double(path.chain.pieces.size()) *
                     double(sizeof(BezierPiece) + 4 * sizeof(Point3) + 5 * sizeof(double));
    return saturatingCount(bytes);
}

namespace {

/// The patches of a patch-like surface (patch, nsurf, bpt, loft) and the
/// samples each gets, computed without sampling: an upper bound on the
/// mesh (welding only merges), but for the patches a tolerance mesh refines
/// at a sharp fold (patch_mesh.h), which may add up to as many samples again.
SurfaceMemory patchMemory(const SwpModel& model, const SwpObject& s, const BuildOptions& options) {
    std::vector<BezierPatch> patches;
    if (familyOf(s.kind) == KindFamily::Lofted) {
        if (const std::optional<Loft> lofted = loftOfObject(model, s))
            patches = decomposeToBezierPatches(lofted->surface);
    } else {
        patches = patchesOfObject(s);
    }
    const PatchMeshParams params = patchParamsOf(s, options);
    // The tolerance the mesher meets after what welding and float rounding
    // may move a vertex (patch_mesh.h): the control points' box decides both.
    double tolerance = params.tolerance.value_or(0.0);
    if (params.tolerance) {
        Box3 box;
        for (const BezierPatch& patch : patches)
            for (const Point3& p : patch.points) box.include(p);
        if (!box.empty())
            tolerance -=
                params.weldTolerance * glm::length(box.extent()) + 0x1p-24 * std::max(maxAbs(box.lo), maxAbs(box.hi));
    }
    double samples = 0.0, quads = 0.0, sides = 0.0;
    for (const BezierPatch& patch : patches) {
        double n = params.samplesU, m = params.samplesV;
        if (params.tolerance && validate(patch).ok()) {
            const auto counts = tolerance > 0.0 ? samplesForTolerance(secondDerivativeBound(patch), tolerance,
                                                                      params.samplesU, params.samplesV)
                                                : std::nullopt;
            // Refused: as many as a count may be, which the budget refuses.
            n = counts ? double((*counts)[0]) : 4294967296.0;
            m = counts ? double((*counts)[1]) : 4294967296.0;
        }
        // A side stitched to a neighbour's finer count gets that many samples
        // more: at most the side again.
        samples += n * m + 2.0 * (n + m);
        sides += n + m;
        // Stitching a side to a neighbour's count adds at most that side's
        // samples in triangles: bounded by one more row and column of quads.
        quads += (n - 1.0 + 1.0) * (m - 1.0 + 1.0);
    }
    // A loft's caps: a triangle per boundary sample, at most the patches' sides.
    const double capCorners = familyOf(s.kind) == KindFamily::Lofted && s.caps && !s.closed ? 3.0 * sides : 0.0;
    const double corners = 6.0 * quads + capCorners;
    SurfaceMemory m;
    m.vertices = saturatingCount(samples);
    m.normals = saturatingCount(samples);
    m.corners = saturatingCount(corners);
    m.separateNormals = true;
    m.mesh = saturatingCount(kVec3f * 2.0 * samples + kVec2f * samples + kIndex * corners * 3.0);
    // The samples in double (position, normal, uv), the weld's hash and
    // maps, the stitched layouts' triangles, the triangles' patches, and
    // the patches themselves: 126 bytes a sample, as measured (the peak
    // resident size of the teapot meshed within 4e-4, less the mesh, the
    // program and the OBJ writer).
    m.building = saturatingCount(samples * 126.0 + double(patches.size()) * 1024.0);
    m.checking = saturatingCount(detail::checkScratchBytes(double(m.vertices), corners));
    m.searching = saturatingCount(40.0 * corners);
    return m;
}

/// An extrusion: two vertices a contour sample, a wall quad between
/// samples, caps of about a triangle a sample each (GLU's tessellation of n
/// points with h holes has n + 2h - 2), each sample's two wall normals at
/// most.
SurfaceMemory extrusionMemory(const SwpModel& model, const SwpObject& s, const BuildOptions& options) {
    const BuildOptions curves = curveOptionsFor(s, options);
    double samples = 0.0;
    for (const NameRef& ref : s.sections) {
        if (ref.object >= model.objects.size()) continue;
        SwpObject contour = model.objects[ref.object];
        contour.steps = s.steps;
        if (s.tolerance || !isFigure(contour.kind)) contour.tolerance = s.tolerance;  // as buildSurface samples it
        samples += double(sampleCountOf(contour, curves)) +
                   2.0 * double(std::max<std::size_t>(1, contour.figure.paths.size()));
    }
    // A bevel adds a ring, a band and its normals.
    const double rings = s.bevel > 0.0 ? 3.0 : 2.0;
    const double corners = 6.0 * (rings - 1.0) * samples + (s.caps ? 6.0 * samples : 0.0);
    SurfaceMemory m;
    m.vertices = saturatingCount(rings * samples);
    m.normals = saturatingCount(2.0 * (rings - 1.0) * samples + 2.0);
    m.corners = saturatingCount(corners);
    m.separateNormals = true;
    m.mesh = saturatingCount(kVec3f * (double(m.vertices) + double(m.normals)) + kIndex * corners * 2.0);
    // The samples (CurveSample, 104 bytes), their distinct copies and
    // polygons, and GLU's tessellator, some 200 bytes a point.
    m.building = saturatingCount(samples * 450.0);
    m.checking = saturatingCount(detail::checkScratchBytes(double(m.vertices), corners));
    m.searching = saturatingCount(40.0 * corners);
    return m;
}

}  // namespace

SurfaceMemory surfaceMemory(const SwpModel& model, std::size_t index, const BuildOptions& options) {
    const SwpObject& s = model.objects[index];
    if (familyOf(s.kind) == KindFamily::Extruded) return extrusionMemory(model, s, options);
    switch (familyOf(s.kind)) {
        case KindFamily::PatchSet:
        case KindFamily::SplineSurface:
        case KindFamily::PatchFile:
        case KindFamily::Lofted:
            return patchMemory(model, s, options);
        default:
            break;
    }
    const SwpObject& profileCurve = model.objects[s.profile.object];
    const bool swept = options.convention == Convention::Swept;
    const bool revolution = familyOf(s.kind) == KindFamily::Revolution;
    const ProfileShape shape = profileShape(profileCurve, options.convention);

    // Counts, in double so that absurd models saturate instead of wrapping.
    // A closed profile drops its last point and wraps around instead: the
    // same bands and uv columns, one point fewer, so an open one bounds it.
    const BuildOptions curves = curveOptionsFor(s, options);
    // holes= adds a tube per hole with the same rings: its points count with
    // the profile's.
    // A screw within a tolerance cuts its profile's long segments.
    const double cuts = revolution ? double(screwExtraPoints(model, index, options)) : 0.0;
    double p = double(sampleCountOf(profileCurve, curves)) + cuts, pointBands = std::max(0.0, p - 1.0);
    double holeCreases = 0.0;
    bool holesClose = true;
    for (const NameRef& hole : swept ? s.holes : std::vector<NameRef>{}) {
        const double h = double(sampleCountOf(model.objects[hole.object], curves));
        p += h;
        pointBands += std::max(0.0, h - 1.0);
        const ProfileShape holeShape = profileShape(model.objects[hole.object], options.convention);
        holeCreases += double(holeShape.creases);
        holesClose = holesClose && holeShape.closed;
    }
    // A sweep under its tolerance's guarantee samples as sampleSweepWithin
    // does; one that would need too many samples counts as needing them.
    std::optional<SweepWithin> within;
    bool tooFine = false;
    if (!revolution && sweepHasGuarantee(model, index, options))
        within = sampleSweepWithin(model, index, options, sweepSamplesAtMost(options), &tooFine);
    if (within) {
        double points = 0.0, outlines = 0.0;
        for (const ProfileRegion& region : within->regions) {
            points += double(region.outline.size());
            outlines += 1.0;
            for (const std::vector<CurveSample>& hole : region.holes) {
                points += double(hole.size());
                outlines += 1.0;
            }
        }
        p = points;
        pointBands = std::max(0.0, points - outlines);
    }
    const double q = p;
    double rings = 0.0, ringBands = 0.0, uvRows = 0.0;
    const RevolveParams turn = revolution ? revolveParamsOf(model, index, options) : RevolveParams{};
    const bool wraps = !revolution || revolutionWraps(turn);
    if (revolution) {
        rings = double(revolutionRings(turn));
        // A whole turn joins its last ring to the first, with a seam row of uvs.
        ringBands = wraps ? rings : rings - 1.0;
        uvRows = wraps ? rings + 1.0 : rings;
    } else {
        // A closed sweep drops its last frame and wraps around instead:
        // the same bands and uv rows, one ring fewer, so an open sweep bounds it.
        rings = double(sampleCountOf(model.objects[s.sweep.object], curves));
        if (within) {
            rings = 0.0;
            for (const SampledCurve& sweep : within->sweeps) rings += double(sweep.samples.size());
        } else if (tooFine) {
            // More vertices than the memory limit allows (sweepSamplesAtMost).
            rings = std::max(rings, (double(sweepSamplesAtMost(options)) + 1.0) / std::max(q, 1.0));
        }
        ringBands = std::max(0.0, rings - 1.0);
        uvRows = rings;
    }
    const double creases = double(shape.creases) + holeCreases;
    // The caps of a closed profile on a sweep that may stay open: q - 2
    // triangles each (a profile that crosses itself adds a point and about
    // two triangles per crossing, not counted), two normals, one uv per point.
    const bool caps = swept && s.caps && shape.closed && holesClose && q >= 3.0 &&
                      (revolution ? !wraps : sweepStaysOpen(model, index) || shapesProfile(s));
    // A polygon of n points with h holes fills with n + 2h - 2 triangles.
    // A figure's paths are profiles and holes of their own (counted as holes: each adds a cap outline).
    const double holes = swept ? double(s.holes.size() + profileCurve.figure.paths.size()) : 0.0;
    const double capTriangles = caps ? 2.0 * (q + 2.0 * holes - 2.0) : 0.0;
    const double vertices = rings * q;
    const double normals = rings * (q + creases) + (caps ? 2.0 : 0.0);
    const double corners = 6.0 * ringBands * pointBands + 3.0 * capTriangles;
    // Creases index every corner's normal; otherwise only the caps' corners
    // index theirs (the side's normals follow its vertices).
    const double normalCorners = creases > 0.0 ? corners : 3.0 * capTriangles;
    const bool separateNormals = normalCorners > 0.0;
    const double uvs = swept ? q * uvRows + (caps ? q : 0.0) : 0.0;
    const double indexArrays = 1.0 + (swept ? 1.0 : 0.0);

    SurfaceMemory m;
    m.vertices = saturatingCount(vertices);
    m.normals = saturatingCount(normals);
    m.corners = saturatingCount(corners);
    m.separateNormals = separateNormals;
    m.mesh = saturatingCount(kVec3f * (vertices + normals) + kVec2f * uvs +
                             kIndex * (corners * indexArrays + normalCorners));
    // While it is built: the profile's samples and profile points (makeProfile
    // holds two copies for a moment), per-point normals and slots; for a
    // sweep its samples, frames and the frames kept; for a revolution its
    // ring directions.
    double building = p * kSample + 2.0 * q * kProfilePoint + q * 72.0;
    // GLU's tessellator holds a half-edge mesh of the contour while it fills
    // a cap: a few hundred bytes a point.
    if (caps) building += q * 512.0;
    if (revolution)
        building += rings * 32.0;
    else
        building += rings * (kSample + 2.0 * kFrame + 8.0);
    m.building = saturatingCount(building);
    // The search for self-intersections (swept check) holds a box, two
    // indices and a share of the tree per triangle: 35 bytes a corner measured.
    m.checking = saturatingCount(detail::checkScratchBytes(double(m.vertices), corners));
    m.searching = saturatingCount(40.0 * corners);
    return m;
}

std::string formatBytes(std::uint64_t bytes) {
    char buf[64];
    if (bytes >= (std::uint64_t(1) << 30))
        std::snprintf(buf, sizeof buf, "%.2f GiB", static_cast<double>(bytes) / double(1 << 30));
    else if (bytes >= (std::uint64_t(1) << 20))
        std::snprintf(buf, sizeof buf, "%.1f MiB", static_cast<double>(bytes) / double(1 << 20));
    else
        std::snprintf(buf, sizeof buf, "%llu bytes", static_cast<unsigned long long>(bytes));
    return buf;
}

std::uint64_t estimatedBytes(const SwpModel& model, std::size_t index, const BuildOptions& options) {
    const SwpObject& o = model.objects[index];
    if (!isSurface(o.kind)) return curveBytes(o, options, true);
    return surfaceMemory(model, index, options).peak();
}

namespace {

/// What to change for fewer samples: the steps, and where a tolerance
/// decides the sampling of the object or of a curve it sweeps, that too.
std::string fewerSamplesHint(const SwpModel& model, const SwpObject& o, const BuildOptions& options) {
    bool tolerance = toleranceFor(o, options).has_value();
    const KindFamily family = familyOf(o.kind);
    if (family == KindFamily::Revolution || family == KindFamily::Cylinder) {
        if (surfaceTolerance(o, options)) return "use fewer steps or a coarser tolerance";
        tolerance = toleranceFor(model.objects[o.profile.object], options).has_value();
        if (familyOf(o.kind) == KindFamily::Cylinder)
            tolerance = tolerance || toleranceFor(model.objects[o.sweep.object], options).has_value();
    }
    return tolerance ? "use fewer steps or a coarser tolerance" : "use fewer steps";
}

/// Meshes index vertices with 32 bits: an error where the surface's
/// estimate `m` has more.
std::optional<Diagnostic> vertexLimit(const SwpModel& model, const std::string& file, const BuildOptions& options,
                                      std::size_t index, const SurfaceMemory& m) {
    const SwpObject& o = model.objects[index];
    if (m.vertices <= 0xffffffffull && m.normals <= 0xffffffffull) return std::nullopt;
    return Diagnostic{Diagnostic::Severity::Error, file, o.nameLoc,
                      labelOf(o) + " would have " + std::to_string(m.vertices) +
                          " vertices, more than a mesh can index (2^32 - 1); " + fewerSamplesHint(model, o, options)};
}

}  // namespace

std::vector<Diagnostic> checkMemoryBudget(const SwpModel& model, const std::string& file, const BuildOptions& options) {
    std::vector<Diagnostic> out;
    for (std::size_t i = 0; i < model.objects.size(); ++i) {
        const SwpObject& o = model.objects[i];
        std::uint64_t bytes = 0;
        if (!isSurface(o.kind)) {
            bytes = curveBytes(o, options, true);
        } else {
            const SurfaceMemory m = surfaceMemory(model, i, options);
            if (std::optional<Diagnostic> d = vertexLimit(model, file, options, i, m)) {
                out.push_back(std::move(*d));
                continue;
            }
            bytes = m.peak();
        }
        if (bytes > options.maxMemoryBytes)
            out.push_back({Diagnostic::Severity::Error, file, o.nameLoc,
                           labelOf(o) + " would need about " + formatBytes(bytes) +
                               ", more than the memory budget of " + formatBytes(options.maxMemoryBytes) +
                               " (--max-memory); " + fewerSamplesHint(model, o, options)});
    }
    return out;
}

std::vector<Diagnostic> checkRunMemory(const SwpModel& model, const std::string& file, const BuildOptions& options,
                                       const std::vector<std::size_t>& surfaces, const MemoryEstimate& estimate) {
    std::vector<Diagnostic> out;
    for (const std::size_t i : surfaces)
        if (std::optional<Diagnostic> d = vertexLimit(model, file, options, i, surfaceMemory(model, i, options)))
            out.push_back(std::move(*d));
    if (!out.empty() || estimate.bytes() <= options.maxMemoryBytes) return out;
    const MemoryPart& largest = estimate.largest();
    Diagnostic d;
    d.file = file;
    if (const MemoryPart& at = estimate.largestObject(); at.object) d.loc = model.objects[*at.object].nameLoc;
    d.message = "the run would need about " + formatBytes(estimate.bytes());
    if (!largest.what.empty()) d.message += " (" + largest.what + ": " + formatBytes(largest.bytes) + " of it)";
    d.message += ", more than the memory budget of " + formatBytes(options.maxMemoryBytes) +
                 " (--max-memory); use fewer steps, a coarser tolerance or a larger --max-memory";
    out.push_back(std::move(d));
    return out;
}

}  // namespace swept
