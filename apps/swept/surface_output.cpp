#include "surface_output.h"

#include "console.h"
#include "exact_output.h"

#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <ostream>
#include <system_error>

#include "swept/io/file_names.h"
#include "swept/io/gltf.h"
#include "swept/io/obj.h"
#include "swept/io/printable.h"
#include "swept/math/saturating.h"
#include "swept/mesh/check.h"
#include "swept/mesh/intersections.h"

namespace swept::cli {

namespace {

std::string formatNumber(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

bool isDirectory(const std::string& path) {
    std::error_code ec;
    return std::filesystem::is_directory(path, ec);
}

/// The buffer file of a .gltf written with --bin: the path less its
/// extension, with .bin.
std::string binPathOf(const std::string& path) {
    const std::string_view extension = extensionOf(path);
    return (extension.empty() ? path : path.substr(0, path.size() - extension.size() - 1)) + ".bin";
}

/// The file name of `path` as a relative URI: every byte but A-Z a-z 0-9
/// - . _ ~ percent-encoded (RFC 3986), so that "a%2Fb.bin" is found.
std::string uriOfFile(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    std::string uri;
    for (const char c : path.substr(slash == std::string::npos ? 0 : slash + 1)) {
        const auto b = static_cast<unsigned char>(c);
        if (std::isalnum(b) || c == '-' || c == '.' || c == '_' || c == '~') {
            uri += c;
        } else {
            char hex[4];
            std::snprintf(hex, sizeof hex, "%%%02X", b);
            uri += hex;
        }
    }
    return uri;
}

}  // namespace

Built buildAndReport(const Loaded& m, std::size_t index, std::ostream& out, bool quiet, bool intersections,
                     std::ostream* notes) {
    const SwpObject& s = m.model.objects[index];
    const auto start = std::chrono::steady_clock::now();
    SurfaceMesh<float> surface = buildSurface<float>(m.model, index, m.options);
    const auto built = std::chrono::steady_clock::now();
    const MeshCheck check = checkMesh(surface.mesh);
    const auto checked = std::chrono::steady_clock::now();
    MeshVerdict verdict = judge(check, surface.closed);
    // Where the curves make the surface fold, with the numbers: always for
    // check, and with the reasons of a failure otherwise.
    if (intersections || !verdict.ok)
        for (std::string& w : foldingWarnings(m.model, index, m.options)) verdict.warnings.push_back(std::move(w));
    if (intersections && check.nonFinite == 0 && check.badIndices == 0) {
        judgeIntersections(findSelfIntersections(surface.mesh), surface.closed, verdict);
    }
    if (console().verbose) {
        // The report's numbers to every digit, for a program that checks a
        // file against them (the report rounds them to 6).
        char text[96];
        std::snprintf(text, sizeof text, surface.closed ? "volume %.17g, area %.17g" : "area %.17g",
                      surface.closed ? check.signedVolume : check.area, check.area);
        verboseNote(notes ? *notes : std::cerr, printableText(m.name) + ": " + labelOf(s) + ": " + text);
        // What the mesh holds and what it took: the figures of a memory or
        // speed question, per surface.
        const std::size_t bytes = surface.mesh.byteSize();
        const auto seconds = [](auto from, auto to) { return std::chrono::duration<double>(to - from).count(); };
        std::snprintf(text, sizeof text, "%.1f bytes a triangle; built in %.3f s, checked in %.3f s",
                      check.triangles ? double(bytes) / double(check.triangles) : 0.0, seconds(start, built),
                      seconds(built, checked));
        verboseNote(notes ? *notes : std::cerr,
                    printableText(m.name) + ": " + labelOf(s) + ": mesh " + bytesText(bytes) + ", " + text);
    }
    if (!quiet || !verdict.ok) {
        out << m.name << ": " << labelOf(s) << ": " << check.vertices << " vertices, " << check.triangles
            << " triangles, ";
        if (surface.closed)
            out << "closed, volume " << formatNumber(check.signedVolume);
        else
            out << "open";
        out << ", area " << formatNumber(check.area) << ": ";
        if (verdict.ok) {
            out << "ok";
            for (const std::string& w : verdict.warnings) out << "; warning: " << w;
        } else {
            out << "FAIL: ";
            for (std::size_t k = 0; k < verdict.failures.size(); ++k) out << (k ? ", " : "") << verdict.failures[k];
            for (const std::string& w : verdict.warnings) out << ", " << w;
            for (const std::string& why : explainSurface(m.model, index, m.options, check)) out << "; " << why;
        }
        out << '\n';
    }
    return {std::move(surface.mesh), verdict.ok, surface.closed, check.nonFinite};
}

std::vector<std::size_t> namedSurfaces(const SwpModel& model) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < model.objects.size(); ++i)
        if (isSurface(model.objects[i].kind) && !model.objects[i].anonymous()) out.push_back(i);
    return out;
}

