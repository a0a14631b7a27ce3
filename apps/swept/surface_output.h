// Building a model's surfaces, reporting their checks, and writing them as
// mesh files (OBJ, STL, PLY, glTF, 3MF): what `swept build`, `swept check`
// and `swept demo` share.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "command_outputs.h"
#include "model_input.h"
#include "options.h"
#include "swept/io/mesh_file.h"
#include "swept/mesh/mesh.h"
#include "swept/mesh/mesh_export.h"

namespace swept::cli {

/// `swept build`'s options.
struct BuildArgs {
    ModelArgs model;
    std::string output;           ///< FILE.EXT, or DIR/ for one file per surface
    std::string prefix;           ///< course style: PREFIX_NAME.obj per surface
    std::string format;           ///< --format NAME; "" for the output's extension
    bool ascii = false;           ///< --ascii: STL or PLY as text
    bool separateBuffer = false;  ///< --bin: a .gltf's buffer beside it, as FILE.bin
    std::string up;               ///< --up y|z; "" for the format's own
    std::string drawnUp;          ///< --drawn-up y|z; "" for y (the course's models)
    std::string scaleText;        ///< --scale S; "" for 1
    std::string unit;             ///< --unit (3MF); "" for millimetres
    std::string jobsText;         ///< -j N: models built at once
    bool jobsGiven = false;       ///< -j was given (else one per core)
};

/// How the meshes are written: the format and what is done to them first.
struct MeshOutput {
    MeshFormat format = MeshFormat::Obj;
    UpAxis drawnUp = UpAxis::Y;  ///< the model's up
    UpAxis up = UpAxis::Y;       ///< the reading program's up
    double scale = 1.0;
    bool separateBuffer = false;  ///< a .gltf's buffer in FILE.bin beside it
    MeshFileOptions file;
};

/// Adds -o, --prefix, --format, --ascii, --bin, --up, --drawn-up, --scale and --unit to `cmd`.
void addMeshOutputOptions(CLI::App& cmd, BuildArgs& args);

/// The output's format (--format, else the extension of -o: none means
/// OBJ, one swept does not write is an error listing those it does; OBJ
/// for standard output and for a file per surface) and the options, checked
/// before anything is built. nullopt, with a message, on a usage error.
std::optional<MeshOutput> resolveMeshOutput(const BuildArgs& args, std::ostream& err);

/// What writing the surfaces of `m` in `format` holds: OBJ streams them one
/// at a time; the other formats hold every mesh until the file is written,
/// and their writers copies of them.
void addMeshWriterMemory(const Loaded& m, const std::vector<std::size_t>& surfaces, MeshFormat format,
                         MemoryEstimate& estimate);

/// One surface built and checked.
struct Built {
    Mesh mesh;
    bool ok = true;
    bool closed = false;        ///< meant to enclose a volume
    std::size_t nonFinite = 0;  ///< NaN or infinite numbers: such a mesh is never written
};

/// Builds and checks surface `index`; prints its line (only a failure when
/// quiet) on `out`. With `intersections` (swept check) it also searches the
/// mesh for triangles that pass through each other (mesh/intersections.h):
/// a failure for a surface that encloses a volume, a warning otherwise.
/// With -v the numbers to every digit go to `notes` (standard error when
/// null; a job of `swept build -j` passes its own).
Built buildAndReport(const Loaded& m, std::size_t index, std::ostream& out, bool quiet, bool intersections = false,
                     std::ostream* notes = nullptr);

/// The model's surfaces that have a name (those named '.' are never written).
std::vector<std::size_t> namedSurfaces(const SwpModel& model);

/// Whether `args` asks for a file per surface (`--prefix`, `-o DIR/`, or
/// `-o` of an existing folder) rather than one file.
bool writesOneFilePerSurface(const BuildArgs& args);

/// The per-surface files of `-o DIR/` or `--prefix P` (NAME.EXT for the
/// format's extension), in surface order;
/// nullopt (reported) when a name cannot be made or two surfaces would
/// share a file.
std::optional<std::vector<std::string>> perSurfacePaths(const Loaded& m, const std::vector<std::size_t>& surfaces,
                                                        const BuildArgs& args, MeshFormat format, std::ostream& err);

/// What writing produced, for a summary.
struct Written {
    std::size_t surfaces = 0, vertices = 0, triangles = 0;
    bool allChecksPassed = true;
};

/// Builds the surfaces and stages their files in `files` (committed by the
/// caller): one file with an object per surface, or a file per surface for
/// `--prefix` and `-o DIR/`, named by fileNameFor (io/file_names.h), each
/// mesh turned and scaled as `output` says.
/// Every target is resolved and checked (a name collision, an input, a
/// folder where a file goes) before the first surface is built; each file
/// is written and closed before the next is opened. nullopt on an error
/// (already reported).
std::optional<Written> writeSurfaces(const Loaded& m, const std::vector<std::size_t>& surfaces, const BuildArgs& args,
                                     const MeshOutput& output, const std::string& source, CommandOutputs& files,
                                     std::ostream& out, std::ostream& err);

}  // namespace swept::cli
