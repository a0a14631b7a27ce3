#include "surface_output.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <ostream>
#include <system_error>

#include "swept/io/file_names.h"
#include "swept/io/obj.h"
#include "swept/io/printable.h"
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

}  // namespace

Built buildAndReport(const Loaded& m, std::size_t index, std::ostream& out, bool quiet, bool intersections) {
    const SwpObject& s = m.model.objects[index];
    SurfaceMesh<float> surface = buildSurface<float>(m.model, index, m.options);
    const MeshCheck check = checkMesh(surface.mesh);
    MeshVerdict verdict = judge(check, surface.closed);
    // Where the curves make the surface fold, with the numbers: always for
    // check, and with the reasons of a failure otherwise.
    if (intersections || !verdict.ok)
        for (std::string& w : foldingWarnings(m.model, index, m.options)) verdict.warnings.push_back(std::move(w));
    if (intersections && check.nonFinite == 0 && check.badIndices == 0) {
        const MeshIntersections x = findSelfIntersections(surface.mesh);
        if (x.intersects()) {
            const std::string what = "it passes through itself: " + std::to_string(x.pairs) +
                                     (x.pairs == 1 ? " pair" : " pairs") + " of triangles intersect, within (" +
                                     formatNumber(x.where.lo.x) + ", " + formatNumber(x.where.lo.y) + ", " +
                                     formatNumber(x.where.lo.z) + ") to (" + formatNumber(x.where.hi.x) + ", " +
                                     formatNumber(x.where.hi.y) + ", " + formatNumber(x.where.hi.z) + ")";
            if (surface.closed) {
                verdict.ok = false;
                verdict.failures.push_back(what);
            } else {
                verdict.warnings.push_back(what);
            }
        }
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
    return {std::move(surface.mesh), verdict.ok, check.nonFinite};
}

std::vector<std::size_t> namedSurfaces(const SwpModel& model) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < model.objects.size(); ++i)
        if (!isCurve(model.objects[i].kind) && !model.objects[i].anonymous()) out.push_back(i);
    return out;
}

std::optional<std::vector<std::string>> perSurfacePaths(const Loaded& m, const std::vector<std::size_t>& surfaces,
                                                        const BuildArgs& args, std::ostream& err) {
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
        const std::string file = fileNameFor(s.name, before, ".obj");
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

std::optional<Written> writeSurfaces(const Loaded& m, const std::vector<std::size_t>& surfaces, const BuildArgs& args,
                                     const std::string& source, CommandOutputs& files, std::ostream& out,
                                     std::ostream& err) {
    const ObjFlavor flavor = m.options.convention == Convention::Mit6837 ? ObjFlavor::Mit6837 : ObjFlavor::Swept;
    const bool quiet = args.model.quiet;
    const bool toStdout = args.prefix.empty() && args.output == "-";
    const bool perSurface = writesOneFilePerSurface(args);

    Written written;
    auto add = [&](const Built& built) {
        ++written.surfaces;
        written.vertices += built.mesh.vertexCount();
        written.triangles += built.mesh.triangleCount();
        written.allChecksPassed = written.allChecksPassed && built.ok;
    };
    // No NaN or infinity is ever written: such a mesh stops the whole run.
    auto finite = [&](const Built& built, std::size_t index) {
        if (built.nonFinite == 0) return true;
        err << "swept: " << labelOf(m.model.objects[index]) << " has " << built.nonFinite
            << " non-finite numbers; nothing written\n";
        return false;
    };
    if (perSurface) {
        // Every name and target checked before the first surface is built.
        const std::optional<std::vector<std::string>> paths = perSurfacePaths(m, surfaces, args, err);
        if (!paths) return std::nullopt;
        if (args.prefix.empty() && !files.makeFolders(args.output)) return std::nullopt;
        std::vector<std::size_t> outputs;
        for (const std::string& path : *paths) {
            const std::optional<std::size_t> index = files.add(path);
            if (!index) return std::nullopt;
            outputs.push_back(*index);
        }
        for (std::size_t k = 0; k < surfaces.size(); ++k) {
            const SwpObject& s = m.model.objects[surfaces[k]];
            const Built built = buildAndReport(m, surfaces[k], out, quiet);
            if (!finite(built, surfaces[k])) return std::nullopt;
            add(built);
            const bool ok = files.write(outputs[k], [&](std::ostream& file) {
                ObjWriter writer(file, flavor);
                writer.comment("swept: " + labelOf(s) + " from " + source);
                writer.write(built.mesh);
                writer.finish();
            });
            if (!ok) return std::nullopt;
        }
        return written;
    }
    // One OBJ: a file, or standard output for "-o -" (reports then go to
    // standard error, so the OBJ text stays clean; a write error there is
    // reported by main).
    std::ostream* stream = &out;
    if (!toStdout) {
        const std::optional<std::size_t> index = files.add(args.output);
        if (!index || !(stream = files.begin(*index))) return std::nullopt;
    }
    {
        ObjWriter writer(*stream, flavor);
        writer.comment("swept: surfaces of " + source);
        for (std::size_t index : surfaces) {
            const Built built = buildAndReport(m, index, toStdout ? err : out, quiet);
            if (!finite(built, index)) return std::nullopt;
            add(built);
            writer.write(built.mesh, m.model.objects[index].name);
        }
        writer.finish();
    }
    if (!toStdout && !files.finish()) return std::nullopt;
    return written;
}

}  // namespace swept::cli
