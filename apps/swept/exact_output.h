// Writing a model's exact geometry as STEP or IGES: what `swept build`
// does for -o FILE.step, .stp, .igs or .iges.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

#include "surface_output.h"

namespace swept::cli {

/// The named objects of `m` (curves and surfaces) with their exact forms,
/// turned and scaled as `output` says, into one STEP or IGES file (or a file
/// per object for -o DIR/ and --prefix), staged in `files`. An object
/// without an exact form (a sweep, a screw) is left out with a warning, and
/// named in the file's description; caps a mesh would add are named too. A
/// line per object on `out` (on `err` when the file goes to standard
/// output). nullopt on an error (already reported), and when no object has
/// an exact form.
std::optional<Written> writeExactForms(const Loaded& m, const BuildArgs& args, const MeshOutput& output,
                                       const std::string& source, CommandOutputs& files, std::ostream& out,
                                       std::ostream& err);

/// The time of writing as the file formats write it, UTC: from
/// SOURCE_DATE_EPOCH when that is set (reproducible files), else now.
/// `iso` "2026-12-24T03:00:00" (STEP), else "20261224.030000" (IGES).
std::string writingTime(bool iso);

}  // namespace swept::cli
