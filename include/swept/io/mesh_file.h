// The mesh file formats swept writes, how a path or a name picks one, and
// what the writers share: a list of named meshes and a few options.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "swept/io/obj.h"
#include "swept/math/span.h"
#include "swept/math/up_axis.h"
#include "swept/mesh/mesh.h"

namespace swept {

enum class MeshFormat {
    Obj,      ///< Wavefront OBJ text (obj.h): every program
    Stl,      ///< STL (stl.h): every slicer; binary, or ASCII
    Ply,      ///< PLY (ply.h): MeshLab, point and scan tools; binary little-endian, or ASCII
    Glb,      ///< glTF 2.0 binary (gltf.h): three.js, Blender, web viewers, game engines
    Gltf,     ///< glTF 2.0 JSON with its buffer embedded (gltf.h)
    ThreeMf,  ///< 3MF core (threemf.h): PrusaSlicer, Cura, Bambu Studio
    Step,     ///< STEP AP242 (step.h): exact NURBS geometry, not a mesh, for CAD
    Iges,     ///< IGES 5.3 (iges.h): exact NURBS geometry, not a mesh, for CAD
};

/// A format's name (as --format takes it) and the extensions that pick it.
struct MeshFormatInfo {
    MeshFormat format;
    std::string_view name;        ///< "obj", "stl", ...
    std::string_view extensions;  ///< "stl", or "step stp": the first is the one written
    bool binary;                  ///< bytes that are no text (refused on a terminal)
    bool exact;                   ///< the exact geometry (writeStep, writeIges), not a mesh
    std::string_view what;        ///< for --help and errors
};

[[nodiscard]] Span<const MeshFormatInfo> meshFormats() noexcept;
[[nodiscard]] const MeshFormatInfo& infoOf(MeshFormat format) noexcept;
/// The extension a format's files are written with: the first of its
/// extensions ("step" of "step stp").
[[nodiscard]] std::string_view writtenExtension(MeshFormat format) noexcept;
/// The format named `name` ("obj", "stl", "ply", "glb", "gltf", "3mf", "step", "iges";
/// any case); nullopt for another.
[[nodiscard]] std::optional<MeshFormat> meshFormatNamed(std::string_view name) noexcept;
/// The format of a path's extension (any case: "vase.STL"); nullopt when
/// it has none or another.
[[nodiscard]] std::optional<MeshFormat> meshFormatOfPath(std::string_view path) noexcept;
/// "obj, stl, ply, glb, gltf, 3mf, step, iges": the names --format takes.
[[nodiscard]] std::string meshFormatNameList();
/// ".obj, .stl, .ply, .glb, .gltf, .3mf, .step, .stp, .igs, .iges": for messages.
[[nodiscard]] std::string meshExtensionList();

/// The up axis a format's readers expect where --up is not given: z for
/// STL and 3MF (slicers stand the model on their xy plate) and STEP and
/// IGES (CAD programs built on OpenCASCADE, FreeCAD among them, are z-up),
/// y for the rest (glTF's own convention; Blender turns y-up OBJ and glTF
/// files itself).
[[nodiscard]] UpAxis defaultUp(MeshFormat format) noexcept;

/// One mesh of a file and its name (an OBJ object, an STL solid, a glTF
/// node and mesh, a 3MF object).
struct NamedMesh {
    std::string_view name;
    const Mesh* mesh = nullptr;
    bool closed = false;  ///< encloses a volume (3MF: a solid "model" object; otherwise a "surface")
};

/// 3MF's units.
enum class LengthUnit { Micron, Millimetre, Centimetre, Inch, Foot, Metre };
[[nodiscard]] std::optional<LengthUnit> lengthUnitNamed(std::string_view name) noexcept;
[[nodiscard]] std::string_view nameOf(LengthUnit unit) noexcept;

/// What the writers take besides the meshes.
struct MeshFileOptions {
    bool ascii = false;                        ///< STL and PLY: text instead of binary
    LengthUnit unit = LengthUnit::Millimetre;  ///< 3MF's unit attribute
    std::string description;                   ///< a line saying where the file comes from
    ObjFlavor objFlavor = ObjFlavor::Swept;    ///< OBJ: swept's text or the course's
};

/// Writes `meshes` to `out` in `format` (a mesh format: not STEP or IGES,
/// which take the exact forms). False, with `error` set to a sentence, when the
/// meshes do not fit the format (more than 2^32 - 1 triangles in an STL
/// file, say), a library refuses them, or the stream fails.
bool writeMeshFile(std::ostream& out, MeshFormat format, Span<const NamedMesh> meshes, const MeshFileOptions& options,
                   std::string& error);

}  // namespace swept
