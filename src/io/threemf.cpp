#include "swept/io/threemf.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <vector>

#include <Model/COM/NMR_DLLInterfaces.h>
#include <zip.h>

#include "swept/io/file_names.h"
#include "swept/io/printable.h"

namespace swept {

namespace {

/// A lib3mf object, released when it goes.
// (lib3mf's handles are PLib3MFBase*: pointers to its opaque objects.)
struct Released {
    void operator()(NMR::PLib3MFBase* p) const noexcept {
        if (p) NMR::lib3mf_release(p);
    }
};
using Handle = std::unique_ptr<NMR::PLib3MFBase, Released>;

/// What went wrong in a lib3mf call, as a sentence.
std::string lib3mfError(NMR::PLib3MFBase* instance, const std::string& what) {
    DWORD code = 0;
    LPCSTR message = nullptr;
    std::string why;
    if (instance && NMR::lib3mf_getlasterror(instance, &code, &message) == LIB3MF_OK && message && *message)
        why = message;
    return "lib3mf could not " + what + (why.empty() ? "" : ": " + why);
}

/// A UUID made from `bytes` (the FNV-1a hashes of them and of them with a
/// byte more), shaped as RFC 9562's version 8 (custom): the same meshes
/// give the same file, run after run, where lib3mf would draw random ones.
std::string stableUuid(const std::string& bytes) {
    std::uint64_t h[2] = {fnv1a64(bytes), fnv1a64(bytes + '\x01')};
    h[0] = (h[0] & ~0xf000ull) | 0x8000ull;                              // version 8
    h[1] = (h[1] & ~(std::uint64_t{3} << 62)) | std::uint64_t{2} << 62;  // variant 10
    char text[37];
    std::snprintf(text, sizeof text, "%08x-%04x-%04x-%04x-%012llx", static_cast<unsigned>(h[0] >> 32),
                  static_cast<unsigned>((h[0] >> 16) & 0xffff), static_cast<unsigned>(h[0] & 0xffff),
                  static_cast<unsigned>(h[1] >> 48), static_cast<unsigned long long>(h[1] & 0xffffffffffffull));
    return text;
}

/// What identifies mesh `k` of a file: its name, place and every number.
std::string meshIdentity(const NamedMesh& m, std::size_t k) {
    std::string bytes = std::to_string(k) + ':' + std::string(m.name) + ':';
    const Mesh& mesh = *m.mesh;
    bytes.append(reinterpret_cast<const char*>(mesh.positions.data()), mesh.positions.size() * sizeof(glm::vec3));
    bytes.append(reinterpret_cast<const char*>(mesh.indices.data()), mesh.indices.size() * sizeof(std::uint32_t));
    return bytes;
}

/// The model part (3D/3dmodel.model) of a 3MF package, unzipped by
/// libzip; "" when it cannot be read.
std::string modelPart(const std::vector<BYTE>& package) {
    zip_error_t error;
    zip_error_init(&error);
    std::string text;
    zip_source_t* source = zip_source_buffer_create(package.data(), package.size(), 0, &error);
    zip_t* archive = source ? zip_open_from_source(source, ZIP_RDONLY, &error) : nullptr;
    if (!archive && source) zip_source_free(source);
    if (archive) {
        if (zip_file_t* file = zip_fopen(archive, "3D/3dmodel.model", 0)) {
            char block[4096];
            for (zip_int64_t n; (n = zip_fread(file, block, sizeof block)) > 0;)
                text.append(block, static_cast<std::size_t>(n));
            zip_fclose(file);
        }
        zip_discard(archive);  // read only: frees the source too
    }
    zip_error_fini(&error);
    return text;
}

/// Whether lib3mf writes a coordinate cut to 6 decimals rather than
/// rounded (1.8.1 prints 0.1234567 as "0.123456"): a one-triangle package
/// written by lib3mf and its text read, once. (Not through lib3mf's own
/// reader, which leaves libzip's file handles open.)
bool lib3mfTruncates() {
    const auto probe = []() {
        NMR::PLib3MFModel* raw = nullptr;
        if (NMR::lib3mf_createmodel(&raw) != LIB3MF_OK) return false;
        const Handle model(raw);
        NMR::PLib3MFModelMeshObject* object = nullptr;
        if (NMR::lib3mf_model_addmeshobject(model.get(), &object) != LIB3MF_OK) return false;
        const Handle held(object);
        NMR::MODELMESHVERTEX v[3] = {{{0.1234567f, 0.0f, 0.0f}}, {{1.0f, 0.0f, 0.0f}}, {{0.0f, 1.0f, 0.0f}}};
        NMR::MODELMESHTRIANGLE t[1] = {{{0, 1, 2}}};
        NMR::PLib3MFModelWriter* rawWriter = nullptr;
        if (NMR::lib3mf_meshobject_setgeometry(object, v, 3, t, 1) != LIB3MF_OK ||
            NMR::lib3mf_model_querywriter(model.get(), "3mf", &rawWriter) != LIB3MF_OK)
            return false;
        const Handle writer(rawWriter);
        ULONG64 size = 0;
        if (NMR::lib3mf_writer_getstreamsize(writer.get(), &size) != LIB3MF_OK) return false;
        std::vector<BYTE> bytes(static_cast<std::size_t>(size));
        if (NMR::lib3mf_writer_writetobuffer(writer.get(), bytes.data(), size) != LIB3MF_OK) return false;
        return modelPart(bytes).find("x=\"0.123456\"") != std::string::npos;
    };
    static const bool truncates = probe();
    return truncates;
}

DWORD unitOf(LengthUnit unit) {
    switch (unit) {
        case LengthUnit::Micron:
            return NMR::MODELUNIT_MICROMETER;
        case LengthUnit::Millimetre:
            return NMR::MODELUNIT_MILLIMETER;
        case LengthUnit::Centimetre:
            return NMR::MODELUNIT_CENTIMETER;
        case LengthUnit::Inch:
            return NMR::MODELUNIT_INCH;
        case LengthUnit::Foot:
            return NMR::MODELUNIT_FOOT;
        case LengthUnit::Metre:
            return NMR::MODELUNIT_METER;
    }
    return NMR::MODELUNIT_MILLIMETER;
}

}  // namespace

bool writeThreeMf(std::ostream& out, Span<const NamedMesh> meshes, const MeshFileOptions& options, std::string& error) {
    NMR::PLib3MFModel* raw = nullptr;
    if (NMR::lib3mf_createmodel(&raw) != LIB3MF_OK) return (error = "lib3mf could not make a model", false);
    const Handle model(raw);
    if (NMR::lib3mf_model_setunit(model.get(), unitOf(options.unit)) != LIB3MF_OK)
        return (error = lib3mfError(model.get(), "set the unit"), false);

    std::vector<NMR::MODELMESHVERTEX> vertices;
    std::vector<NMR::MODELMESHTRIANGLE> triangles;
    std::string everything;  // for the build's UUID
    for (std::size_t k = 0; k < meshes.size(); ++k) {
        const NamedMesh& m = meshes[k];
        const Mesh& mesh = *m.mesh;
        if (mesh.positions.size() > std::numeric_limits<DWORD>::max() ||
            mesh.triangleCount() > std::numeric_limits<DWORD>::max())
            return (error = "a mesh has more vertices or triangles than 3MF can number", false);
        NMR::PLib3MFModelMeshObject* object = nullptr;
        if (NMR::lib3mf_model_addmeshobject(model.get(), &object) != LIB3MF_OK)
            return (error = lib3mfError(model.get(), "add a mesh object"), false);
        const Handle held(object);
        const std::string name = printableText(m.name);
        if (NMR::lib3mf_object_setnameutf8(object, name.c_str()) != LIB3MF_OK)
            return (error = lib3mfError(object, "name an object '" + name + "'"), false);
        // A solid to print where the surface encloses a volume; otherwise a
        // surface (3MF core 1.2.3), which a slicer does not fill.
        const DWORD type = m.closed ? NMR::MODELOBJECTTYPE_MODEL : NMR::MODELOBJECTTYPE_SURFACE;
        if (NMR::lib3mf_object_settype(object, type) != LIB3MF_OK)
            return (error = lib3mfError(object, "set the type of '" + name + "'"), false);
        // lib3mf writes 6 decimals; where it cuts them, half a unit of the
        // last one added away from zero makes the cut a rounding (to the
        // nearest, halves away from zero), so that the solid does not
        // shrink towards the origin by up to a micron in a metre.
        const float half = lib3mfTruncates() ? 0.5e-6f : 0.0f;
        vertices.resize(mesh.positions.size());
        for (std::size_t v = 0; v < vertices.size(); ++v)
            for (int c = 0; c < 3; ++c) {
                const float x = mesh.positions[v][c];
                vertices[v].m_fPosition[c] = x + std::copysign(half, x);
            }
        triangles.resize(mesh.triangleCount());
        for (std::size_t f = 0; f < triangles.size(); ++f)
            for (std::size_t c = 0; c < 3; ++c) triangles[f].m_nIndices[c] = mesh.indices[3 * f + c];
        if (NMR::lib3mf_meshobject_setgeometry(object, vertices.data(), static_cast<DWORD>(vertices.size()),
                                               triangles.data(), static_cast<DWORD>(triangles.size())) != LIB3MF_OK)
            return (error = lib3mfError(object, "take the mesh of '" + name + "'"), false);
        NMR::PLib3MFModelBuildItem* item = nullptr;
        if (NMR::lib3mf_model_addbuilditem(model.get(), object, nullptr, &item) != LIB3MF_OK)
            return (error = lib3mfError(model.get(), "place '" + name + "' in the build"), false);
        const Handle heldItem(item);
        const std::string identity = stableUuid(meshIdentity(m, k));
        everything += identity;
        if (NMR::lib3mf_object_setuuidutf8(object, identity.c_str()) != LIB3MF_OK ||
            NMR::lib3mf_builditem_setuuidutf8(item, stableUuid("item:" + identity).c_str()) != LIB3MF_OK)
            return (error = lib3mfError(object, "set the UUIDs of '" + name + "'"), false);
    }
    if (NMR::lib3mf_model_setbuilduuidutf8(model.get(), stableUuid("build:" + everything).c_str()) != LIB3MF_OK)
        return (error = lib3mfError(model.get(), "set the build's UUID"), false);

    NMR::PLib3MFModelWriter* rawWriter = nullptr;
    if (NMR::lib3mf_model_querywriter(model.get(), "3mf", &rawWriter) != LIB3MF_OK)
        return (error = lib3mfError(model.get(), "make a 3MF writer"), false);
    const Handle writer(rawWriter);
    ULONG64 size = 0;
    if (NMR::lib3mf_writer_getstreamsize(writer.get(), &size) != LIB3MF_OK)
        return (error = lib3mfError(writer.get(), "size the package"), false);
    std::vector<BYTE> bytes(static_cast<std::size_t>(size));
    if (NMR::lib3mf_writer_writetobuffer(writer.get(), bytes.data(), size) != LIB3MF_OK)
        return (error = lib3mfError(writer.get(), "write the package"), false);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!out.flush()) return (error = "the stream failed", false);
    return true;
}

}  // namespace swept
