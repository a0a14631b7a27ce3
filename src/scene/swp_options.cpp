#include "swp_options.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "swept/curve/nurbs.h"
#include "swept/math/number_range.h"
#include "swept/math/number_text.h"
#include "swp_messages.h"
#include "swp_scanner.h"

namespace swept::swp {

namespace {

/// One number of an option's value, decimal and within the accepted range
/// (swept/math/number_range.h), or why not.
std::optional<double> parseNumber(const std::string& part, const std::string& whole, std::string& problem) {
    const std::optional<double> x = readDecimal(part);
    if (!x) {
        const DecimalPrefix prefix = decimalPrefix(part);
        const bool hex = part.find_first_of("xX") != std::string::npos;
        if (prefix.length == part.size() && !prefix.malformed && !part.empty())
            problem = "number " + quoted(part) + " is out of range: " + acceptedRange();
        else if (hex)
            problem = "found " + quoted(whole) + " (numbers are decimal, as in the points: no hexadecimal)";
        else
            problem = "found " + quoted(whole);
        return std::nullopt;
    }
    if (!isAcceptedNumber(*x)) {
        problem = "number " + quoted(part) + " is out of range: " + acceptedRange();
        return std::nullopt;
    }
    return x;
}

/// Exactly `dims` comma-separated finite numbers.
std::optional<Vec3> parseVector(const std::string& text, int dims, std::string& problem) {
    Vec3 v{0.0};
    std::size_t pos = 0;
    for (int k = 0; k < dims; ++k) {
        const std::size_t end = k + 1 < dims ? text.find(',', pos) : text.size();
        if (end == std::string::npos) {
            problem = "found " + quoted(text);
            return std::nullopt;
        }
        const auto x = parseNumber(text.substr(pos, end - pos), text, problem);
        if (!x) return std::nullopt;
        v[k] = *x;
        pos = end + 1;
    }
    return v;
}

/// A value that must be one of `names`; the message lists them.
template <class T, std::size_t N>
std::optional<std::string> pick(T& into, const std::array<std::pair<std::string_view, T>, N>& names,
                                const std::string& key, const std::string& label, const std::string& value) {
    for (const auto& [name, v] : names) {
        if (value == name) {
            into = v;
            return std::nullopt;
        }
    }
    std::vector<std::string_view> choices;
    for (const auto& entry : names) choices.push_back(entry.first);
    return key + "= of " + label + " must be " + listOf(choices, "or") + ", found " + quoted(value);
}

std::optional<std::string> applyFrames(SwpObject& o, const std::string& label, const std::string& value) {
    if (const auto mode = parseFrameMode(value)) {
        o.frames = mode;
        return std::nullopt;
    }
    return "frames= of " + label + " must be rmf, mit or frenet, found " + quoted(value);
}

std::optional<std::string> applyUp(SwpObject& o, const std::string& label, const std::string& value) {
    std::string problem;
    const auto v = parseVector(value, 3, problem);
    if (!v) return "up= of " + label + " must be three numbers separated by commas, like up=0,1,0; " + problem;
    if (!(glm::length(*v) > 0.0)) return "up= of " + label + " must not be the zero vector";
    o.up = *v;
    return std::nullopt;
}

std::optional<std::string> applyAxis(SwpObject& o, const std::string& label, const std::string& value) {
    static constexpr std::array<std::pair<std::string_view, Axis>, 3> kAxes{
        {{"x", Axis::X}, {"y", Axis::Y}, {"z", Axis::Z}}};
    if (value.find(',') != std::string::npos) {
        std::string problem;
        const auto v = parseVector(value, 3, problem);
        if (!v)
            return "axis= of " + label + " must be x, y, z or a direction of three numbers, like axis=1,1,0; " +
                   problem;
        if (!(glm::length(*v) > 0.0)) return "axis= of " + label + " must not be the zero vector";
        o.axis = Axis::Z;
        o.axisDirection = *v;
        return std::nullopt;
    }
    o.axisDirection.reset();
    return pick(o.axis, kAxes, "axis", label, value);
}

std::optional<std::string> applyCenter(SwpObject& o, const std::string& label, const std::string& value) {
    std::string problem;
    const auto v = parseVector(value, 2, problem);
    if (!v) return "center= of " + label + " must be two numbers separated by commas, like center=-2,0; " + problem;
    o.center = {v->x, v->y};
    return std::nullopt;
}

std::optional<std::string> applyTolerance(SwpObject& o, const std::string& label, const std::string& value) {
    std::string problem;
    const auto v = parseList(value, problem);
    const std::string rule = "tolerance= of " + label + " must be one positive number (a distance in model units)";
    if (!v) return rule + "; " + problem;
    if (v->size() != 1 || !((*v)[0] > 0.0)) return rule + ", found " + quoted(value);
    o.tolerance = (*v)[0];
    return std::nullopt;
}

std::optional<std::string> applyKnots(SwpObject& o, const std::string& label, const std::string& value) {
    static constexpr std::array<std::pair<std::string_view, KnotMode>, 3> kModes{
        {{"clamped", KnotMode::Clamped}, {"uniform", KnotMode::Uniform}, {"closed", KnotMode::Closed}}};
    for (const auto& [name, mode] : kModes) {
        if (value == name) {
            o.knotMode = mode;
            return std::nullopt;
        }
    }
    std::string problem;
    const auto v = parseList(value, problem);
    if (!v)
        return "knots= of " + label + " must be clamped, uniform, closed or a list of numbers separated by commas; " +
               problem;
    o.knotMode = KnotMode::Explicit;
    o.knots = *v;
    return std::nullopt;
}

std::optional<std::string> applyWeights(SwpObject& o, const std::string& label, const std::string& value) {
    std::string problem;
    const auto v = parseList(value, problem);
    if (!v) return "weights= of " + label + " must be numbers separated by commas; " + problem;
    o.weights = *v;
    return std::nullopt;
}

std::optional<std::string> applyParam(SwpObject& o, const std::string& label, const std::string& value) {
    static constexpr std::array<std::pair<std::string_view, CatmullRomParam>, 3> kParams{
        {{"uniform", CatmullRomParam::Uniform},
         {"chordal", CatmullRomParam::Chordal},
         {"centripetal", CatmullRomParam::Centripetal}}};
    return pick(o.param, kParams, "param", label, value);
}

/// A yes/no option (also true/false, 1/0) into `flag`.
std::optional<std::string> applyYesNo(bool& flag, std::string_view key, const std::string& label,
                                      const std::string& value) {
    if (value == "yes" || value == "true" || value == "1") {
        flag = true;
        return std::nullopt;
    }
    if (value == "no" || value == "false" || value == "0") {
        flag = false;
        return std::nullopt;
    }
    return std::string(key) + "= of " + label + " must be yes or no, found " + quoted(value);
}

std::optional<std::string> applyClosed(SwpObject& o, const std::string& label, const std::string& value) {
    return applyYesNo(o.closed, "closed", label, value);
}

std::optional<std::string> applyCaps(SwpObject& o, const std::string& label, const std::string& value) {
    return applyYesNo(o.caps, "caps", label, value);
}

/// w= of a conic: the weight of the middle point, the others being 1;
/// judged by the NURBS rule (checkWeights).
std::optional<std::string> applyW(SwpObject& o, const std::string& label, const std::string& value) {
    std::string problem;
    const auto v = parseList(value, problem);
    const std::vector<double> weights = {1.0, v && v->size() == 1 ? (*v)[0] : 0.0, 1.0};
    if (!v || v->size() != 1 || checkWeights(weights, 3).error != WeightError::None)
        return "w= of " + label + " must be one positive number (the weight of the middle point), found " +
               quoted(value);
    o.weights = weights;
    return std::nullopt;
}

std::optional<std::string> applyUv(SwpObject& o, const std::string& label, const std::string& value) {
    static constexpr std::array<std::pair<std::string_view, UvMode>, 2> kModes{
        {{"arclength", UvMode::ArcLength}, {"unit", UvMode::Unit}}};
    return pick(o.uv, kModes, "uv", label, value);
}

/// One finite number, for the option `key` of `label`; `rule` says what it must be.
std::optional<double> oneNumber(const std::string& value, const std::string& rule, std::string& message) {
    std::string problem;
    const auto v = parseList(value, problem);
    if (!v) {
        message = rule + "; " + problem;
        return std::nullopt;
    }
    if (v->size() != 1) {
        message = rule + ", found " + quoted(value);
        return std::nullopt;
    }
    return (*v)[0];
}

std::optional<std::string> applyAngle(SwpObject& o, const std::string& label, const std::string& value) {
    const std::string rule =
        "angle= of " + label + " must be one number of degrees, not 0, at most 360 either way (for more, use turns=)";
    std::string message;
    const auto v = oneNumber(value, rule, message);
    if (!v) return message;
    if (*v == 0.0 || std::abs(*v) > 360.0) return rule + ", found " + quoted(value);
    o.turns = *v / 360.0;
    return std::nullopt;
}

std::optional<std::string> applyTurns(SwpObject& o, const std::string& label, const std::string& value) {
    const std::string rule = "turns= of " + label + " must be one number of turns, not 0, at most 1e6 either way";
    std::string message;
    const auto v = oneNumber(value, rule, message);
    if (!v) return message;
    if (*v == 0.0 || std::abs(*v) > 1e6) return rule + ", found " + quoted(value);
    o.turns = *v;
    return std::nullopt;
}

std::optional<std::string> applyPitch(SwpObject& o, const std::string& label, const std::string& value) {
    std::string message;
    const auto v = oneNumber(value, "pitch= of " + label + " must be one number (the rise per turn)", message);
    if (!v) return message;
    o.pitch = *v;
    return std::nullopt;
}

std::optional<std::string> applyScale(SwpObject& o, const std::string& label, const std::string& value) {
    if (o.kind == ObjectKind::Svg) {  // the factor from user units to model units
        std::string message;
        const auto v = oneNumber(
            value, "scale= of " + label + " must be one positive number (model units per SVG user unit)", message);
        if (!v) return message;
        if (!(*v > 0.0)) return "scale= of " + label + " must be greater than 0, found " + quoted(value);
        o.scale = {*v};
        return std::nullopt;
    }
    // A name (of a 2D curve defined before) where no number starts.
    if (!value.empty() && !startsNumber(value[0])) {
        o.scaleCurve.name = value;
        return std::nullopt;
    }
    std::string problem;
    const auto v = parseList(value, problem);
    const std::string rule = "scale= of " + label +
                             " must be a positive number, positive numbers separated by commas, or the name of a "
                             "2D curve";
    if (!v) return rule + "; " + problem;
    for (const double x : *v)
        if (!(x > 0.0)) return rule + ", found " + quoted(value);
    o.scale = *v;
    return std::nullopt;
}

std::optional<std::string> applyTwist(SwpObject& o, const std::string& label, const std::string& value) {
    std::string message;
    const auto v =
        oneNumber(value, "twist= of " + label + " must be one number (degrees over the whole sweep)", message);
    if (!v) return message;
    o.twist = *v;
    return std::nullopt;
}

std::optional<std::string> applyTwistRate(SwpObject& o, const std::string& label, const std::string& value) {
    std::string message;
    const auto v =
        oneNumber(value, "twist_rate= of " + label + " must be one number (degrees per unit of length)", message);
    if (!v) return message;
    o.twistRate = *v;
    return std::nullopt;
}

std::optional<std::string> applyAlong(SwpObject& o, const std::string& label, const std::string& value) {
    static constexpr std::array<std::pair<std::string_view, bool>, 2> kModes{{{"length", false}, {"parameter", true}}};
    return pick(o.alongParameter, kModes, "along", label, value);
}

/// knots_u= or knots_v= of an nsurf: clamped, uniform or a list.
std::optional<std::string> applySurfaceKnots(KnotMode& mode, std::vector<double>& knots, const char* key,
                                             const std::string& label, const std::string& value) {
    if (value == "clamped" || value == "uniform") {
        mode = value == "clamped" ? KnotMode::Clamped : KnotMode::Uniform;
        return std::nullopt;
    }
    std::string problem;
    const auto v = parseList(value, problem);
    if (!v)
        return std::string(key) + "= of " + label +
               " must be clamped, uniform or a list of numbers separated by commas; " + problem;
    mode = KnotMode::Explicit;
    knots = *v;
    return std::nullopt;
}

std::optional<std::string> applyKnotsU(SwpObject& o, const std::string& label, const std::string& value) {
    return applySurfaceKnots(o.knotModeU, o.knotsU, "knots_u", label, value);
}

std::optional<std::string> applyKnotsV(SwpObject& o, const std::string& label, const std::string& value) {
    return applySurfaceKnots(o.knotModeV, o.knotsV, "knots_v", label, value);
}

/// holes= of a gcyl: names of curves, separated by commas.
std::optional<std::string> applyHoles(SwpObject& o, const std::string& label, const std::string& value) {
    o.holes.clear();
    std::size_t pos = 0;
    while (true) {
        const std::size_t end = std::min(value.find(',', pos), value.size());
        NameRef ref;
        ref.name = value.substr(pos, end - pos);
        if (ref.name.empty()) {
            o.holes.clear();
            return "holes= of " + label + " must be names of closed 2D curves separated by commas, found " +
                   quoted(value);
        }
        o.holes.push_back(std::move(ref));
        if (end == value.size()) break;
        pos = end + 1;
    }
    return std::nullopt;
}

std::optional<std::string> applyFont(SwpObject& o, const std::string& label, const std::string& value) {
    if (value.empty())
        return "font= of " + label + " must name a font: a file, or a fontconfig name such as font=\"DejaVu Sans\"";
    o.font = value;
    return std::nullopt;
}

std::optional<std::string> applySize(SwpObject& o, const std::string& label, const std::string& value) {
    std::string message;
    const auto v =
        oneNumber(value, "size= of " + label + " must be one positive number (the em, in model units)", message);
    if (!v) return message;
    if (!(*v > 0.0)) return "size= of " + label + " must be greater than 0, found " + quoted(value);
    o.size = *v;
    return std::nullopt;
}

std::optional<std::string> applyAlign(SwpObject& o, const std::string& label, const std::string& value) {
    static constexpr std::array<std::pair<std::string_view, TextAlign>, 3> kAligns{
        {{"left", TextAlign::Left}, {"center", TextAlign::Center}, {"right", TextAlign::Right}}};
    return pick(o.align, kAligns, "align", label, value);
}

std::optional<std::string> applySpacing(SwpObject& o, const std::string& label, const std::string& value) {
    std::string message;
    const auto v = oneNumber(value, "spacing= of " + label + " must be one number (extra advance, in em)", message);
    if (!v) return message;
    o.spacing = *v;
    return std::nullopt;
}

std::optional<std::string> applyLine(SwpObject& o, const std::string& label, const std::string& value) {
    std::string message;
    const auto v = oneNumber(value, "line= of " + label + " must be one number (baseline to baseline, in em)", message);
    if (!v) return message;
    o.lineSpacing = *v;
    return std::nullopt;
}

std::optional<std::string> applyId(SwpObject& o, const std::string& label, const std::string& value) {
    if (value.empty()) return "id= of " + label + " must name an element of the SVG file";
    o.id = value;
    return std::nullopt;
}

std::optional<std::string> applyZ(SwpObject& o, const std::string& label, const std::string& value) {
    std::string message;
    const auto v = oneNumber(value, "z= of " + label + " must be one number (the height of its bottom)", message);
    if (!v) return message;
    o.base = *v;
    return std::nullopt;
}

std::optional<std::string> applyBevel(SwpObject& o, const std::string& label, const std::string& value) {
    std::string message;
    const auto v = oneNumber(value, "bevel= of " + label + " must be one number >= 0 (the chamfer's size)", message);
    if (!v) return message;
    if (!(*v >= 0.0)) return "bevel= of " + label + " must not be negative, found " + quoted(value);
    o.bevel = *v;
    return std::nullopt;
}

constexpr std::array<OptionInfo, 30> kOptions = {{
    {OptionKey::Frames, "frames", applyFrames, "rmf"},
    {OptionKey::Up, "up", applyUp, "0,0,1"},
    {OptionKey::Axis, "axis", applyAxis, "z"},
    {OptionKey::Center, "center", applyCenter, "-2,0"},
    {OptionKey::Tolerance, "tolerance", applyTolerance, "1e-3"},
    {OptionKey::Knots, "knots", applyKnots, "uniform"},
    {OptionKey::Weights, "weights", applyWeights, "1,2,1"},
    {OptionKey::Param, "param", applyParam, "chordal"},
    {OptionKey::Closed, "closed", applyClosed, "yes"},
    {OptionKey::W, "w", applyW, "0.5"},
    {OptionKey::Uv, "uv", applyUv, "unit"},
    {OptionKey::Caps, "caps", applyCaps, "no"},
    {OptionKey::Angle, "angle", applyAngle, "90"},
    {OptionKey::Turns, "turns", applyTurns, "3"},
    {OptionKey::Pitch, "pitch", applyPitch, "0.5"},
    {OptionKey::Scale, "scale", applyScale, "1,0.5", true},
    {OptionKey::Twist, "twist", applyTwist, "90"},
    {OptionKey::TwistRate, "twist_rate", applyTwistRate, "15"},
    {OptionKey::Along, "along", applyAlong, "parameter"},
    {OptionKey::KnotsU, "knots_u", applyKnotsU, "uniform"},
    {OptionKey::KnotsV, "knots_v", applyKnotsV, "0,0,0,1,2,2,2"},
    {OptionKey::Holes, "holes", applyHoles, "window", true},
    {OptionKey::Font, "font", applyFont, "\"DejaVu Sans\"", true},
    {OptionKey::Size, "size", applySize, "2"},
    {OptionKey::Align, "align", applyAlign, "center"},
    {OptionKey::Spacing, "spacing", applySpacing, "0.05"},
    {OptionKey::Line, "line", applyLine, "1.5"},
    {OptionKey::Id, "id", applyId, "logo", true},
    {OptionKey::Z, "z", applyZ, "0.5"},
    {OptionKey::Bevel, "bevel", applyBevel, "0.05"},
}};

constexpr bool rowsInOrder() {
    for (std::size_t i = 0; i < kOptions.size(); ++i)
        if (static_cast<std::size_t>(kOptions[i].key) != i) return false;
    return true;
}
static_assert(rowsInOrder(), "kOptions lists the options in the order of OptionKey");

}  // namespace

Span<const OptionInfo> options() noexcept { return {kOptions.data(), kOptions.size()}; }

const OptionInfo* optionNamed(std::string_view name) noexcept {
    for (const OptionInfo& o : kOptions)
        if (o.name == name) return &o;
    return nullptr;
}

std::string listOptions(OptionSet set) {
    std::vector<std::string> keys;
    for (const OptionInfo& o : kOptions)
        if (contains(set, o.key)) keys.push_back(std::string(o.name) + "=");
    return listOf(std::vector<std::string_view>(keys.begin(), keys.end()), "or");
}

std::string ownersOf(OptionKey key) {
    // Every curve takes it: "curves", and the surfaces that also do.
    bool everyCurve = true;
    std::vector<std::string_view> stems;
    std::vector<std::string_view> surfaces;
    for (const ObjectKindInfo& row : objectKinds()) {
        const bool takes = contains(row.options, key);
        if (isCurve(row.kind) && !takes) everyCurve = false;
        if (takes && std::find(stems.begin(), stems.end(), row.stem) == stems.end()) stems.push_back(row.stem);
        if (takes && !isCurve(row.kind)) surfaces.push_back(row.stem);
    }
    if (!everyCurve) return listOf(stems, "and");
    return surfaces.empty() ? "curves" : "curves and " + listOf(surfaces, "and");
}

std::optional<std::vector<double>> parseList(const std::string& text, std::string& problem) {
    std::vector<double> out;
    std::size_t pos = 0;
    while (true) {
        const std::size_t end = std::min(text.find(',', pos), text.size());
        const std::string part = text.substr(pos, end - pos);
        const auto x = parseNumber(part, part.empty() ? text : part, problem);
        if (!x) return std::nullopt;
        out.push_back(*x);
        if (end == text.size()) break;
        pos = end + 1;
    }
    return out;
}

}  // namespace swept::swp
