// Exact geometry as IGES 5.3: rational B-spline curves (entity 126) and
// surfaces (entity 128) in a fixed-format ASCII file.
#pragma once

#include <ostream>
#include <string>
#include <string_view>

#include "swept/io/mesh_file.h"
#include "swept/math/span.h"
#include "swept/scene/exact_form.h"

namespace swept {

struct IgesOptions {
    /// The unit the coordinates are in (the Global section's units flag and
    /// name: 9 UM, 2 MM, 10 CM, 1 IN, 4 FT, 6 M); they are written as they are.
    LengthUnit unit = LengthUnit::Millimetre;
    /// The Global section's minimum resolution, in model units.
    double resolution = 1e-7;
    /// The Start section: a sentence about the file, any length (control
    /// characters written as hollerith() writes them).
    std::string description = "Exact NURBS geometry written by swept";
    /// The Global section's file name ("" leaves it out) and its dates of
    /// generation and of the model change, as IGES writes a date
    /// ("YYYYMMDD.HHNNSS", UTC). Readers require the dates, so the default
    /// is the Unix epoch, which says "not given" and keeps the bytes of a
    /// model's file the same from run to run; a program passes the time of
    /// writing.
    std::string fileName;
    std::string timeStamp = "19700101.000000";
};

/// Writes the objects that have an exact form (exists(); the others are
/// skipped) as one IGES 5.3 file (IGES 5.3, §2): Start, Global, Directory
/// Entry, Parameter Data and Terminate sections of 80-column records, each
/// ending in its section letter and sequence number; parameters delimited
/// by ',' and ';', strings as Hollerith constants. Each curve is an entity
/// 126 and each surface an entity 128, form 0, with
/// - PROP1 planar (126: every control point in one plane, whose normal is
///   given) or closed in u (128), PROP2 closed (126) or closed in v (128)
///   where the ends meet within 1e-12 of the size, PROP3 polynomial where
///   every weight is the same, PROP4 (and 128's PROP5) periodic 0: the knots
///   are written in full, the non-periodic form of any curve;
/// - the knots, the weights and the control points (128: u running
///   fastest), then the parameter range, the domain;
/// - the object's name as a Name property (entity 406, form 15) that the
///   entity points to, and its first 8 characters as the entity label
///   (printable ASCII; any other byte, and a blank, as '_').
/// Numbers are the shortest decimals that read back exactly (igesReal). The
/// curves and surfaces must be valid (validate) and finite. Returns false
/// if the stream failed.
bool writeIges(std::ostream& out, Span<const ExactForm> objects, const IgesOptions& options = {});

/// A real as IGES writes it: the shortest decimal that reads back as v,
/// always with a decimal point and with a D exponent (double precision):
/// "1.", "0.1", "-0.", "1.D+100", "1.5D-07". v must be finite.
[[nodiscard]] std::string igesReal(double v);

/// A Hollerith string: the byte count, H, the bytes ("5Hhello"); control
/// characters (0x00-0x1F, 0x7F), which would break a record, as \xNN and a
/// backslash as \\ (printableText's escapes).
[[nodiscard]] std::string hollerith(std::string_view text);

}  // namespace swept