std::optional<std::vector<std::string>> perSurfacePaths(const Loaded& m, const std::vector<std::size_t>& surfaces,
                                                        const BuildArgs& args, MeshFormat format, std::ostream& err) {
    // --prefix dir/run: dir/run_NAME.obj, "run_" counted in the file name's 255 bytes.
    std::string folder = args.output, before;
    if (!args.prefix.empty()) {
        const std::size_t slash = args.prefix.rfind('/');
        folder = slash == std::string::npos ? "." : args.prefix.substr(0, slash + 1);
        before = (slash == std::string::npos ? args.prefix : args.prefix.substr(slash + 1)) + "_";
    }
    std::vector<std::string> paths;
    std::map<std::string, std::size_t> owner;  // file name -> surface
    for (std::size_t index : surfaces) {
        const SwpObject& s = m.model.objects[index];
        const std::string file = fileNameFor(s.name, before, "." + std::string(writtenExtension(format)));
        if (file.empty()) {
            err << "swept build: the prefix '" << printableText(before) << "' leaves no room for a file name ("
                << kMaxFileNameBytes << " bytes at most); nothing written\n";
            return std::nullopt;
        }
        const auto [it, fresh] = owner.emplace(file, index);
        if (!fresh) {
            err << "swept build: " << labelOf(m.model.objects[it->second]) << " and " << labelOf(s)
                << " would both be written to '" << printableText(file) << "'; rename one; nothing written\n";
            return std::nullopt;
        }
        paths.push_back(folder == "." || folder.empty() ? file : joinPath(folder, file));
    }
    return paths;
}

bool writesOneFilePerSurface(const BuildArgs& args) {
    if (!args.prefix.empty()) return true;
    return !args.output.empty() && args.output != "-" && (args.output.back() == '/' || isDirectory(args.output));
}

void addMeshOutputOptions(CLI::App& cmd, BuildArgs& args) {
    cmd.add_option("-o,--output", args.output,
                   "FILE.EXT for all surfaces (an object each; the extension picks the format: " + meshExtensionList() +
                       "), DIR/ for NAME.EXT per surface, or - for standard output");
    cmd.add_option("--prefix", args.prefix, "write PREFIX_NAME.EXT per surface, as the course's program does");
    cmd.add_option("--format", args.format, "the format, whatever the extension: " + meshFormatNameList());
    cmd.add_flag("--ascii", args.ascii, "STL or PLY as text rather than binary");
    cmd.add_flag("--bin", args.separateBuffer,
                 "glTF text: write its buffer beside it as FILE.bin instead of embedding it");
    cmd.add_option("--up", args.up,
                   "the axis that is up in the program reading the file, y or z (default: z for STL, 3MF, STEP and "
                   "IGES, y otherwise); the model is turned from its --drawn-up to it");
    cmd.add_option("--drawn-up", args.drawnUp, "the axis that is up in the model as drawn, y (default) or z");
    cmd.add_option("--scale", args.scaleText, "multiply every coordinate by S (> 0), to change units");
    cmd.add_option("--unit", args.unit,
                   "the unit 3MF, STEP and IGES declare: micron, mm (default), cm, inch, foot or m");
}

