// swept-memory: what a mesh costs in memory, per surface kind, and what a
// `swept build` of the W3 model holds at its peak against the mesh it
// builds, at four sizes.
//
//   M1  bytes a triangle of each surface kind: the mesh's own arrays
//       (Mesh::byteSize: positions, normals, uvs and their index arrays),
//       built through the library from a small SWP model of that kind
//   M2  the peak resident memory of the swept program building the W3 model
//       (../shared/bench/WORKLOADS.md: the wineglass profile revolved) at
//       NP = NA = 500, 1000, 1414 and 2000 (0.5 M to 8 M triangles) to
//       binary STL, and at 2000 to OBJ, against the mesh that it holds: the
//       peak less the program's own (a build of a one-triangle model) and
//       the writer's buffers, over the mesh. The goal of the speed issue is
//       1.3 at most. The cost a triangle at the four sizes shows that it
//       grows linearly.
//
// The peak is the child's ru_maxrss from wait4, so nothing of this program
// is in it. stdout: RESULT and CHECK lines,
//   RESULT M1 <kind> bytes/triangle <bytes a triangle> - - <triangles> <note>
//   RESULT M2 swept-build-<format>-<NA> MiB <peak MiB> <wall s> - <triangles> <note>
//   CHECK  M2 swept-build linear <cost a triangle at each size, bytes>
// and human notes on stderr. Exit status 2 when a model fails to build.
//
// Environment:
//   SWEPT_BENCH_DATA  folder of w3_profile.txt (default ../shared/bench/data)
//   SWEPT_DATA_DIR    folder of teapot.bpt (default ../shared/data)

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "bench_support.h"
#include "swept/io/model_files.h"
#include "swept/io/obj.h"
#include "swept/scene/build.h"
#include "swept/scene/swp_parse.h"

extern char** environ;

