#include "swept/scene/swp_format.h"

#include <cmath>
#include <tuple>

#include "swept/math/number_text.h"

#include "swept/scene/object_kinds.h"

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

/// Text as the parser reads it back: in double quotes with \", \\, \n and
/// \t escaped.
void appendQuoted(std::string& out, const std::string& text) {
    out += '"';
    for (const char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        if (c == '\n')
            out += "\\n";
        else if (c == '\t')
            out += "\\t";
        else
            out += c;
    }
    out += '"';
}

/// A word as written, or quoted where it holds a blank or a quote.
void appendWord(std::string& out, const std::string& word) {
    if (word.find_first_of(" \t\n\r\v\f\"#=") == std::string::npos && !word.empty())
        out += word;
    else
        appendQuoted(out, word);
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
        const ObjectKindInfo& row = kindInfo(o.kind);
        switch (row.family) {
            case KindFamily::Circle:
                out += ' ' + std::to_string(o.steps) + ' ';
                appendShortest(out, o.radius);
                break;
            case KindFamily::Revolution:
                out += ' ' + std::to_string(o.steps) + ' ' + o.profile.name;
                break;
            case KindFamily::Cylinder:
                out += ' ' + o.profile.name + ' ' + o.sweep.name;
                break;
            case KindFamily::PatchSet:
                out += ' ' + std::to_string(o.steps) + ' ' + std::to_string(o.degree) + ' ' +
                       std::to_string(o.degreeV) + ' ' + std::to_string(o.points.size());
                appendPoints(out, o.points, 3);
                break;
            case KindFamily::SplineSurface:
                out += ' ' + std::to_string(o.steps) + ' ' + std::to_string(o.degree) + ' ' +
                       std::to_string(o.degreeV) + ' ' + std::to_string(o.countU) + ' ' + std::to_string(o.countV);
                appendPoints(out, o.points, 3);
                break;
            case KindFamily::PatchFile:
            case KindFamily::SvgFigure:
                out += ' ' + std::to_string(o.steps) + ' ';
                appendWord(out, o.file);
                break;
            case KindFamily::TextFigure:
                out += ' ' + std::to_string(o.steps) + ' ';
                appendQuoted(out, o.text);
                break;
            case KindFamily::Lofted:
                out += ' ' + std::to_string(o.steps) + ' ' + std::to_string(o.degree) + ' ' +
                       std::to_string(o.sections.size());
                for (const NameRef& section : o.sections) out += ' ' + section.name;
                break;
            case KindFamily::Extruded:
                out += ' ' + std::to_string(o.steps) + ' ';
                appendShortest(out, o.depth);
                out += ' ' + std::to_string(o.sections.size());
                for (const NameRef& contour : o.sections) out += ' ' + contour.name;
                break;
            default:  // STEPS [DEGREE] COUNT and the points
                out += ' ' + std::to_string(o.steps);
                if (row.hasDegree) out += ' ' + std::to_string(o.degree);
                if (row.fixedPoints == 0) out += ' ' + std::to_string(o.points.size());
                appendPoints(out, o.points, row.dimension);
                break;
        }
        // Options, on the object's last line.
        if (contains(row.options, OptionKey::Center) && (o.center.x != 0.0 || o.center.y != 0.0)) {
            out += " center=";
            appendVector(out, Vec3{o.center, 0.0}, 2);
        }
        if (contains(row.options, OptionKey::Axis) && o.axisDirection) {
            out += " axis=";
            appendVector(out, *o.axisDirection, 3);
        } else if (contains(row.options, OptionKey::Axis) && o.axis != Axis::Y) {
            out += o.axis == Axis::X ? " axis=x" : " axis=z";
        }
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
        if (!o.weights.empty() && contains(row.options, OptionKey::Weights)) {
            out += " weights=";
            appendList(out, o.weights);
        }
        if (!o.weights.empty() && contains(row.options, OptionKey::W)) {
            out += " w=";
            appendShortest(out, o.weights[1]);
        }
        if (contains(row.options, OptionKey::Param) && o.param != CatmullRomParam::Centripetal) {
            out += " param=";
            out += nameOf(o.param);
        }
        if (o.closed) out += " closed=yes";
        if (contains(row.options, OptionKey::Uv) && o.uv == UvMode::Unit) out += " uv=unit";
        if (contains(row.options, OptionKey::Caps) && !o.caps) out += " caps=no";
        if (contains(row.options, OptionKey::Turns) && o.turns != 1.0) {
            // A whole number of degrees within a turn reads best as an angle.
            const double degrees = o.turns * 360.0;
            const bool asAngle = std::abs(o.turns) <= 1.0 && degrees == std::nearbyint(degrees);
            out += asAngle ? " angle=" : " turns=";
            appendShortest(out, asAngle ? degrees : o.turns);
        }
        if (contains(row.options, OptionKey::Pitch) && o.pitch != 0.0) {
            out += " pitch=";
            appendShortest(out, o.pitch);
        }
        if (contains(row.options, OptionKey::Scale) && !o.scaleCurve.name.empty()) {
            out += " scale=" + o.scaleCurve.name;
        } else if (contains(row.options, OptionKey::Scale) && !o.scale.empty()) {
            out += " scale=";
            appendList(out, o.scale);
        }
        if (contains(row.options, OptionKey::Twist) && o.twist != 0.0) {
            out += " twist=";
            appendShortest(out, o.twist);
        }
        if (contains(row.options, OptionKey::TwistRate) && o.twistRate != 0.0) {
            out += " twist_rate=";
            appendShortest(out, o.twistRate);
        }
        if (contains(row.options, OptionKey::Along) && o.alongParameter) out += " along=parameter";
        if (contains(row.options, OptionKey::Font) && o.font != SwpObject{}.font) {
            out += " font=";
            appendWord(out, o.font);
        }
        for (const auto& [key, value, standard] :
             {std::tuple(OptionKey::Size, o.size, 1.0), std::tuple(OptionKey::Spacing, o.spacing, 0.0),
              std::tuple(OptionKey::Line, o.lineSpacing, 1.2), std::tuple(OptionKey::Z, o.base, 0.0),
              std::tuple(OptionKey::Bevel, o.bevel, 0.0)}) {
            if (!contains(row.options, key) || value == standard) continue;
            out += key == OptionKey::Size      ? " size="
                   : key == OptionKey::Spacing ? " spacing="
                   : key == OptionKey::Line    ? " line="
                   : key == OptionKey::Z       ? " z="
                                               : " bevel=";
            appendShortest(out, value);
        }
        if (contains(row.options, OptionKey::Align) && o.align != TextAlign::Left)
            out += o.align == TextAlign::Center ? " align=center" : " align=right";
        if (contains(row.options, OptionKey::Id) && !o.id.empty()) {
            out += " id=";
            appendWord(out, o.id);
        }
        for (std::size_t h = 0; h < o.holes.size(); ++h) out += (h == 0 ? " holes=" : ",") + o.holes[h].name;
        for (const auto& [key, mode, list] : {std::tuple(OptionKey::KnotsU, o.knotModeU, &o.knotsU),
                                              std::tuple(OptionKey::KnotsV, o.knotModeV, &o.knotsV)}) {
            if (!contains(row.options, key) || mode == KnotMode::Clamped) continue;
            out += key == OptionKey::KnotsU ? " knots_u=" : " knots_v=";
            if (mode == KnotMode::Explicit)
                appendList(out, *list);
            else
                out += nameOf(mode);
        }
        out += '\n';
    }
    return out;
}

}  // namespace swept
