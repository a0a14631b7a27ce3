#include "test_support.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <mutex>
#include <set>
#include <sstream>

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <tiny_obj_loader.h>

#include "swept/frame/rotation_minimizing.h"
#include "swept/io/read_file.h"
#include "swept/sampling/uniform_sampling.h"
#include "swept/surface/revolve.h"
#include "swept/surface/sweep.h"

extern char** environ;

namespace glm {
void PrintTo(const dvec3& v, std::ostream* os) {
    *os << std::setprecision(17) << "(" << v.x << ", " << v.y << ", " << v.z << ")";
}
void PrintTo(const dvec2& v, std::ostream* os) { *os << std::setprecision(17) << "(" << v.x << ", " << v.y << ")"; }
}  // namespace glm

namespace swept::test {

std::optional<std::string> referenceDir() {
    const char* env = std::getenv("SWEPT_REFERENCE_DIR");
    const std::string dir = (env && *env) ? env : SWEPT_DEFAULT_REFERENCE_DIR;
    struct stat st {};
    if (::stat((dir + "/README.md").c_str(), &st) != 0) return std::nullopt;
    return dir;
}

std::optional<std::string> dataDir() {
    const char* env = std::getenv("SWEPT_DATA_DIR");
    const std::string dir = (env && *env) ? env : SWEPT_DEFAULT_DATA_DIR;
    struct stat st {};
    if (::stat((dir + "/README.md").c_str(), &st) != 0) return std::nullopt;
    return dir;
}

std::optional<std::string> readFile(const std::string& path) {
    Expected<std::string, ReadError> contents = swept::readFile(path);
    if (!contents) return std::nullopt;
    return std::move(*contents);
}

std::string writeFile(const std::string& dir, const std::string& name, const std::string& text) {
    const std::string path = dir + "/" + name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

bool fileExists(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0;
}

namespace {

// The directories a test program made, removed with everything in them when it exits; only by the
// process that made them, not by a forked child that exits. SWEPT_KEEP_TEST_FILES=1 keeps them.
class TempDirs {
public:
    void add(std::string path) {
        std::lock_guard<std::mutex> lock(mutex_);
        paths_.push_back(std::move(path));
    }
    ~TempDirs() {
        if (::getpid() != owner_) return;
        const char* keep = std::getenv("SWEPT_KEEP_TEST_FILES");
        if (keep && *keep && std::string(keep) != "0") return;
        for (const std::string& path : paths_) {
            std::error_code ignored;
            std::filesystem::remove_all(path, ignored);
        }
    }

private:
    std::mutex mutex_;
    std::vector<std::string> paths_;
    pid_t owner_ = ::getpid();
};

TempDirs& tempDirs() {
    static TempDirs dirs;
    return dirs;
}

}  // namespace

std::string makeTempDir() {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base && *base ? base : "/tmp") + "/swept-test-XXXXXX";
    std::vector<char> buf(pattern.begin(), pattern.end());
    buf.push_back('\0');
    if (!::mkdtemp(buf.data())) return {};
    tempDirs().add(buf.data());
    return buf.data();
}

std::optional<std::string> commandOutput(const std::string& command) {
    FILE* pipe = popen(command.c_str(), "r");
    if (pipe == nullptr) return std::nullopt;
    std::string out;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
    return pclose(pipe) == 0 ? std::optional<std::string>(out) : std::nullopt;
}

std::string nodePackageMissing(const std::string& package, const std::string& version) {
    if (!commandOutput("command -v node > /dev/null 2>&1")) return "node is not installed";
    const std::optional<std::string> manifest =
        readFile(std::string(SWEPT_SOURCE_DIR) + "/tests/interop/node_modules/" + package + "/package.json");
    if (!manifest) return package + " is not in tests/interop/node_modules (npm ci installs it)";
    if (manifest->find("\"version\": \"" + version + "\"") == std::string::npos)
        return package + " in tests/interop/node_modules is not version " + version;
    return "";
}

RunResult runSwept(const std::vector<std::string>& args, const std::string& input) {
    // Standard streams go through temporary files, which avoids pipe deadlocks.
    const std::string dir = makeTempDir();
    const std::string inPath = dir + "/in", outPath = dir + "/out", errPath = dir + "/err";
    { std::ofstream(inPath, std::ios::binary) << input; }
    std::vector<std::string> argv = {SWEPT_CLI_PATH};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> cargv;
    for (auto& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, inPath.c_str(), O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    posix_spawn_file_actions_addopen(&actions, 2, errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    RunResult r;
    pid_t pid = 0;
    if (posix_spawn(&pid, cargv[0], &actions, nullptr, cargv.data(), environ) == 0) {
        int status = 0;
        ::waitpid(pid, &status, 0);
        r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    posix_spawn_file_actions_destroy(&actions);
    r.out = readFile(outPath).value_or("");
    r.err = readFile(errPath).value_or("");
    std::remove(inPath.c_str());
    std::remove(outPath.c_str());
    std::remove(errPath.c_str());
    ::rmdir(dir.c_str());
    return r;
}

std::optional<ObjMesh> readObj(const std::string& path, std::string* error) {
    tinyobj::ObjReaderConfig config;
    config.triangulate = false;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(path, config)) {
        if (error) *error = reader.Error();
        return std::nullopt;
    }
    const tinyobj::attrib_t& a = reader.GetAttrib();
    ObjMesh m;
    for (std::size_t i = 0; i + 2 < a.vertices.size(); i += 3)
        m.positions.push_back({a.vertices[i], a.vertices[i + 1], a.vertices[i + 2]});
    for (std::size_t i = 0; i + 2 < a.normals.size(); i += 3)
        m.normals.push_back({a.normals[i], a.normals[i + 1], a.normals[i + 2]});
    for (std::size_t i = 0; i + 1 < a.texcoords.size(); i += 2) m.uvs.push_back({a.texcoords[i], a.texcoords[i + 1]});
    for (const auto& shape : reader.GetShapes()) {
        m.shapeNames.push_back(shape.name);
        for (unsigned char fv : shape.mesh.num_face_vertices)
            if (fv != 3) {
                if (error) *error = "a face with " + std::to_string(fv) + " corners";
                return std::nullopt;
            }
        for (const auto& idx : shape.mesh.indices)
            m.corners.push_back({idx.vertex_index, idx.normal_index, idx.texcoord_index});
    }
    return m;
}

glm::dvec3 Rng::unitVector() {
    for (;;) {
        const glm::dvec3 v = point(-1.0, 1.0);
        const double l = glm::length(v);
        if (l > 0.1 && l <= 1.0) return v / l;
    }
}

namespace {

bool isValid(const BSpline& c) { return validate(c) == BSplineError::None; }
bool isValid(const Nurbs& c) { return validate(c) == NurbsError{}; }

/// The knots and control points of a random spline of that shape; `weight`
/// draws the weight that follows each control point (nullptr: none).
template <class Curve>
Curve randomSpline(Rng& rng, const RandomSplineShape& shape, const std::function<double()>& weight) {
    for (;;) {
        Curve c;
        c.degree = rng.integer(1, shape.maxDegree);
        const std::size_t p = static_cast<std::size_t>(c.degree);
        const std::size_t count = p + 1 + static_cast<std::size_t>(rng.integer(0, shape.maxExtraPoints));
        for (std::size_t i = 0; i < count; ++i) {
            c.points.push_back(rng.point(-1.0, 1.0));
            if constexpr (std::is_same_v<Curve, Nurbs>) c.weights.push_back(weight());
        }
        const std::size_t knotCount = count + p + 1;
        const bool clamped = rng.integer(0, 1) == 1;
        const std::size_t maxRun = shape.breaks ? p + 1 : p;
        double u = rng.uniform(-3.0, 3.0);
        std::size_t run = 0;
        for (std::size_t i = 0; i < knotCount; ++i) {
            bool repeat = run > 0 && run < maxRun && rng.uniform(0.0, 1.0) < shape.repeat;
            if (clamped && i >= 1 && i <= p) repeat = true;         // p + 1 equal first knots
            if (clamped && i == knotCount - p - 1) repeat = false;  // the last group starts
            if (clamped && i > knotCount - p - 1) repeat = true;    // p + 1 equal last knots
            if (i > 0 && !repeat) u += rng.uniform(0.2, 1.0);
            run = (i > 0 && repeat) ? run + 1 : 1;
            c.knots.push_back(u);
        }
        if (isValid(c)) return c;
    }
}

}  // namespace

BSpline randomBSpline(Rng& rng, const RandomSplineShape& shape) { return randomSpline<BSpline>(rng, shape, {}); }

double randomFiniteBits(Rng& rng) {
    for (;;) {
        const std::uint64_t bits = rng.engine()();
        double v = 0.0;
        std::memcpy(&v, &bits, sizeof v);
        if (std::isfinite(v)) return v;
    }
}

Nurbs quarterCircleNurbs() {
    Nurbs c;
    c.degree = 2;
    c.knots = {0, 0, 0, 1, 1, 1};
    c.points = {{1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    c.weights = {1, 0.7071067811865476, 1};
    return c;
}

NurbsSurface flatSheet() {
    NurbsSurface s;
    s.degreeU = 1;
    s.degreeV = 2;
    s.knotsU = {0, 0, 1, 1};
    s.knotsV = {0, 0, 0, 1, 1, 1};
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 3; ++j) s.points.push_back({double(i), double(j), 0.0});
    return s;
}

Nurbs randomNurbs(Rng& rng, bool rational, const RandomSplineShape& shape) {
    return randomSpline<Nurbs>(
        rng, shape, [&rng, rational] { return rational ? std::exp(rng.uniform(std::log(0.25), std::log(4.0))) : 1.0; });
}

std::string scientific(double x) {
    std::ostringstream out;
    out << std::scientific << std::setprecision(3) << x;
    return out.str();
}

Point3 bernsteinPoint(const BezierPiece& piece, double t) {
    const int n = piece.degree();
    Point3 num{0.0};
    double den = 0.0;
    for (int i = 0; i <= n; ++i) {
        double binom = 1.0;
        for (int j = 1; j <= i; ++j) binom = binom * (n - i + j) / j;
        const double b = binom * std::pow(t, i) * std::pow(1.0 - t, n - i);
        const double w = piece.rational() ? piece.weights[static_cast<std::size_t>(i)] : 1.0;
        num += b * w * piece.cp[static_cast<std::size_t>(i)];
        den += b * w;
    }
    return num / den;
}

double minimumOnGrid(const std::function<double(double)>& f, double t0, double t1, int grid, int iterations) {
    double best = INFINITY;
    int at = 0;
    for (int i = 0; i <= grid; ++i)
        if (const double d = f(t0 + (t1 - t0) * i / grid); d < best) {
            best = d;
            at = i;
        }
    double a = t0 + (t1 - t0) * std::max(0, at - 1) / grid;
    double b = t0 + (t1 - t0) * std::min(grid, at + 1) / grid;
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int it = 0; it < iterations; ++it) {
        const double x1 = b - g * (b - a), x2 = a + g * (b - a);
        const double f1 = f(x1), f2 = f(x2);
        best = std::min({best, f1, f2});
        if (f1 < f2)
            b = x2;
        else
            a = x1;
    }
    return best;
}

Mesh creasedRevolutionMesh() {
    const std::vector<Point3> cp = {{0, -1, 0},   {-0.5, -1, 0},  {-1, -0.9, 0}, {-1, -0.5, 0},
                                    {-0.6, 0, 0}, {-1.2, 0.6, 0}, {-1, 1, 0}};
    const auto curve = piecewiseBezier(cp);
    RevolveParams p;
    p.steps = 12;
    return revolveProfile<float>(sampleUniform(*curve, 6), p).mesh;
}

Mesh torusMesh() {
    const auto path = sampleCircle(Circle{{0, 0}, 2.0}, 24);
    const auto frames = rotationMinimizingFrames(path).frames;
    return sweepAlong<float>(sampleCircle(Circle{{0, 0}, 0.5}, 10), frames, SweepParams{}).mesh;
}

std::vector<std::string> svgCorpus(bool filled) {
    std::vector<std::string> files;
    for (const char* dir : {"/tests/data/svg", "/tests/data/svg/filled"}) {
        if (!filled && std::string(dir).find("filled") != std::string::npos) continue;
        for (const auto& entry : std::filesystem::directory_iterator(std::string(SWEPT_SOURCE_DIR) + dir))
            if (entry.path().extension() == ".svg") files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

long eulerCharacteristic(const Mesh& m) {
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (std::size_t t = 0; t < m.indices.size(); t += 3)
        for (std::size_t k = 0; k < 3; ++k) {
            const std::uint32_t a = m.indices[t + k], b = m.indices[t + (k + 1) % 3];
            edges.insert({std::min(a, b), std::max(a, b)});
        }
    return long(m.positions.size()) - long(edges.size()) + long(m.triangleCount());
}

}  // namespace swept::test