namespace swept::bench {
namespace {

[[noreturn]] void fail(const std::string& what) {
    std::fprintf(stderr, "swept-memory: %s\n", what.c_str());
    std::exit(2);
}

std::string dataFolder(const char* variable, const char* fallback) {
    const char* dir = std::getenv(variable);
    return dir && *dir ? dir : fallback;
}

/// The W3 model at NP = NA = n: the clamped cubic B-spline of the 11
/// profile points (8 pieces, so n / 8 steps a piece and 8 (n / 8) + 1 = n + 1
/// samples for n a multiple of 8; the nearest otherwise), revolved in n steps.
std::string w3Model(int n) {
    std::string error;
    const std::optional<std::vector<double>> profile =
        readTable(dataFolder("SWEPT_BENCH_DATA", SWEPT_BENCH_DEFAULT_DATA) + "/w3_profile.txt", 2, error);
    if (!profile) fail(error);
    std::ostringstream text;
    text.precision(17);
    text << "bspline2 profile " << std::max(1, (n + 4) / 8) << " 3 " << profile->size() / 2;
    for (std::size_t k = 0; k + 1 < profile->size(); k += 2)
        text << " [" << (*profile)[k] << ' ' << (*profile)[k + 1] << ']';
    text << "\nsrev glass " << n << " profile\n";
    return text.str();
}

struct Built {
    std::size_t triangles = 0, vertices = 0, bytes = 0;
    const char* normals = "per-vertex";  ///< or "indexed", or "per-vertex+caps" (only the caps index theirs)
    bool uvs = false, ok = false;
};

/// The last surface of `text`, built as `swept build` builds it.
Built buildLast(const std::string& text, const std::string& folder) {
    ParseResult parsed = parseSwp(text, folder + "/model.swp");
    if (!parsed.model) fail("a model does not parse: " + (parsed.errors.empty() ? "" : parsed.errors.front().message));
    const std::vector<Diagnostic> files = loadModelFiles(*parsed.model, folder + "/model.swp");
    if (!files.empty()) fail("a model's files do not load: " + files.front().message);
    BuildOptions options;
    const SurfaceMesh<float> s = buildSurface<float>(*parsed.model, parsed.model->objects.size() - 1, options);
    Built b;
    b.triangles = s.mesh.triangleCount();
    b.vertices = s.mesh.positions.size();
    b.bytes = s.mesh.byteSize();
    if (!s.mesh.normalIndices.empty()) b.normals = s.mesh.normalIndexStart() == 0 ? "indexed" : "per-vertex+caps";
    b.uvs = !s.mesh.uvs.empty();
    b.ok = b.triangles > 0;
    return b;
}

struct Child {
    int status = -1;
    double seconds = 0.0;
    double peakMiB = 0.0;
};

/// Runs the swept program with `args`, its output streams to /dev/null.
Child runSwept(const std::vector<std::string>& args) {
    std::vector<std::string> argv = {SWEPT_CLI_PATH};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> cargv;
    for (std::string& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    Child c;
    pid_t pid = 0;
    const auto start = Clock::now();
    if (posix_spawn(&pid, cargv[0], &actions, nullptr, cargv.data(), environ) == 0) {
        int status = 0;
        struct rusage usage {};
        if (::wait4(pid, &status, 0, &usage) == pid) {
            c.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
            c.peakMiB = static_cast<double>(usage.ru_maxrss) / 1024.0;  // kilobytes on Linux
        }
    }
    c.seconds = secondsSince(start);
    posix_spawn_file_actions_destroy(&actions);
    return c;
}

std::string writeText(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

void runM1(const std::string& folder) {
    const std::string teapot = dataFolder("SWEPT_DATA_DIR", SWEPT_BENCH_DEFAULT_DATA_DIR) + "/teapot.bpt";
    std::ifstream teapotFile(teapot, std::ios::binary);
    std::ostringstream teapotText;
    teapotText << teapotFile.rdbuf();
    if (!teapotFile) fail("cannot read " + teapot + " (set SWEPT_DATA_DIR)");
    writeText(folder + "/teapot.bpt", teapotText.str());
    const char* vaseProfile =
        "bez2 profile 200 10 [0 -1] [0.8 -1] [1 -0.5] [0.4 0] [0.3 0.3] [0.6 0.8] [0.7 1] [0.6 1] [0.5 0.9] "
        "[0.4 0.9]\n";
    struct Kind {
        const char* name;
        std::string text;
    };
    const std::vector<Kind> kinds = {
        {"srev", w3Model(1000)},
        {"srev-creased", std::string(vaseProfile) + "srev vase 1000 profile\n"},
        {"srev-angle-capped", "circ ring 1000 0.3 center=1,0\nsrev part 750 ring angle=270\n"},
        {"srev-screw-capped", "circ ring 500 0.3 center=1,0\nsrev spring 500 ring turns=4 pitch=0.8\n"},
        {"gcyl-closed-path", "circ ring 500 0.2\ncirc path 1000 2\ngcyl tube ring path\n"},
        {"gcyl-capped",
         "circ ring 500 0.2\nbsp3 path 250 5 [0 0 0] [1 0 0] [1 1 0] [1 1 1] [2 1 1]\ngcyl g ring path\n"},
        {"extrude", "circ rim 8 2\ncirc bore 8 1\nextrude washer 100000 0.5 2 rim bore\n"},
        {"patch", "patch saddle 700 2 2 9 [0 0 0] [1 0 1] [2 0 0] [0 1 1] [1 1 0] [2 1 1] [0 2 0] [1 2 1] [2 2 0]\n"},
        {"nsurf",
         "nsurf hill 700 3 3 4 4 [0 0 0] [0 1 0] [0 2 0] [0 3 0] [1 0 0] [1 1 2] [1 2 2] [1 3 0] [2 0 0] "
         "[2 1 2] [2 2 2] [2 3 0] [3 0 0] [3 1 0] [3 2 0] [3 3 0]\n"},
        {"bpt-teapot", "bpt teapot 64 teapot.bpt\n"},
        {"loft",
         "circ base 1000 1\nbezier3 waist 250 1 5 [0.6 0 1] [0 0.6 1] [-0.6 0 1] [0 -0.6 1] [0.6 0 1]\n"
         "bezier3 lip 250 1 5 [0.9 0 2] [0 0.9 2] [-0.9 0 2] [0 -0.9 2] [0.9 0 2]\nloft vase 500 2 3 base "
         "waist lip\n"},
    };
    for (const Kind& k : kinds) {
        const Built b = buildLast(k.text, folder);
        if (!b.ok) fail(std::string("the ") + k.name + " model has no triangles");
        const double perTriangle = double(b.bytes) / double(b.triangles);
        std::printf(
            "RESULT M1 %s bytes/triangle %.2f - - %zu vertices=%zu bytes=%zu per_vertex=%.2f normals=%s uvs=%s\n",
            k.name, perTriangle, b.triangles, b.vertices, b.bytes, double(b.bytes) / double(b.vertices), b.normals,
            b.uvs ? "yes" : "no");
        std::fprintf(stderr, "M1 %-18s %9zu triangles %8.2f bytes a triangle\n", k.name, b.triangles, perTriangle);
    }
}

void runM2(const std::string& folder) {
    // The program's own: a build of the smallest model, to STL.
    const std::string tiny = writeText(folder + "/tiny.swp", "circ p 3 0.5\ncirc q 3 2\ngcyl t p q\n");
    const Child base = runSwept({"build", tiny, "-o", folder + "/tiny.stl"});
    if (base.status != 0) fail("swept build of a one-triangle model failed");
    std::fprintf(stderr, "M2 the program's own peak: %.1f MiB\n", base.peakMiB);
    // The writers' buffers (io/stl.cpp's BlockWriter: four blocks of 1 MiB; OBJ: objWriterBufferBytes).
    const double stlBuffers = 4.0, objBuffers = static_cast<double>(objWriterBufferBytes()) / 1048576.0;
    std::vector<double> perTriangle;
    struct Run {
        int n;
        const char* format;
        Child child;
    };
    std::vector<Run> runs = {
        {500, "stl", {}}, {1000, "stl", {}}, {1414, "stl", {}}, {2000, "stl", {}}, {2000, "obj", {}}};
    // The children first, while this program holds no mesh: a child starts
    // with its parent's resident size in its peak (posix_spawn shares the
    // parent's memory until the exec).
    for (Run& r : runs) {
        const std::string model = writeText(folder + "/w3.swp", w3Model(r.n));
        const std::string output = folder + "/w3." + r.format;
        r.child = runSwept({"build", model, "-o", output});
        std::remove(output.c_str());
        if (r.child.status != 0) fail("swept build of the W3 model failed");
    }
    for (const Run& r : runs) {
        const Child& c = r.child;
        const Built mesh = buildLast(w3Model(r.n), folder);
        const double meshMiB = double(mesh.bytes) / 1048576.0;
        const double buffers = std::string(r.format) == "obj" ? objBuffers : stlBuffers;
        const double held = c.peakMiB - base.peakMiB - buffers;
        const double ratio = held / meshMiB;
        if (std::string(r.format) == "stl")
            perTriangle.push_back((c.peakMiB - base.peakMiB) * 1048576.0 / double(mesh.triangles));
        std::printf(
            "RESULT M2 swept-build-%s-%d MiB %.1f %.3f - %zu mesh_MiB=%.1f program_MiB=%.1f buffers_MiB=%.1f "
            "held_over_mesh=%.3f goal=1.3 %s\n",
            r.format, r.n, c.peakMiB, c.seconds, mesh.triangles, meshMiB, base.peakMiB, buffers, ratio,
            ratio <= 1.3 ? "met" : "NOT-MET");
        std::fprintf(stderr, "M2 %s NA=NP=%d: %zu triangles, peak %.1f MiB, mesh %.1f MiB: %.3f of the mesh held\n",
                     r.format, r.n, mesh.triangles, c.peakMiB, meshMiB, ratio);
    }
    std::printf("CHECK M2 swept-build linear");
    for (const double b : perTriangle) std::printf(" %.2f", b);
    std::printf("\n");
    const auto [least, most] = std::minmax_element(perTriangle.begin(), perTriangle.end());
    std::fprintf(stderr,
                 "M2 bytes a triangle beyond the program's own, at the four sizes: %.2f to %.2f (%.1f %% apart)\n",
                 *least, *most, 100.0 * (*most / *least - 1.0));
}

}  // namespace
}  // namespace swept::bench

int main() {
    using namespace swept::bench;
    char pattern[] = "/tmp/swept-memory-XXXXXX";
    const char* folder = ::mkdtemp(pattern);
    if (!folder) fail("cannot make a temporary folder");
    runM2(folder);  // first: its children's peaks start from this program's size
    runM1(folder);
    for (const char* name : {"teapot.bpt", "tiny.swp", "tiny.stl", "w3.swp", "model.swp"})
        std::remove((std::string(folder) + "/" + name).c_str());
    ::rmdir(folder);
    return 0;
}
