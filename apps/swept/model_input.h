// Reading a model for a command: parse, report, check the memory budget
// (what a command writes: command_outputs.h).
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "options.h"
#include "swept/scene/budget.h"
#include "swept/scene/build.h"
#include "swept/scene/swp_model.h"

namespace swept::cli {

/// A model read and parsed. Each command then holds what it will compute
/// to the memory budget (fitsBudget) before it does any of it.
struct Loaded {
    std::string name;  ///< as shown in messages
    SwpModel model;
    BuildOptions options;
    std::uint64_t textBytes = 0;  ///< size of the model's text
};

/// Reads MODEL (a path, or - for standard input: a closed or directory
/// standard input is an error) and parses it with the command's options;
/// diagnostics go to `err`, in line order (warnings only without -q), and
/// with -v what was read.
std::optional<Loaded> load(const ModelArgs& args, std::ostream& err);

/// Whether `path` can be opened for reading and is no directory; if not,
/// "swept: cannot open 'PATH': REASON" or "swept: cannot read 'PATH': it
/// is a directory" on `err` (what load says too).
bool canOpen(const std::string& path, std::ostream& err);

/// The model read from text named `name` in messages.
std::optional<Loaded> loadText(const std::string& text, const std::string& name, const ModelArgs& args,
                               std::ostream& err);

/// Peak resident memory of the program before it reads a model: the
/// executable, the C++ runtime, GLU (the caps' tessellator) with the GL
/// dispatch library it loads, the glTF and 3MF writers' libraries
/// (tinygltf, lib3mf, libzip), the text and SVG readers' (FreeType,
/// HarfBuzz, fontconfig, tinyxml2, with glib, libpng and brotli), and
/// CLI11's parsed command line (measured by /usr/bin/time as `swept check`
/// of a one-line model: 11.5 MiB), and 1 MiB for the allocator's slack
/// (arenas, the unused tails of pages).
inline constexpr std::uint64_t kProcessBaselineBytes = std::uint64_t(25) << 19;

/// A run's estimate with the process's baseline and the parsed model held.
MemoryEstimate baseEstimate(const Loaded& m);

/// Adds building `surfaces` one at a time, each built, checked, used and
/// dropped before the next (build, check); `searched` when each is also
/// searched for self-intersections (check).
void addSurfacesOneAtATime(const Loaded& m, const std::vector<std::size_t>& surfaces, MemoryEstimate& estimate,
                           bool searched = false);

/// Adds the OBJ writer's buffer (io/obj.h: 1 MiB and a line, written
/// through, so touched whole), held while surfaces are written.
void addObjWriter(MemoryEstimate& estimate);

/// Holds the run to the memory budget: true when `estimate` fits it and the
/// meshes of `surfaces` can be indexed; otherwise the errors (at the
/// object that needs the most) and "nothing written" on `err`.
bool fitsBudget(const Loaded& m, const std::vector<std::size_t>& surfaces, const MemoryEstimate& estimate,
                std::ostream& err);

/// Bytes of CSV text of `rows` rows of `numbers` shortest-form numbers
/// after a row index, at most (24 characters a number, 20 an index).
std::uint64_t csvBytes(std::uint64_t rows, std::uint64_t numbers);

/// The N of @N for the curve that is object `index`: its place among the
/// model's curves, from 1.
std::size_t curveNumber(const SwpModel& model, std::size_t index);

/// What --curve's help says it takes.
inline constexpr const char* kCurveHelp =
    "a curve's name, or @N for the N-th curve of the file (counting curves only, from 1)";

/// The curve named `spec` (a name, or @N for the N-th curve of the file,
/// counting curves only, from 1); otherwise a message that says how many
/// curves the model has and lists them.
std::optional<std::size_t> findCurve(const Loaded& m, const std::string& spec, const char* command, std::ostream& err);

}  // namespace swept::cli
