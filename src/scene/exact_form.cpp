#include "swept/scene/exact_form.h"

#include "swept/mesh/mesh_export.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "swept/scene/object_kinds.h"
#include "swept/surface/nurbs_revolution.h"
#include "swept/surface/revolve.h"

namespace swept {

Nurbs exactCurveOf(const SwpObject& curve) {
    const KindFamily family = familyOf(curve.kind);
    if (family == KindFamily::BSpline || family == KindFamily::Nurbs) return nurbsOfObject(curve);
    return nurbsOfChain(chainOfObject(curve));
}

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

/// The exact surface of an srev, as revolveProfile places its rings.
ExactForm revolutionForm(const SwpModel& model, const SwpObject& srev, const BuildOptions& options, ExactForm form) {
    const bool swept = options.convention == Convention::Swept;
    if (swept && srev.pitch != 0.0) {
        form.none = "a screw (pitch=) has no exact NURBS form: a helix is not a rational curve";
        return form;
    }
    const SwpObject& profileObject = model.objects[srev.profile.object];
    Nurbs profile = exactCurveOf(profileObject);
    // The profile's (x, y) is (ρ, h) for axis y, (h, ρ) for axis x, both in
    // place; about z (and a direction, turned from z) it stands up into the
    // xz-plane first (revolveProfile's ring 0).
    Vec3 axis{0.0, 1.0, 0.0};
    if (srev.axis == Axis::X) axis = {1.0, 0.0, 0.0};
    if (srev.axis == Axis::Z) {
        const AxisTurn turn = axisTurnTo(swept && srev.axisDirection ? *srev.axisDirection : Vec3{0.0, 0.0, 1.0});
        for (Point3& p : profile.points) p = turn(Vec3{p.x, 0.0, p.y});
        axis = turn.z;
    }
    // The course always turns once; swept turns by `turns`, the other way
    // about the axis when negative, and more than once over the same surface.
    const bool wraps = !swept || srev.turns == 1.0;
    const double turns = wraps ? 1.0 : std::min(std::abs(srev.turns), 1.0);
    if (!wraps && srev.turns < 0.0) axis = -axis;
    std::optional<NurbsSurface> surface = revolveNurbs(profile, Point3(0.0), axis, kTwoPi * turns);
    if (!surface) {
        form.none = "its profile " + labelOf(profileObject) + " cannot be revolved";
        return form;
    }
    form.surfaces.push_back(std::move(*surface));
    if (swept && srev.caps && !wraps && curveCloses(profileObject)) form.omitted = "the planar caps of its ends";
    return form;
}

}  // namespace

ExactForm exactFormOf(const SwpModel& model, std::size_t index, const BuildOptions& options) {
    const SwpObject& o = model.objects[index];
    ExactForm form;
    if (!o.anonymous()) form.name = o.name;
    if (isCurve(o.kind)) {
        form.curves.push_back(exactCurveOf(o));
        return form;
    }
    switch (familyOf(o.kind)) {
        case KindFamily::Revolution:
            return revolutionForm(model, o, options, std::move(form));
        case KindFamily::Cylinder:
            form.none = "a sweep (gcyl) has no exact NURBS form: its profile follows moving frames";
            return form;
        case KindFamily::PatchSet:
        case KindFamily::PatchFile:
            for (const BezierPatch& patch : patchesOfObject(o)) form.surfaces.push_back(toNurbsSurface(patch));
            if (form.surfaces.empty()) form.none = "its patches have not been read";
            return form;
        case KindFamily::SplineSurface:
            form.surfaces.push_back(surfaceOfObject(o));
            return form;
        case KindFamily::Lofted: {
            std::optional<Loft> lofted = loftOfObject(model, o);
            if (!lofted) {
                form.none = "its sections could not be lofted";
                return form;
            }
            form.surfaces.push_back(std::move(lofted->surface));
            const bool flatEnds = curveCloses(model.objects[o.sections.front().object]) ||
                                  curveCloses(model.objects[o.sections.back().object]);
            if (o.caps && !o.closed && options.convention == Convention::Swept && flatEnds)
                form.omitted = "the planar caps of its closed flat end sections";
            return form;
        }
        default:
            break;
    }
    form.none = "it is not a surface swept knows the exact form of";
    return form;
}

void orientForExport(ExactForm& form, UpAxis drawnUp, UpAxis targetUp, double scale) noexcept {
    const auto place = [&](Point3& p) { p = turnForExport(p, drawnUp, targetUp) * scale; };
    for (Nurbs& c : form.curves)
        for (Point3& p : c.points) place(p);
    for (NurbsSurface& s : form.surfaces)
        for (Point3& p : s.points) place(p);
}

}  // namespace swept
