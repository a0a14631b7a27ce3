// Exact geometry as STEP: ISO 10303-21 (Part 21) exchange files of NURBS
// curves and surfaces under the AP242 schema.
#pragma once

#include <ostream>
#include <string>
#include <string_view>

#include "swept/io/mesh_file.h"
#include "swept/math/span.h"
#include "swept/scene/exact_form.h"

namespace swept {

struct StepOptions {
    /// The unit the coordinates are in (the representation context's
    /// LENGTH_UNIT: an SI unit, or the inch or the foot converted from the
    /// millimetre); they are written as they are.
    LengthUnit unit = LengthUnit::Millimetre;
    /// The distance in model units below which a reader may treat points as
    /// one (GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT's distance_accuracy_value).
    double uncertainty = 1e-7;
    /// FILE_DESCRIPTION: a sentence about the file ("sweeps approximated
    /// within 0.01"); any bytes, written escaped, in strings of at most 256
    /// characters (the attribute is a list of STRING(256)).
    std::string description = "Exact NURBS geometry written by swept";
    /// FILE_NAME: the file's own name and its time stamp (ISO 8601,
    /// "2026-12-24T03:00:00"); both may be empty, so that the same model
    /// always writes the same bytes.
    std::string fileName;
    std::string timeStamp;
    /// The PRODUCT the geometry is the shape of.
    std::string productName = "swept model";
};

/// Writes the objects that have an exact form (exists(); the others are
/// skipped) as one STEP file, schema AP242_MANAGED_MODEL_BASED_3D_ENGINEERING_MIM_LF:
/// a PRODUCT, its PRODUCT_DEFINITION and PRODUCT_DEFINITION_SHAPE, and the
/// SHAPE_DEFINITION_REPRESENTATION of one GEOMETRICALLY_BOUNDED_SURFACE_SHAPE_REPRESENTATION
/// (GEOMETRICALLY_BOUNDED_WIREFRAME_SHAPE_REPRESENTATION when there are only
/// curves) in a context of the unit, radians, steradians and the
/// uncertainty. Each object is one GEOMETRIC_SET (GEOMETRIC_CURVE_SET) named
/// as the object, holding its curves and surfaces, each named so too:
/// - a curve as B_SPLINE_CURVE_WITH_KNOTS, or, when its weights differ, the
///   complex entity of BOUNDED_CURVE, B_SPLINE_CURVE, B_SPLINE_CURVE_WITH_KNOTS,
///   CURVE, GEOMETRIC_REPRESENTATION_ITEM, RATIONAL_B_SPLINE_CURVE and
///   REPRESENTATION_ITEM;
/// - a surface as B_SPLINE_SURFACE_WITH_KNOTS, or the rational complex
///   entity likewise, control points listed u-major (P_ij, i along u);
/// with the degree, CARTESIAN_POINTs, the distinct knots and their
/// multiplicities, knot_spec .UNSPECIFIED., closed .T. where the ends meet
/// (within 1e-12 of the size), self_intersect .U. (not examined). Numbers are
/// the shortest decimals that read back exactly (part21Real), strings
/// escaped (part21String). The curves and surfaces must be valid
/// (validate) and finite. Returns false if the stream failed.
bool writeStep(std::ostream& out, Span<const ExactForm> objects, const StepOptions& options = {});

/// A REAL as Part 21 writes it (§6.3.2: digits, a point, optionally E and
/// the exponent): the shortest decimal that reads back as v, with a point
/// added where it has none: "1.", "0.1", "-0.", "1.E+100", "5.E-324". v
/// must be finite.
[[nodiscard]] std::string part21Real(double v);

/// A STRING as Part 21 writes it, quotes included (§6.3.3): printable ASCII
/// as it is but ' doubled and \ doubled, and every other character of the
/// UTF-8 text as \X2\hhhh\X0\ (four hex digits per UCS-2 character, runs
/// kept together; \X4\ with eight digits past U+FFFF); a byte that is not
/// part of well-formed UTF-8 counts as the Latin-1 character of its value.
[[nodiscard]] std::string part21String(std::string_view text);

}  // namespace swept
