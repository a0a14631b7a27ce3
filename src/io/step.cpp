#include "swept/io/step.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "exact_output.h"
#include "swept/io/printable.h"
#include "swept/version.h"

namespace swept {

std::string part21Real(double v) {
    std::string out;
    detail::appendReal(out, v, 'E');
    return out;
}

std::string part21String(std::string_view text) {
    static const char kHex[] = "0123456789ABCDEF";
    std::string out = "'";
    // The characters outside printable ASCII, in one \X2\ (or \X4\) run
    // until the next printable one.
    int run = 0;  // 0: none open, else 4 or 8 hex digits per character
    auto close = [&] {
        if (run != 0) out += "\\X0\\";
        run = 0;
    };
    for (std::size_t i = 0; i < text.size();) {
        Utf8Char c = utf8CharAt(text, i);
        if (c.length == 0) c = {1, static_cast<unsigned char>(text[i])};  // as Latin-1
        i += c.length;
        if (c.code >= 0x20 && c.code < 0x7F) {
            close();
            out += static_cast<char>(c.code);
            if (c.code == '\'' || c.code == '\\') out += static_cast<char>(c.code);
            continue;
        }
        const int digits = c.code > 0xFFFF ? 8 : 4;
        if (run != digits) {
            close();
            out += digits == 8 ? "\\X4\\" : "\\X2\\";
            run = digits;
        }
        for (int k = digits - 1; k >= 0; --k) out += kHex[(c.code >> (4 * k)) & 0xFu];
    }
    close();
    out += '\'';
    return out;
}

namespace {

/// The DATA section as it is built: entity instances numbered from #1.
class Part21Data {
public:
    /// Adds an instance of `text` (an entity, or a complex entity in
    /// parentheses) and returns its reference, "#n".
    std::string add(std::string text) {
        instances_.push_back(std::move(text));
        return ref(instances_.size());
    }
    /// Reserves the next number for an instance set later (define).
    std::size_t reserve() {
        instances_.emplace_back();
        return instances_.size();
    }
    void define(std::size_t id, std::string text) { instances_[id - 1] = std::move(text); }
    static std::string ref(std::size_t id) { return "#" + std::to_string(id); }