std::optional<MeshOutput> resolveMeshOutput(const BuildArgs& args, std::ostream& err) {
    MeshOutput o;
    if (!args.format.empty()) {
        const std::optional<MeshFormat> f = meshFormatNamed(args.format);
        if (!f) {
            err << "swept build: --format " << printableText(args.format) << ": swept writes " << meshFormatNameList()
                << "\n";
            return std::nullopt;
        }
        o.format = *f;
    } else if (!writesOneFilePerSurface(args) && args.output != "-") {
        const std::string_view extension = extensionOf(args.output);
        const std::optional<MeshFormat> f = meshFormatOfPath(args.output);
        if (!extension.empty() && !f) {
            err << "swept build: '" << printableText(args.output) << "': swept does not write ."
                << printableText(extension) << " files; give one of " << meshExtensionList()
                << ", or --format NAME; nothing written\n";
            return std::nullopt;
        }
        o.format = f.value_or(MeshFormat::Obj);
    }
    if (args.ascii && o.format != MeshFormat::Stl && o.format != MeshFormat::Ply) {
        err << "swept build: --ascii is for STL and PLY, not " << infoOf(o.format).name << "\n";
        return std::nullopt;
    }
    o.file.ascii = args.ascii;
    if (args.separateBuffer && o.format != MeshFormat::Gltf) {
        err << "swept build: --bin is for glTF text (.gltf), not " << infoOf(o.format).name << "\n";
        return std::nullopt;
    }
    if (args.separateBuffer && args.prefix.empty() && args.output == "-") {
        err << "swept build: --bin writes a file beside the .gltf: give -o FILE.gltf, not -o -\n";
        return std::nullopt;
    }
    o.separateBuffer = args.separateBuffer;
    const auto axis = [&](const std::string& text, const char* option, UpAxis fallback) -> std::optional<UpAxis> {
        if (text.empty()) return fallback;
        if (text == "y" || text == "z") return text == "y" ? UpAxis::Y : UpAxis::Z;
        err << "swept build: " << option << " " << printableText(text) << ": give y or z\n";
        return std::nullopt;
    };
    const std::optional<UpAxis> up = axis(args.up, "--up", defaultUp(o.format));
    const std::optional<UpAxis> drawnUp = axis(args.drawnUp, "--drawn-up", UpAxis::Y);
    if (!up || !drawnUp) return std::nullopt;
    o.up = *up;
    o.drawnUp = *drawnUp;
    if (!args.scaleText.empty()) {
        const std::optional<double> s = readNumber(args.scaleText);
        if (!s || !(*s > 0.0)) {
            err << "swept build: --scale " << printableText(args.scaleText)
                << ": give a number above 0 (1e-30 to 1e30)\n";
            return std::nullopt;
        }
        o.scale = *s;
    }
    if (!args.unit.empty()) {
        const std::optional<LengthUnit> u = lengthUnitNamed(args.unit);
        if (!u) {
            err << "swept build: --unit " << printableText(args.unit) << ": give micron, mm, cm, inch, foot or m\n";
            return std::nullopt;
        }
        if (o.format != MeshFormat::ThreeMf && o.format != MeshFormat::Step && o.format != MeshFormat::Iges) {
            err << "swept build: --unit is for 3MF, STEP and IGES (other formats have no unit; --scale converts)\n";
            return std::nullopt;
        }
        o.file.unit = *u;
    }
    // Bytes that are no text never go to a terminal.
    if (args.prefix.empty() && args.output == "-" && infoOf(o.format).binary && ::isatty(STDOUT_FILENO)) {
        err << "swept build: " << infoOf(o.format).name
            << " is binary and standard output is a terminal; redirect it to a file or a pipe\n";
        return std::nullopt;
    }
    return o;
}

