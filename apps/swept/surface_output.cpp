#include "surface_output.h"

#include <cstdio>
#include <filesystem>
#include <ostream>
#include <system_error>

#include "swept/io/atomic_file.h"
#include "swept/io/obj.h"
#include "swept/mesh/check.h"

namespace swept::cli {

namespace {

std::string formatNumber(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

/// A surface name made safe as a file name.
std::string fileNameOf(const std::string& name) {
    std::string out = name;
    for (char& c : out)
        if (c == '/' || c == '\\' || c == '\0') c = '_';
    if (out == "..") out = "__";
    return out;
}

bool isDirectory(const std::string& path) {
    std::error_code ec;
    return std::filesystem::is_directory(path, ec);
}

}  // namespace

Built buildAndReport(const Loaded& m, std::size_t index, std::ostream& out, bool quiet) {
    const SwpObject& s = m.model.objects[index];
    SurfaceMesh<float> surface = buildSurface<float>(m.model, index, m.options);
    const MeshCheck check = checkMesh(surface.mesh);
    const MeshVerdict verdict = judge(check, surface.closed);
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

std::optional<Written> writeSurfaces(const Loaded& m, const std::vector<std::size_t>& surfaces, const BuildArgs& args,
                                     const std::string& source, OutputSet& files, std::ostream& out,
                                     std::ostream& err) {
    const ObjFlavor flavor = m.options.convention == Convention::Mit6837 ? ObjFlavor::Mit6837 : ObjFlavor::Swept;
    const bool quiet = args.model.quiet;
    const bool perSurface =
        !args.prefix.empty() || (!args.output.empty() && (args.output.back() == '/' || isDirectory(args.output)));
    if (perSurface && args.prefix.empty() && !makeDirectories(args.output, err)) return std::nullopt;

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
    auto finish = [&](ObjWriter& writer, const std::string& path) {
        if (writer.finish()) return true;
        err << "swept: cannot write '" << path << "'\n";
        return false;
    };
    if (perSurface) {
        for (std::size_t index : surfaces) {
            const SwpObject& s = m.model.objects[index];
            const std::string path = args.prefix.empty() ? joinPath(args.output, fileNameOf(s.name) + ".obj")
                                                         : args.prefix + "_" + fileNameOf(s.name) + ".obj";
            AtomicFile* file = files.open(path, err);
            if (!file) return std::nullopt;
            const Built built = buildAndReport(m, index, out, quiet);
            if (!finite(built, index)) return std::nullopt;
            add(built);
            ObjWriter writer(file->stream(), flavor);
            writer.comment("swept: " + labelOf(s) + " from " + source);
            writer.write(built.mesh);
            if (!finish(writer, path)) return std::nullopt;
        }
        return written;
    }
    // One OBJ: a file, or standard output for "-o -" (reports then go to
    // standard error, so the OBJ text stays clean).
    const bool toStdout = args.output == "-";
    AtomicFile* file = toStdout ? nullptr : files.open(args.output, err);
    if (!toStdout && !file) return std::nullopt;
    ObjWriter writer(toStdout ? out : file->stream(), flavor);
    writer.comment("swept: surfaces of " + source);
    for (std::size_t index : surfaces) {
        const Built built = buildAndReport(m, index, toStdout ? err : out, quiet);
        if (!finite(built, index)) return std::nullopt;
        add(built);
        writer.write(built.mesh, m.model.objects[index].name);
    }
    if (!finish(writer, toStdout ? std::string("standard output") : args.output)) return std::nullopt;
    return written;
}

bool makeDirectories(const std::string& path, std::ostream& err) {
    // One level at a time, to name the level that fails; one that exists
    // (as anything) is passed over, and a file in the way is reported when
    // the output inside it cannot be created.
    std::string partial = !path.empty() && path[0] == '/' ? "/" : "";
    for (const std::filesystem::path& part : std::filesystem::path(path)) {
        const std::string name = part.string();
        if (name.empty() || name == "/") continue;
        partial += name;
        std::error_code ec;
        if (!isDirectory(partial) && !std::filesystem::create_directory(partial, ec) && ec &&
            ec != std::errc::file_exists) {
            err << "swept: cannot create directory '" << partial << "': " << ec.message() << '\n';
            return false;
        }
        partial += '/';
    }
    return true;
}

std::string joinPath(const std::string& dir, const std::string& file) {
    if (dir.empty() || dir == ".") return file;
    return (std::filesystem::path(dir) / file).string();
}

}  // namespace swept::cli
