#include "swept/scene/swp_format.h"

#include "swept/math/number_text.h"

namespace swept {

namespace {

void appendVector(std::string& out, const Vec3& v, int dims) {
    for (int k = 0; k < dims; ++k) {
        if (k > 0) out += ',';
        appendShortest(out, v[k]);
    }
}

/// One "[x y]" or "[x y z]" per line.
void appendPoints(std::string& out, const std::vector<Point3>& points, int dims) {
    for (const Point3& p : points) {
        out += "\n[";
        for (int k = 0; k < dims; ++k) {
            if (k > 0) out += ' ';
            appendShortest(out, p[k]);
        }
        out += ']';
    }
}

void appendList(std::string& out, const std::vector<double>& values) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i > 0) out += ',';
        appendShortest(out, values[i]);
    }
}

}  // namespace

std::string formatSwp(const SwpModel& model) {
    std::string out;
    for (std::size_t i = 0; i < model.objects.size(); ++i) {
        const SwpObject& o = model.objects[i];
        if (i > 0) out += '\n';
        out += keywordOf(o.kind);
        out += ' ';
        out += o.name;
        switch (o.kind) {
            case ObjectKind::Bez2:
            case ObjectKind::Bez3:
            case ObjectKind::Bsp2:
            case ObjectKind::Bsp3: {
                const int dims = (o.kind == ObjectKind::Bez2 || o.kind == ObjectKind::Bsp2) ? 2 : 3;
                out += ' ' + std::to_string(o.steps) + ' ' + std::to_string(o.points.size());
                appendPoints(out, o.points, dims);
                break;
            }
            case ObjectKind::Circ:
                out += ' ' + std::to_string(o.steps) + ' ';
                appendShortest(out, o.radius);
                break;
            case ObjectKind::Srev:
                out += ' ' + std::to_string(o.steps) + ' ' + o.profile.name;
                break;
            case ObjectKind::Gcyl:
                out += ' ' + o.profile.name + ' ' + o.sweep.name;
                break;
            default: {  // swept's curve kinds
                const int dims = isPlanarCurve(o.kind) ? 2 : 3;
                out += ' ' + std::to_string(o.steps);
                if (hasDegree(o.kind)) out += ' ' + std::to_string(o.degree);
                out += ' ' + std::to_string(o.points.size());
                appendPoints(out, o.points, dims);
                break;
            }
        }
        // Options, on the object's last line.
        if (o.kind == ObjectKind::Circ && (o.center.x != 0.0 || o.center.y != 0.0)) {
            out += " center=";
            appendVector(out, Vec3{o.center, 0.0}, 2);
        }
        if (o.kind == ObjectKind::Srev && o.axis != Axis::Y) out += o.axis == Axis::X ? " axis=x" : " axis=z";
        if (o.frames) {
            out += " frames=";
            out += nameOf(*o.frames);
        }
        if (o.up) {
            out += " up=";
            appendVector(out, *o.up, 3);
        }
        if (o.tolerance) {
            out += " tolerance=";
            appendShortest(out, *o.tolerance);
        }
        if (o.knotMode == KnotMode::Explicit) {
            out += " knots=";
            appendList(out, o.knots);
        } else if (o.knotMode != KnotMode::Clamped) {
            out += " knots=";
            out += nameOf(o.knotMode);
        }
        if (!o.weights.empty()) {
            out += " weights=";
            appendList(out, o.weights);
        }
        if ((o.kind == ObjectKind::Catmull2 || o.kind == ObjectKind::Catmull3) && o.param != SplineParam::Centripetal) {
            out += " param=";
            out += nameOf(o.param);
        }
        if (o.closed) out += " closed=yes";
        out += '\n';
    }
    return out;
}

}  // namespace swept