void addMeshWriterMemory(const Loaded& m, const std::vector<std::size_t>& surfaces, MeshFormat format,
                         MemoryEstimate& estimate) {
    if (format == MeshFormat::Obj) {
        addObjWriter(estimate);
        addSurfacesOneAtATime(m, surfaces, estimate);
        return;
    }
    if (infoOf(format).exact) {
        // No mesh: the exact forms, control nets at most 9 times the
        // model's points (a revolution's rational circle), and their text.
        estimate.hold({"the exact forms", std::nullopt,
                       saturatingAdd(saturatingMul(modelBytes(m.model), 16), std::uint64_t(1) << 20)});
        return;
    }
    // Every mesh is held until the file is written; each is built (and
    // checked) while the ones before it are held.
    std::uint64_t meshes = 0;
    for (const std::size_t i : surfaces) {
        const SurfaceMemory memory = surfaceMemory(m.model, i, m.options);
        estimate.hold({labelOf(m.model.objects[i]), i, memory.mesh});
        estimate.peak({labelOf(m.model.objects[i]), i, memory.peak() - memory.mesh});
        meshes = saturatingAdd(meshes, memory.mesh);
    }
    // The writer's own copies: PLY's and glTF's of the meshes that index
    // normals or uvs apart (with attributes per vertex, about a mesh's
    // size); 3MF's lib3mf model and the zipped package, measured at 1.69
    // meshes for the vase of the peak-memory test and counted as 1.75;
    // STL's none. In quarters of the meshes' bytes:
    const std::uint64_t quarters = format == MeshFormat::Stl ? 0 : format == MeshFormat::ThreeMf ? 7 : 4;
    estimate.hold({"the " + std::string(infoOf(format).name) + " writer", std::nullopt,
                   saturatingAdd(saturatingMul(meshes / 4, quarters), std::uint64_t(1) << 20)});
}

