#include "commands.h"

#include "model_input.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <sstream>
#include <vector>

#include <sys/stat.h>

#include "demo_model.h"
#include "swept/io/atomic_file.h"
#include "swept/io/obj.h"
#include "swept/mesh/check.h"
#include "swept/scene/swp_format.h"
#include "swept/scene/swp_parse.h"
#if SWEPT_HAVE_RENDER
#include "swept/render/headless.h"
#include "swept/view/scene_draw.h"
#endif

namespace swept::cli {

namespace {

std::string formatNumber(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

/// Builds and checks one surface; prints its line; returns the mesh.
struct Built {
    Mesh mesh;
    bool ok = true;
};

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
    return {std::move(surface.mesh), verdict.ok};
}

std::vector<std::size_t> namedSurfaces(const SwpModel& model) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < model.objects.size(); ++i)
        if (!isCurve(model.objects[i].kind) && !model.objects[i].anonymous()) out.push_back(i);
    return out;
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
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool makeDirectories(const std::string& path, std::ostream& err) {
    std::string partial;
    std::stringstream parts(path);
    std::string part;
    if (!path.empty() && path[0] == '/') partial = "/";
    while (std::getline(parts, part, '/')) {
        if (part.empty()) continue;
        partial += part;
        if (!isDirectory(partial) && ::mkdir(partial.c_str(), 0777) != 0 && errno != EEXIST) {
            err << "swept: cannot create directory '" << partial << "': " << std::strerror(errno) << '\n';
            return false;
        }
        partial += '/';
    }
    return true;
}

std::string joinPath(const std::string& dir, const std::string& file) {
    if (dir.empty() || dir == ".") return file;
    return dir.back() == '/' ? dir + file : dir + "/" + file;
}

/// Output files of one run, made visible together at the end.
/// What writing produced, for a summary.
struct Written {
    std::size_t surfaces = 0, vertices = 0, triangles = 0;
    bool allChecksPassed = true;
};

/// Builds the surfaces and stages their OBJ files in `files` (committed by
/// the caller): one file with an object per surface, or a file per surface
/// for `--prefix` and `-o DIR/`. nullopt on an I/O error (already reported).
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
        add(built);
        writer.write(built.mesh, m.model.objects[index].name);
    }
    if (!finish(writer, toStdout ? std::string("standard output") : args.output)) return std::nullopt;
    return written;
}

}  // namespace

std::optional<std::uint64_t> parseByteSize(const std::string& text) {
    if (text.empty()) return std::nullopt;
    std::uint64_t value = 0;
    const char* end = text.data() + text.size();
    const auto r = std::from_chars(text.data(), end, value);
    if (r.ec != std::errc() || r.ptr == text.data()) return std::nullopt;
    std::string unit(r.ptr, end);
    for (char& c : unit) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    int shift = 0;
    if (unit.empty() || unit == "b")
        shift = 0;
    else if (unit == "k" || unit == "kb" || unit == "kib")
        shift = 10;
    else if (unit == "m" || unit == "mb" || unit == "mib")
        shift = 20;
    else if (unit == "g" || unit == "gb" || unit == "gib")
        shift = 30;
    else if (unit == "t" || unit == "tb" || unit == "tib")
        shift = 40;
    else
        return std::nullopt;
    if (shift > 0 && value > (~std::uint64_t(0) >> shift)) return std::nullopt;
    return value << shift;
}

int runBuild(const BuildArgs& args, std::ostream& out, std::ostream& err) {
    if (args.output.empty() && args.prefix.empty()) {
        err << "swept build: say where to write: -o FILE.obj, -o DIR/ or --prefix PREFIX\n";
        return kBadUsage;
    }
    if (!args.output.empty() && !args.prefix.empty()) {
        err << "swept build: give either -o or --prefix, not both\n";
        return kBadUsage;
    }
    const std::optional<Loaded> m = load(args.model, err);
    if (!m) return kBadInput;
    const std::vector<std::size_t> surfaces = namedSurfaces(m->model);
    if (surfaces.empty()) {
        err << m->name << ": the model has no named surface to write (surfaces named '.' are never written); "
            << "nothing written\n";
        return kBadInput;
    }
    OutputSet files;
    const std::string source = args.model.model == "-" ? "standard input" : args.model.model;
    if (!writeSurfaces(*m, surfaces, args, source, files, out, err)) return kBadInput;
    return files.commitAll(out, err, args.model.quiet) ? kOk : kBadInput;
}