    /// "#n=TEXT;" lines, broken after a comma or a blank outside a string
    /// so that lines stay near 80 characters (a long string stays whole;
    /// Part 21 ignores line breaks).
    void write(std::ostream& out) const {
        std::string line;
        for (std::size_t k = 0; k < instances_.size(); ++k) {
            line = ref(k + 1) + "=";
            std::size_t lineStart = 0;
            bool inString = false;
            for (const char c : instances_[k]) {
                line += c;
                if (c == '\'') inString = !inString;
                if ((c == ',' || c == ' ') && !inString && line.size() - lineStart >= 64) {
                    line += '\n';
                    lineStart = line.size();
                }
            }
            line += ";\n";
            out << line;
        }
    }

private:
    std::vector<std::string> instances_;
};

std::string real(double v) { return part21Real(v); }

std::string logical(bool value) { return value ? ".T." : ".F."; }

/// "(a,b,c)" of the texts.
std::string list(const std::vector<std::string>& items) {
    std::string out = "(";
    for (std::size_t k = 0; k < items.size(); ++k) out += (k == 0 ? "" : ",") + items[k];
    return out + ")";
}

std::string realList(Span<const double> values) {
    std::vector<std::string> items;
    for (const double v : values) items.push_back(real(v));
    return list(items);
}

std::string countList(const std::vector<std::size_t>& counts) {
    std::vector<std::string> items;
    for (const std::size_t n : counts) items.push_back(std::to_string(n));
    return list(items);
}

std::string cartesianPoint(Part21Data& data, const Point3& p) {
    return data.add("CARTESIAN_POINT(''," + list({real(p.x), real(p.y), real(p.z)}) + ")");
}

std::string curveEntity(Part21Data& data, const Nurbs& curve, const std::string& name) {
    std::vector<std::string> points;
    for (const Point3& p : curve.points) points.push_back(cartesianPoint(data, p));
    const detail::KnotsWithMultiplicities k = detail::knotsWithMultiplicities(curve.knots);
    // B_SPLINE_CURVE's attributes, then B_SPLINE_CURVE_WITH_KNOTS's own.
    const std::string spline = std::to_string(curve.degree) + "," + list(points) + ",.UNSPECIFIED.," +
                               logical(detail::endsMeet(curve)) + ",.U.";
    const std::string knots = countList(k.multiplicities) + "," + realList(k.knots) + ",.UNSPECIFIED.";
    if (weightsAreEqual(curve.weights))
        return data.add("B_SPLINE_CURVE_WITH_KNOTS(" + part21String(name) + "," + spline + "," + knots + ")");
    // A complex instance: its partial entities in alphabetical order (Part 21 §11.2.5.3).
    return data.add("(BOUNDED_CURVE() B_SPLINE_CURVE(" + spline + ") B_SPLINE_CURVE_WITH_KNOTS(" + knots +
                    ") CURVE() GEOMETRIC_REPRESENTATION_ITEM() RATIONAL_B_SPLINE_CURVE(" + realList(curve.weights) +
                    ") REPRESENTATION_ITEM(" + part21String(name) + "))");
}

std::string surfaceEntity(Part21Data& data, const NurbsSurface& surface, const std::string& name) {
    const std::vector<double> weights = detail::weightsOf(surface);
    std::vector<std::string> rows, weightRows;
    for (std::size_t i = 0; i < surface.countU(); ++i) {
        std::vector<std::string> row;
        for (std::size_t j = 0; j < surface.countV(); ++j) row.push_back(cartesianPoint(data, surface.point(i, j)));
        rows.push_back(list(row));
        weightRows.push_back(realList({weights.data() + i * surface.countV(), surface.countV()}));
    }
    const detail::KnotsWithMultiplicities ku = detail::knotsWithMultiplicities(surface.knotsU);
    const detail::KnotsWithMultiplicities kv = detail::knotsWithMultiplicities(surface.knotsV);
    const std::string spline = std::to_string(surface.degreeU) + "," + std::to_string(surface.degreeV) + "," +
                               list(rows) + ",.UNSPECIFIED.," +
                               logical(detail::closesIn(surface, SurfaceDirection::U)) + "," +
                               logical(detail::closesIn(surface, SurfaceDirection::V)) + ",.U.";
    const std::string knots = countList(ku.multiplicities) + "," + countList(kv.multiplicities) + "," +
                              realList(ku.knots) + "," + realList(kv.knots) + ",.UNSPECIFIED.";
    if (weightsAreEqual(weights))
        return data.add("B_SPLINE_SURFACE_WITH_KNOTS(" + part21String(name) + "," + spline + "," + knots + ")");
    return data.add("(BOUNDED_SURFACE() B_SPLINE_SURFACE(" + spline + ") B_SPLINE_SURFACE_WITH_KNOTS(" + knots +
                    ") GEOMETRIC_REPRESENTATION_ITEM() RATIONAL_B_SPLINE_SURFACE(" + list(weightRows) +
                    ") REPRESENTATION_ITEM(" + part21String(name) + ") SURFACE())");
}

/// The length unit's instance: an SI unit, or the inch or the foot as a
/// unit converted from the millimetre (25.4 and 304.8 of them).
std::string lengthUnit(Part21Data& data, LengthUnit unit) {
    auto converted = [&](const char* name, const char* millimetres) {
        const std::string mm = data.add("(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.MILLI.,.METRE.))");
        const std::string measure =
            data.add("LENGTH_MEASURE_WITH_UNIT(LENGTH_MEASURE(" + std::string(millimetres) + ")," + mm + ")");
        const std::string exponents = data.add("DIMENSIONAL_EXPONENTS(1.,0.,0.,0.,0.,0.,0.)");
        return data.add("(CONVERSION_BASED_UNIT('" + std::string(name) + "'," + measure +
                        ") LENGTH_UNIT() NAMED_UNIT(" + exponents + "))");
    };
    switch (unit) {
        case LengthUnit::Micron:
            return data.add("(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.MICRO.,.METRE.))");
        case LengthUnit::Centimetre:
            return data.add("(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.CENTI.,.METRE.))");
        case LengthUnit::Metre:
            return data.add("(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT($,.METRE.))");
        case LengthUnit::Inch:
            return converted("INCH", "25.4");
        case LengthUnit::Foot:
            return converted("FOOT", "304.8");
        case LengthUnit::Millimetre:
            break;
    }
    return data.add("(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.MILLI.,.METRE.))");
}

/// The description as FILE_DESCRIPTION's list of STRING(256): pieces of
/// at most 256 characters, at least one.
std::vector<std::string> descriptionStrings(std::string_view text) {
    std::vector<std::string> pieces;
    std::size_t start = 0, at = 0, characters = 0;
    while (at < text.size()) {
        const std::size_t length = std::max<std::size_t>(utf8CharAt(text, at).length, 1);
        if (characters == 256) {
            pieces.push_back(part21String(text.substr(start, at - start)));
            start = at, characters = 0;
        }
        at += length, ++characters;
    }
    pieces.push_back(part21String(text.substr(start)));
    return pieces;
}

}  // namespace

bool writeStep(std::ostream& out, Span<const ExactForm> objects, const StepOptions& options) {
    Part21Data data;
    // The product whose shape the geometry is (AP242's part 41 chain).
    const std::string application = data.add("APPLICATION_CONTEXT('managed model based 3d engineering')");
    data.add(
        "APPLICATION_PROTOCOL_DEFINITION('international standard','ap242_managed_model_based_3d_engineering',2011," +
        application + ")");
    const std::string productContext = data.add("PRODUCT_CONTEXT(''," + application + ",'mechanical')");
    const std::string productName = part21String(options.productName);
    const std::string product =
        data.add("PRODUCT(" + productName + "," + productName + ",''," + list({productContext}) + ")");
    data.add("PRODUCT_RELATED_PRODUCT_CATEGORY('part',$," + list({product}) + ")");
    const std::string formation = data.add("PRODUCT_DEFINITION_FORMATION('',''," + product + ")");
    const std::string definitionContext =
        data.add("PRODUCT_DEFINITION_CONTEXT('part definition'," + application + ",'design')");
    const std::string definition =
        data.add("PRODUCT_DEFINITION('design',''," + formation + "," + definitionContext + ")");
    const std::string shape = data.add("PRODUCT_DEFINITION_SHAPE('',''," + definition + ")");
    const std::size_t representation = data.reserve();
    data.add("SHAPE_DEFINITION_REPRESENTATION(" + shape + "," + Part21Data::ref(representation) + ")");

    // The context: units and the uncertainty.
    const std::string length = lengthUnit(data, options.unit);
    const std::string angle = data.add("(NAMED_UNIT(*) PLANE_ANGLE_UNIT() SI_UNIT($,.RADIAN.))");
    const std::string solidAngle = data.add("(NAMED_UNIT(*) SI_UNIT($,.STERADIAN.) SOLID_ANGLE_UNIT())");
    const std::string uncertainty =
        data.add("UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(" + real(options.uncertainty) + ")," + length +
                 ",'distance_accuracy_value','confusion accuracy')");
    const std::string context = data.add("(GEOMETRIC_REPRESENTATION_CONTEXT(3) GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT(" +
                                         list({uncertainty}) + ") GLOBAL_UNIT_ASSIGNED_CONTEXT(" +
                                         list({length, angle, solidAngle}) + ") REPRESENTATION_CONTEXT('',''))");

    // The placement of the model space, then one set per object.
    const std::string origin = cartesianPoint(data, Point3(0.0));
    const std::string z = data.add("DIRECTION('',(0.,0.,1.))");
    const std::string x = data.add("DIRECTION('',(1.,0.,0.))");
    std::vector<std::string> items{data.add("AXIS2_PLACEMENT_3D(''," + origin + "," + z + "," + x + ")")};
    bool surfaces = false;
    for (const ExactForm& o : objects) surfaces = surfaces || (o.exists() && !o.surfaces.empty());
    for (const ExactForm& o : objects) {
        if (!o.exists()) continue;
        std::vector<std::string> elements;
        for (const Nurbs& c : o.curves) elements.push_back(curveEntity(data, c, o.name));
        for (const NurbsSurface& s : o.surfaces) elements.push_back(surfaceEntity(data, s, o.name));
        if (elements.empty()) continue;
        items.push_back(data.add((surfaces ? "GEOMETRIC_SET(" : "GEOMETRIC_CURVE_SET(") + part21String(o.name) + "," +
                                 list(elements) + ")"));
    }
    const std::string kind = surfaces ? "GEOMETRICALLY_BOUNDED_SURFACE_SHAPE_REPRESENTATION"
                                      : "GEOMETRICALLY_BOUNDED_WIREFRAME_SHAPE_REPRESENTATION";
    data.define(representation, kind + "(''," + list(items) + "," + context + ")");

    out << "ISO-10303-21;\nHEADER;\n";
    out << "FILE_DESCRIPTION(" << list(descriptionStrings(options.description)) << ",'2;1');\n";
    out << "FILE_NAME(" << part21String(options.fileName) << "," << part21String(options.timeStamp)
        << ",(''),(''),'swept " SWEPT_VERSION_STRING "','swept','');\n";
    out << "FILE_SCHEMA(('AP242_MANAGED_MODEL_BASED_3D_ENGINEERING_MIM_LF { 1 0 10303 442 1 1 4 }'));\n";
    out << "ENDSEC;\nDATA;\n";
    data.write(out);
    out << "ENDSEC;\nEND-ISO-10303-21;\n";
    return static_cast<bool>(out);
}

}  // namespace swept
