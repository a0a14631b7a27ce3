// Building a model's surfaces, reporting their checks, and writing them as
// OBJ files: what `swept build`, `swept check` and `swept demo` share.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "command_outputs.h"
#include "model_input.h"
#include "options.h"
#include "swept/mesh/mesh.h"

namespace swept::cli {

/// `swept build`'s options.
struct BuildArgs {
    ModelArgs model;
    std::string output;  ///< FILE.obj, or DIR/ for one file per surface
    std::string prefix;  ///< course style: PREFIX_NAME.obj per surface
};

/// One surface built and checked.
struct Built {
    Mesh mesh;
    bool ok = true;
    std::size_t nonFinite = 0;  ///< NaN or infinite numbers: such a mesh is never written
};

/// Builds and checks surface `index`; prints its line (only a failure when
/// quiet) on `out`. With `intersections` (swept check) it also searches the
/// mesh for triangles that pass through each other (mesh/intersections.h):
/// a failure for a surface that encloses a volume, a warning otherwise.
Built buildAndReport(const Loaded& m, std::size_t index, std::ostream& out, bool quiet, bool intersections = false);

/// The model's surfaces that have a name (those named '.' are never written).
std::vector<std::size_t> namedSurfaces(const SwpModel& model);

/// Whether `args` asks for a file per surface (`--prefix`, `-o DIR/`, or
/// `-o` of an existing folder) rather than one OBJ.
bool writesOneFilePerSurface(const BuildArgs& args);

/// The per-surface files of `-o DIR/` or `--prefix P`, in surface order;
/// nullopt (reported) when a name cannot be made or two surfaces would
/// share a file.
std::optional<std::vector<std::string>> perSurfacePaths(const Loaded& m, const std::vector<std::size_t>& surfaces,
                                                        const BuildArgs& args, std::ostream& err);

/// What writing produced, for a summary.
struct Written {
    std::size_t surfaces = 0, vertices = 0, triangles = 0;
    bool allChecksPassed = true;
};

/// Builds the surfaces and stages their OBJ files in `files` (committed by
/// the caller): one file with an object per surface, or a file per surface
/// for `--prefix` and `-o DIR/`, named by fileNameFor (io/file_names.h).
/// Every target is resolved and checked (a name collision, an input, a
/// folder where a file goes) before the first surface is built; each file
/// is written and closed before the next is opened. nullopt on an error
/// (already reported).
std::optional<Written> writeSurfaces(const Loaded& m, const std::vector<std::size_t>& surfaces, const BuildArgs& args,
                                     const std::string& source, CommandOutputs& files, std::ostream& out,
                                     std::ostream& err);

}  // namespace swept::cli