int runSample(const SampleArgs& args, std::ostream& out, std::ostream& err) {
    const std::optional<Loaded> m = load(args.model, err);
    if (!m) return kBadInput;
    const std::optional<std::size_t> index = findCurve(*m, args.curve, "sample", err);
    if (!index) return kBadUsage;
    const SampledCurve curve = sampleCurve(m->model, *index, m->options);
    if (curve.frameFallbacks > 0)
        err << m->name << ": note: " << curve.frameFallbacks << " samples of " << labelOf(m->model.objects[*index])
            << " needed a frame fallback (" << nameOf(curve.mode) << " frames are undefined there)\n";

    std::string csv = "i,x,y,z,tx,ty,tz,nx,ny,nz,bx,by,bz\n";
    char buf[32];
    auto number = [&](double v) {
        const auto r = std::to_chars(buf, buf + sizeof buf, v);
        csv += ',';
        csv.append(buf, r.ptr);
    };
    for (std::size_t i = 0; i < curve.frames.size(); ++i) {
        const Frame& f = curve.frames[i];
        csv += std::to_string(i);
        for (const Vec3* v : {&f.origin, &f.tangent, &f.normal, &f.binormal})
            for (int k = 0; k < 3; ++k) number((*v)[k]);
        csv += '\n';
    }
    return writeText(csv, args.output, args.model.quiet, out, err);
}

int runCheck(const ModelArgs& args, std::ostream& out, std::ostream& err) {
    const std::optional<Loaded> m = load(args, err);
    if (!m) return kBadInput;
    bool ok = true;
    std::size_t surfaces = 0;
    for (std::size_t i = 0; i < m->model.objects.size(); ++i) {
        if (isCurve(m->model.objects[i].kind)) continue;
        ++surfaces;
        ok = buildAndReport(*m, i, out, args.quiet).ok && ok;
    }
    if (surfaces == 0) out << m->name << ": no surfaces to check\n";
    return ok ? kOk : kBadInput;
}

namespace {

#if SWEPT_HAVE_RENDER
/// A headless picture of a loaded model, framed on its box; nullopt with a
/// message on `err` when there is no GL context or the renderer fails.
std::optional<Image> renderPicture(const Loaded& m, const ShowLayers& show, double azimuthDeg, double elevationDeg,
                                   int width, int height, std::ostream& err, bool quiet) {
    DrawOptions options;
    options.show = show;
    const SceneDraw scene = buildSceneDraw(m.model, m.options, options);
    for (const SurfaceReport& r : scene.surfaces) {
        const std::string label = labelOf(m.model.objects[r.object]);
        if (!r.error.empty()) {
            err << m.name << ": " << label << ": not drawn: " << r.error << '\n';
        } else if (!r.verdict.ok && !quiet) {
            err << m.name << ": " << label << ": warning: mesh check failed:";
            for (std::size_t k = 0; k < r.verdict.failures.size(); ++k)
                err << (k ? ", " : " ") << r.verdict.failures[k];
            err << '\n';
        }
    }
    std::string error;
    const std::unique_ptr<HeadlessContext> context = HeadlessContext::create(error);
    if (!context) {
        err << "swept: " << error << '\n';
        return std::nullopt;
    }
    try {
        Renderer renderer;
        const OrbitCamera camera =
            frameBox(scene.list.bounds, azimuthDeg, elevationDeg, double(width) / double(height));
        return renderImage(renderer, scene.list, camera, width, height);
    } catch (const RenderError& e) {
        err << "swept: rendering failed: " << e.what() << '\n';
        return std::nullopt;
    }
}
#endif

}  // namespace

std::optional<std::pair<int, int>> parseImageSize(const std::string& text) {
    const std::size_t x = text.find('x');
    if (x == std::string::npos || x == 0 || x + 1 >= text.size()) return std::nullopt;
    int w = 0, h = 0;
    const char* end = text.data() + text.size();
    const auto rw = std::from_chars(text.data(), text.data() + x, w);
    const auto rh = std::from_chars(text.data() + x + 1, end, h);
    if (rw.ec != std::errc() || rw.ptr != text.data() + x || rh.ec != std::errc() || rh.ptr != end) return std::nullopt;
    if (w < 1 || h < 1 || w > 16384 || h > 16384) return std::nullopt;
    return std::pair<int, int>{w, h};
}

std::optional<std::pair<double, double>> parseViewAngles(const std::string& text) {
    const std::size_t comma = text.find(',');
    if (comma == std::string::npos) return std::nullopt;
    auto number = [](const std::string& s) -> std::optional<double> {
        if (s.empty()) return std::nullopt;
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
        return v;
    };
    const std::optional<double> az = number(text.substr(0, comma));
    const std::optional<double> el = number(text.substr(comma + 1));
    if (!az || !el || *el < -89.9 || *el > 89.9) return std::nullopt;
    return std::pair<double, double>{*az, *el};
}