std::optional<Written> writeSurfaces(const Loaded& m, const std::vector<std::size_t>& surfaces, const BuildArgs& args,
                                     const MeshOutput& output, const std::string& source, CommandOutputs& files,
                                     std::ostream& out, std::ostream& err) {
    if (infoOf(output.format).exact) return writeExactForms(m, args, output, source, files, out, err);
    MeshFileOptions fileOptions = output.file;
    fileOptions.objFlavor = m.options.convention == Convention::Mit6837 ? ObjFlavor::Mit6837 : ObjFlavor::Swept;
    const bool quiet = args.model.quiet;
    const bool toStdout = args.prefix.empty() && args.output == "-";
    const bool perSurface = writesOneFilePerSurface(args);
    // Reports go to standard error when the file goes to standard output.
    std::ostream& report = toStdout ? err : out;

    Written written;
    // Builds surface `index` (reporting it), turned and scaled for the
    // file; nullopt when it has non-finite numbers: no NaN or infinity is
    // ever written, and such a mesh stops the model's run: none of its
    // files is written.
    auto build = [&](std::size_t index) -> std::optional<Built> {
        Built built = buildAndReport(m, index, report, quiet, false, &err);
        if (built.nonFinite > 0) {
            err << "swept: " << labelOf(m.model.objects[index]) << " has " << built.nonFinite
                << " non-finite numbers; nothing written\n";
            return std::nullopt;
        }
        ++written.surfaces;
        written.vertices += built.mesh.vertexCount();
        written.triangles += built.mesh.triangleCount();
        written.allChecksPassed = written.allChecksPassed && built.ok;
        orientForExport(built.mesh, output.drawnUp, output.up, output.scale);
        return built;
    };
    // Writes `meshes` as output `index` of the files (or to `stream`).
    std::string why;
    auto failed = [&](const std::string& target) {
        if (why.empty()) return false;
        err << "swept: cannot write " << printableText(target) << ": " << why << "; nothing written\n";
        return true;
    };
    // With --bin a .gltf names its buffer, written next by writeBin.
    auto writeFile = [&](std::ostream& stream, Span<const NamedMesh> meshes, const std::string& description,
                         const std::string& binPath) {
        MeshFileOptions o = fileOptions;
        o.description = description;
        const bool ok = binPath.empty() ? writeMeshFile(stream, output.format, meshes, o, why)
                                        : writeGltf(stream, meshes, false, o, why, {uriOfFile(binPath)});
        if (!ok && why.empty()) why = "the stream failed";
    };
    auto writeBin = [&](std::size_t index, Span<const NamedMesh> meshes, const std::string& binPath) {
        const bool ok = files.write(index, [&](std::ostream& file) {
            if (!writeGltfBuffer(file, meshes, why) && why.empty()) why = "the stream failed";
        });
        return !failed(binPath) && ok;
    };

    if (perSurface) {
        // Every name and target checked before the first surface is built.
        const std::optional<std::vector<std::string>> paths = perSurfacePaths(m, surfaces, args, output.format, err);
        if (!paths) return std::nullopt;
        if (args.prefix.empty() && !files.makeFolders(args.output)) return std::nullopt;
        std::vector<std::size_t> outputs, bins;
        for (const std::string& path : *paths) {
            const std::optional<std::size_t> index = files.add(path);
            if (!index) return std::nullopt;
            outputs.push_back(*index);
            if (!output.separateBuffer) continue;
            const std::optional<std::size_t> bin = files.add(binPathOf(path));
            if (!bin) return std::nullopt;
            bins.push_back(*bin);
        }
        for (std::size_t k = 0; k < surfaces.size(); ++k) {
            const SwpObject& s = m.model.objects[surfaces[k]];
            const std::optional<Built> built = build(surfaces[k]);
            if (!built) return std::nullopt;
            // An OBJ of one surface has no object line (the course's files have none).
            const NamedMesh one{output.format == MeshFormat::Obj ? std::string_view() : std::string_view(s.name),
                                &built->mesh, built->closed};
            const std::string binPath = output.separateBuffer ? binPathOf((*paths)[k]) : std::string();
            const Span<const NamedMesh> meshes(&one, 1);
            const bool ok = files.write(outputs[k], [&](std::ostream& file) {
                writeFile(file, meshes, "swept: " + labelOf(s) + " from " + source, binPath);
            });
            if (failed((*paths)[k]) || !ok) return std::nullopt;
            if (output.separateBuffer && !writeBin(bins[k], meshes, binPath)) return std::nullopt;
        }
        return written;
    }

    // One file, or standard output for "-o -" (a write error there is
    // reported by main).
    std::ostream* stream = &out;
    const std::string binPath = output.separateBuffer ? binPathOf(args.output) : std::string();
    std::optional<std::size_t> bin;
    if (!toStdout) {
        const std::optional<std::size_t> index = files.add(args.output);
        if (!index || (output.separateBuffer && !(bin = files.add(binPath))) || !(stream = files.begin(*index)))
            return std::nullopt;
    }
    const std::string description = "swept: surfaces of " + source;
    if (output.format == MeshFormat::Obj) {
        // OBJ streams: a surface is built, written and released before the next.
        ObjWriter writer(*stream, fileOptions.objFlavor);
        writer.comment(description);
        for (std::size_t index : surfaces) {
            const std::optional<Built> built = build(index);
            if (!built) return std::nullopt;
            writer.write(built->mesh, m.model.objects[index].name);
        }
        writer.finish();
    } else {
        // The others count or index the whole file first: every mesh held.
        std::vector<Built> built;
        built.reserve(surfaces.size());
        for (std::size_t index : surfaces) {
            std::optional<Built> b = build(index);
            if (!b) return std::nullopt;
            built.push_back(std::move(*b));
        }
        std::vector<NamedMesh> meshes;
        for (std::size_t k = 0; k < surfaces.size(); ++k)
            meshes.push_back({m.model.objects[surfaces[k]].name, &built[k].mesh, built[k].closed});
        writeFile(*stream, meshes, description, binPath);
        if (failed(toStdout ? std::string("standard output") : args.output)) return std::nullopt;
        if (!toStdout && !files.finish()) return std::nullopt;
        if (bin && !writeBin(*bin, meshes, binPath)) return std::nullopt;
        return written;
    }
    if (!toStdout && !files.finish()) return std::nullopt;
    return written;
}

}  // namespace swept::cli
