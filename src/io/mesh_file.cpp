#include "swept/io/mesh_file.h"

#include <array>

#include "swept/io/file_names.h"
#include "swept/io/gltf.h"
#include "swept/io/ply.h"
#include "swept/io/stl.h"
#include "swept/io/threemf.h"

namespace swept {

namespace {

constexpr std::array<MeshFormatInfo, 8> kFormats{{
    {MeshFormat::Obj, "obj", "obj", false, false, "Wavefront OBJ text"},
    {MeshFormat::Stl, "stl", "stl", true, false, "STL, binary (--ascii for text)"},
    {MeshFormat::Ply, "ply", "ply", true, false, "PLY, binary little-endian (--ascii for text)"},
    {MeshFormat::Glb, "glb", "glb", true, false, "glTF 2.0 binary"},
    {MeshFormat::Gltf, "gltf", "gltf", false, false, "glTF 2.0 text, buffer embedded"},
    {MeshFormat::ThreeMf, "3mf", "3mf", true, false, "3MF package"},
    {MeshFormat::Step, "step", "step stp", false, true, "STEP AP242, exact NURBS geometry"},
    {MeshFormat::Iges, "iges", "igs iges", false, true, "IGES 5.3, exact NURBS geometry"},
}};

/// Calls f(extension) for each of a format's extensions.
template <class F>
void forEachExtension(const MeshFormatInfo& info, F&& f) {
    std::string_view rest = info.extensions;
    while (!rest.empty()) {
        const std::size_t space = rest.find(' ');
        f(rest.substr(0, space));
        rest = space == std::string_view::npos ? std::string_view() : rest.substr(space + 1);
    }
}

}  // namespace

Span<const MeshFormatInfo> meshFormats() noexcept { return {kFormats.data(), kFormats.size()}; }

const MeshFormatInfo& infoOf(MeshFormat format) noexcept {
    for (const MeshFormatInfo& f : kFormats)
        if (f.format == format) return f;
    return kFormats[0];
}

std::string_view writtenExtension(MeshFormat format) noexcept {
    const std::string_view all = infoOf(format).extensions;
    return all.substr(0, all.find(' '));
}

std::optional<MeshFormat> meshFormatNamed(std::string_view name) noexcept {
    for (const MeshFormatInfo& f : kFormats)
        if (sameIgnoringCase(f.name, name)) return f.format;
    return std::nullopt;
}

std::optional<MeshFormat> meshFormatOfPath(std::string_view path) noexcept {
    const std::string_view extension = extensionOf(path);
    if (extension.empty()) return std::nullopt;
    for (const MeshFormatInfo& f : kFormats) {
        bool found = false;
        forEachExtension(f, [&](std::string_view e) { found = found || sameIgnoringCase(e, extension); });
        if (found) return f.format;
    }
    return std::nullopt;
}

std::string meshFormatNameList() {
    std::string list;
    for (const MeshFormatInfo& f : kFormats) list += (list.empty() ? "" : ", ") + std::string(f.name);
    return list;
}

std::string meshExtensionList() {
    std::string list;
    for (const MeshFormatInfo& f : kFormats)
        forEachExtension(f, [&](std::string_view e) { list += (list.empty() ? "." : ", .") + std::string(e); });
    return list;
}

namespace {

constexpr std::array<std::pair<LengthUnit, std::string_view>, 6> kUnits{{
    {LengthUnit::Micron, "micron"},
    {LengthUnit::Millimetre, "mm"},
    {LengthUnit::Centimetre, "cm"},
    {LengthUnit::Inch, "inch"},
    {LengthUnit::Foot, "foot"},
    {LengthUnit::Metre, "m"},
}};

}  // namespace

std::optional<LengthUnit> lengthUnitNamed(std::string_view name) noexcept {
    for (const auto& [unit, text] : kUnits)
        if (sameIgnoringCase(text, name)) return unit;
    return std::nullopt;
}

std::string_view nameOf(LengthUnit unit) noexcept {
    for (const auto& [u, text] : kUnits)
        if (u == unit) return text;
    return "mm";
}

bool writeMeshFile(std::ostream& out, MeshFormat format, Span<const NamedMesh> meshes, const MeshFileOptions& options,
                   std::string& error) {
    switch (format) {
        case MeshFormat::Stl:
            return writeStl(out, meshes, options, error);
        case MeshFormat::Ply:
            return writePly(out, meshes, options, error);
        case MeshFormat::Glb:
            return writeGltf(out, meshes, true, options, error);
        case MeshFormat::Gltf:
            return writeGltf(out, meshes, false, options, error);
        case MeshFormat::ThreeMf:
            return writeThreeMf(out, meshes, options, error);
        case MeshFormat::Step:
        case MeshFormat::Iges:
            error = "STEP and IGES hold the exact forms, not meshes (writeStep, writeIges)";
            return false;
        case MeshFormat::Obj:
            break;
    }
    ObjWriter writer(out, options.objFlavor);
    if (!options.description.empty()) writer.comment(options.description);
    for (const NamedMesh& m : meshes) writer.write(*m.mesh, m.name);
    if (!writer.finish()) return (error = "the stream failed", false);
    return true;
}

UpAxis defaultUp(MeshFormat format) noexcept {
    switch (format) {
        case MeshFormat::Stl:
        case MeshFormat::ThreeMf:
        case MeshFormat::Step:
        case MeshFormat::Iges:
            return UpAxis::Z;
        default:
            return UpAxis::Y;
    }
}

}  // namespace swept