int runRender(const RenderArgs& args, std::ostream& out, std::ostream& err) {
    const std::optional<std::pair<int, int>> size = parseImageSize(args.size);
    if (!size) {
        err << "swept render: --size: expected WIDTHxHEIGHT with sides 1..16384, such as 1280x960, found '" << args.size
            << "'\n";
        return kBadUsage;
    }
    std::pair<double, double> angles{kDefaultAzimuthDeg, kDefaultElevationDeg};
    if (!args.view.empty()) {
        const std::optional<std::pair<double, double>> v = parseViewAngles(args.view);
        if (!v) {
            err << "swept render: --view: expected AZIMUTH,ELEVATION in degrees with the elevation in "
                   "[-89.9, 89.9], such as 30,20, found '"
                << args.view << "'\n";
            return kBadUsage;
        }
        angles = *v;
    }
    if (args.output.empty()) {
        err << "swept render: -o OUT.png is required\n";
        return kBadUsage;
    }
#if SWEPT_HAVE_RENDER
    ShowLayers show;
    if (!args.show.empty()) {
        std::string why;
        const std::optional<ShowLayers> parsed = parseShowLayers(args.show, why);
        if (!parsed) {
            err << "swept render: --show: " << why << '\n';
            return kBadUsage;
        }
        show = *parsed;
    }
    const std::optional<Loaded> m = load(args.model, err);
    if (!m) return kBadInput;
    const std::optional<Image> image =
        renderPicture(*m, show, angles.first, angles.second, size->first, size->second, err, args.model.quiet);
    if (!image) {
        err << "swept render: nothing written\n";
        return kBadInput;
    }
    std::string error;
    if (!writePng(args.output, *image, error)) {
        err << "swept render: " << error << "; nothing written\n";
        return kBadInput;
    }
    if (!args.model.quiet) out << "wrote " << args.output << " (" << size->first << "x" << size->second << ")\n";
    return kOk;
#else
    (void)out;
    err << "swept render: this swept was built without the renderer (libepoxy and EGL were not found)\n";
    return kBadInput;
#endif
}

namespace {

/// Stages the demo's picture in `files`; a missing GL context only warns.
bool stageDemoPicture(const Loaded& m, const DemoArgs& args, OutputSet& files, std::ostream& err) {
#if SWEPT_HAVE_RENDER
    std::ostringstream why;
    const std::optional<Image> image =
        renderPicture(m, ShowLayers{}, kDefaultAzimuthDeg, kDefaultElevationDeg, 1280, 960, why, true);
    if (!image) {
        err << "swept demo: warning: no swept-demo.png: " << why.str();
        return true;
    }
    const std::vector<std::uint8_t> png = encodePng(*image);
    AtomicFile* file = files.open(joinPath(args.directory, "swept-demo.png"), err);
    if (!file) return false;
    file->stream().write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
    return true;
#else
    (void)m;
    (void)args;
    (void)files;
    (void)err;
    return true;
#endif
}

}  // namespace

int runDemo(const DemoArgs& args, std::ostream& out, std::ostream& err) {
    if (!makeDirectories(args.directory, err)) return kBadInput;
    BuildArgs build;
    build.model.model = "swept-demo.swp";
    build.model.quiet = args.quiet;
    build.output = joinPath(args.directory, "swept-demo.obj");
    const std::optional<Loaded> m = loadText(kDemoModel, build.model.model, build.model, err);
    if (!m) return kBadInput;  // a broken built-in model is caught by the tests
    OutputSet files;
    AtomicFile* source = files.open(joinPath(args.directory, "swept-demo.swp"), err);
    if (!source) return kBadInput;
    source->stream() << kDemoModel;
    const std::optional<Written> written =
        writeSurfaces(*m, namedSurfaces(m->model), build, "the built-in demo model (swept-demo.swp beside this file)",
                      files, out, err);
    if (!written) return kBadInput;
    if (args.picture && !stageDemoPicture(*m, args, files, err)) return kBadInput;
    if (!files.commitAll(out, err, args.quiet)) return kBadInput;
    if (!args.quiet)
        out << "swept demo: " << written->surfaces << " surfaces, " << written->vertices << " vertices, "
            << written->triangles << " triangles"
            << (written->allChecksPassed ? ", all checks passed" : ", SOME CHECKS FAILED") << '\n';
    return written->allChecksPassed ? kOk : kBadInput;
}

}  // namespace swept::cli
