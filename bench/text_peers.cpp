// swept-text-peers: a page of type to a solid. 10,000 glyphs of DejaVu Sans
// (its own charset, 100 lines of 100) go from text to a capped, extruded and
// checked triangle mesh, through swept and, in the same run, through
// OpenSCAD's linear_extrude(text()) (the Debian package, run as a program),
// printed as the peer harness's RESULT and CHECK lines.
//
// The text. The characters are the ones DejaVu Sans maps in its cmap that
// HarfBuzz classes as letters, numbers, punctuation or symbols (no blanks,
// controls, private use or combining marks), in scripts shaped one glyph per
// character left to right (Common, Latin, Greek, Cyrillic, Armenian,
// Georgian, Braille), whose glyph has an outline: in codepoint order, taken
// again from the start until there are 10,000. Lines hold 100 of them with
// no blank between; every one of the 10,000 characters is a glyph with ink.
//
// Sizes. OpenSCAD 2021.01's text(size = S) sets FreeType's character size
// to 1e5 26.6 points at 100 dpi and divides the outline by 1e5, so its em is
// S·100/72 (FreetypeRenderer.cc; an "H" of DejaVu Sans at S = 10 is
// 1493/2048·13.889 = 10.125 high, as measured). Its advances are divided by
// 1.024e5 instead, 2.4 % short of the em's: spacing = 1.024 puts them back.
// swept's em is that S·100/72, so both draw the same glyphs at the same
// places (OpenSCAD's advances come from hinted metrics at 2170 ppem, which
// may move a glyph by a few thousandths of a millimetre).
//
// Tolerance. swept flattens every contour within T = 1e-3 em (Hausdorff
// distance, guaranteed: sampling/flatten.h). OpenSCAD cuts every curved
// piece of a glyph into k equal parameter steps, k = floor(f/8) + 1 with f
// its fragment count ($fn when set; text.cc). On a quadratic arc the chord
// of a step is farthest from the arc at the step's middle parameter (the
// gap C(t) - L(t) = (t - t0)(t1 - t)(P0 - 2P1 + P2) has one direction), so
// its error is max over pieces and steps of that distance, computed here
// from the same quadratics. $fn is set to 8(k - 1) for the largest k whose
// error is still at least T: OpenSCAD's tolerance is then as tight as it
// can be without being tighter than swept's.
//
// What is timed (one thread, wall clock, median of 3 in this process):
//   swept   outlineText (HarfBuzz + FreeType) -> every contour flattened
//           within T (flattenParams + sampleChainAt, as an extrude object's
//           tolerance= does) -> the contours gathered into clusters whose
//           bounding boxes overlap (clusters cannot change each other's
//           winding numbers, so each is extruded on its own) ->
//           extrudeContours<float> per cluster, appended into one page mesh
//           -> checkMesh of the page mesh.
//   openscad  `openscad --export-format binstl -o page.stl page.scad` as a
//           child process, from spawn to exit (start-up, parsing, the 2D
//           union of the 100 lines, the extrusion, writing the STL). An
//           empty model is timed the same way, for the start-up alone.
// Reading OpenSCAD's STL back (triangles, volume) and every check are
// outside the timed regions.
//
// Environment:
//   SWEPT_BENCH_OPENSCAD=path   the openscad program (default: openscad on PATH;
//                               "none": swept's rows only, as without openscad)
//   SWEPT_BENCH_OPENSCAD_FN=f   OpenSCAD's $fn instead of the matched one
//   SWEPT_BENCH_KEEP_FILES=1    keep the .scad and .stl in /dev/shm/swept-text-peers
//   PEERS_QUICK=1               1,000 glyphs (10 lines); RESULTs are tagged QUICK
//   SWEPT_BENCH_LIST_FAILING=1  only list the characters whose glyph, extruded
//                               alone, is not a clean closed solid, and why
// The exit status is 1 when a check fails, 2 when the font cannot be read.

#include <ft2build.h>
#include FT_FREETYPE_H
#include <fcntl.h>
#include <hb.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <numeric>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "bench_support.h"
#include "swept/io/font.h"
#include "swept/math/parallel.h"
#include "swept/mesh/check.h"
#include "swept/sampling/chain_sampling.h"
#include "swept/surface/extrude.h"

extern char** environ;

namespace {

using namespace swept;
using bench::Clock;
using bench::secondsSince;
using bench::Timing;

constexpr double kOpenScadSize = 10.0;                // text(size = 10), mm
constexpr double kEm = kOpenScadSize * 100.0 / 72.0;  // its em (see the top)
constexpr double kTolerance = 1e-3 * kEm;             // swept's T
constexpr double kDepth = 2.0;                        // linear_extrude(height = 2)
constexpr double kLineSpacing = 1.2;                  // baseline to baseline, in em
constexpr std::size_t kPerLine = 100;
const char* const kWorkload = "TEXT";

bool gChecksFailed = false;
bool gQuick = false;

[[noreturn]] void fail(const std::string& message) {
    std::fprintf(stderr, "swept-text-peers: %s\n", message.c_str());
    std::exit(2);
}

template <class... Args>
void note(const char* format, Args... args) {
    std::fprintf(stderr, format, args...);
}

/// RESULT <W> <peer> <unit> <rate at median> <median s> <t1,t2,t3> <work> <note>
void printResult(const std::string& w, const std::string& peer, double work, const Timing& t, const std::string& how) {
    const double median = t.median();
    const std::string column = gQuick ? "QUICK " + how : how;
    std::printf("RESULT\t%s\t%s\tglyphs/s\t%.6f\t%.9f\t%.9f,%.9f,%.9f\t%.15g\t%s\n", w.c_str(), peer.c_str(),
                work / median, median, t.seconds[0], t.seconds[1], t.seconds[2], work, column.c_str());
    std::fflush(stdout);
}

/// CHECK <W> <peer> <key> <values...>
void printCheck(const std::string& peer, const std::string& key, const std::vector<double>& values) {
    std::printf("CHECK\t%s\t%s\t%s", kWorkload, peer.c_str(), key.c_str());
    for (double v : values) std::printf("\t%.17g", v);
    std::printf("\n");
    std::fflush(stdout);
}

void expect(bool ok, const char* what) {
    if (!ok) {
        note("CHECK FAILED: %s\n", what);
        gChecksFailed = true;
    }
}

// ---------------------------------------------------------------------------
// The text

void appendUtf8(std::string& out, std::uint32_t c) {
    if (c < 0x80) {
        out += static_cast<char>(c);
    } else if (c < 0x800) {
        out += static_cast<char>(0xC0 | (c >> 6));
        out += static_cast<char>(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
        out += static_cast<char>(0xE0 | (c >> 12));
        out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (c & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (c >> 18));
        out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (c & 0x3F));
    }
}

/// The characters of the font's cmap that make the page (see the top), in
/// codepoint order.
std::vector<std::uint32_t> pageCharset(const std::string& fontFile) {
    FT_Library library = nullptr;
    FT_Face face = nullptr;
    if (FT_Init_FreeType(&library) != 0 || FT_New_Face(library, fontFile.c_str(), 0, &face) != 0)
        fail("FreeType cannot open " + fontFile);
    hb_unicode_funcs_t* unicode = hb_unicode_funcs_get_default();
    const auto printable = [&](std::uint32_t c) {
        switch (hb_unicode_general_category(unicode, c)) {
            case HB_UNICODE_GENERAL_CATEGORY_CONTROL:
            case HB_UNICODE_GENERAL_CATEGORY_FORMAT:
            case HB_UNICODE_GENERAL_CATEGORY_UNASSIGNED:
            case HB_UNICODE_GENERAL_CATEGORY_PRIVATE_USE:
            case HB_UNICODE_GENERAL_CATEGORY_SURROGATE:
            case HB_UNICODE_GENERAL_CATEGORY_SPACING_MARK:
            case HB_UNICODE_GENERAL_CATEGORY_ENCLOSING_MARK:
            case HB_UNICODE_GENERAL_CATEGORY_NON_SPACING_MARK:
            case HB_UNICODE_GENERAL_CATEGORY_LINE_SEPARATOR:
            case HB_UNICODE_GENERAL_CATEGORY_PARAGRAPH_SEPARATOR:
            case HB_UNICODE_GENERAL_CATEGORY_SPACE_SEPARATOR:
                return false;
            default:
                break;
        }
        switch (hb_unicode_script(unicode, c)) {
            case HB_SCRIPT_COMMON:
            case HB_SCRIPT_LATIN:
            case HB_SCRIPT_GREEK:
            case HB_SCRIPT_CYRILLIC:
            case HB_SCRIPT_ARMENIAN:
            case HB_SCRIPT_GEORGIAN:
            case HB_SCRIPT_BRAILLE:
                return true;
            default:
                return false;
        }
    };
    std::vector<std::uint32_t> chars;
    FT_UInt glyph = 0;
    for (FT_ULong c = FT_Get_First_Char(face, &glyph); glyph != 0; c = FT_Get_Next_Char(face, c, &glyph)) {
        const auto code = static_cast<std::uint32_t>(c);
        if (!printable(code)) continue;
        if (FT_Load_Glyph(face, glyph, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) != 0) continue;
        if (face->glyph->format != FT_GLYPH_FORMAT_OUTLINE || face->glyph->outline.n_contours <= 0) continue;
        chars.push_back(code);
    }
    FT_Done_Face(face);
    FT_Done_FreeType(library);
    return chars;
}

/// lines.size() lines of kPerLine characters, the charset again and again.
std::vector<std::string> pageLines(const std::vector<std::uint32_t>& charset, std::size_t lineCount) {
    std::vector<std::string> lines(lineCount);
    std::size_t next = 0;
    for (std::string& line : lines)
        for (std::size_t k = 0; k < kPerLine; ++k, next = (next + 1) % charset.size()) appendUtf8(line, charset[next]);
    return lines;
}

// ---------------------------------------------------------------------------
// swept's pipeline

struct Box {
    double x0, y0, x1, y1;
    [[nodiscard]] bool overlaps(const Box& o) const { return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1; }
};

Box boxOf(const std::vector<CurveSample>& contour) {
    Box b{contour[0].position.x, contour[0].position.y, contour[0].position.x, contour[0].position.y};
    for (const CurveSample& s : contour) {
        b.x0 = std::min(b.x0, s.position.x), b.x1 = std::max(b.x1, s.position.x);
        b.y0 = std::min(b.y0, s.position.y), b.y1 = std::max(b.y1, s.position.y);
    }
    return b;
}

/// Whether two edges of the contours (of different contours, or of one
/// that are not neighbours) cross or touch: by orientation tests on every
/// pair of edges whose boxes overlap, apart from the library's code.
bool contoursMeet(Span<const std::vector<CurveSample>> contours) {
    struct Segment {
        Point2 a, b;
        std::size_t contour, index, count;
    };
    std::vector<Segment> segments;
    for (std::size_t k = 0; k < contours.size(); ++k) {
        const std::vector<CurveSample>& loop = contours[k];
        for (std::size_t i = 0; i + 1 < loop.size(); ++i)
            segments.push_back({Point2(loop[i].position), Point2(loop[i + 1].position), k, i, loop.size() - 1});
    }
    const auto turn = [](const Point2& p, const Point2& q, const Point2& r) {
        const double t = (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
        return t > 0.0 ? 1 : (t < 0.0 ? -1 : 0);
    };
    for (std::size_t i = 0; i < segments.size(); ++i)
        for (std::size_t j = i + 1; j < segments.size(); ++j) {
            const Segment &s = segments[i], &t = segments[j];
            if (s.contour == t.contour) {  // neighbours share an end
                const std::size_t d = t.index - s.index;
                if (d == 1 || d + 1 == s.count) continue;
            }
            if (std::max(s.a.x, s.b.x) < std::min(t.a.x, t.b.x) || std::max(t.a.x, t.b.x) < std::min(s.a.x, s.b.x) ||
                std::max(s.a.y, s.b.y) < std::min(t.a.y, t.b.y) || std::max(t.a.y, t.b.y) < std::min(s.a.y, s.b.y))
                continue;
            const int d1 = turn(s.a, s.b, t.a), d2 = turn(s.a, s.b, t.b), d3 = turn(t.a, t.b, s.a),
                      d4 = turn(t.a, t.b, s.b);
            if (d1 * d2 <= 0 && d3 * d4 <= 0) return true;  // crossing, or touching (a zero turn)
        }
    return false;
}

/// The contours in clusters: contours whose bounding boxes overlap, directly
/// or through others, share a cluster (union-find over the pairs met in a
/// grid of em-sized cells). Returns the contours' order, cluster after
/// cluster, and where each cluster starts in it (then the end).
std::pair<std::vector<std::uint32_t>, std::vector<std::uint32_t>> clusters(const std::vector<Box>& boxes) {
    const auto n = static_cast<std::uint32_t>(boxes.size());
    std::vector<std::uint32_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0u);
    const auto find = [&](std::uint32_t i) {
        while (parent[i] != i) i = parent[i] = parent[parent[i]];
        return i;
    };
    Box all = boxes.empty() ? Box{0, 0, 0, 0} : boxes[0];
    for (const Box& b : boxes)
        all = {std::min(all.x0, b.x0), std::min(all.y0, b.y0), std::max(all.x1, b.x1), std::max(all.y1, b.y1)};
    const double cell = kEm;
    const auto columns = static_cast<std::size_t>((all.x1 - all.x0) / cell) + 1;
    const auto rows = static_cast<std::size_t>((all.y1 - all.y0) / cell) + 1;
    std::vector<std::vector<std::uint32_t>> grid(columns * rows);
    for (std::uint32_t i = 0; i < n; ++i) {
        const Box& b = boxes[i];
        const auto c0 = static_cast<std::size_t>((b.x0 - all.x0) / cell),
                   c1 = static_cast<std::size_t>((b.x1 - all.x0) / cell);
        const auto r0 = static_cast<std::size_t>((b.y0 - all.y0) / cell),
                   r1 = static_cast<std::size_t>((b.y1 - all.y0) / cell);
        for (std::size_t r = r0; r <= r1; ++r)
            for (std::size_t c = c0; c <= c1; ++c) {
                std::vector<std::uint32_t>& here = grid[r * columns + c];
                for (std::uint32_t j : here)
                    if (b.overlaps(boxes[j])) parent[find(i)] = find(j);
                here.push_back(i);
            }
    }
    // Clusters in the order of their first contour, contours in their order.
    std::vector<std::uint32_t> start(n + 1, 0), slot(n, n);
    for (std::uint32_t i = 0; i < n; ++i) ++start[find(i) + 1];
    std::vector<std::uint32_t> offsets;
    std::uint32_t used = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t root = find(i);
        if (slot[root] == n) {
            slot[root] = used;
            offsets.push_back(used);
            used += start[root + 1];
        }
    }
    offsets.push_back(n);
    std::vector<std::uint32_t> order(n);
    for (std::uint32_t i = 0; i < n; ++i) order[slot[find(i)]++] = i;
    return {std::move(order), std::move(offsets)};
}

/// What one run of the pipeline leaves.
struct SweptRun {
    std::array<double, 4> stage{};  // outline, flatten, extrude, check
    TextOutline text;
    std::vector<std::vector<CurveSample>> contours;  // cluster after cluster
    std::vector<std::uint32_t> pathOf;               // each one's path in text.figure
    std::vector<std::uint32_t> clusterStart;
    BasicMesh<float> mesh;
    MeshCheck check;
};

SweptRun runSwept(const std::string& utf8, const std::string& fontFile) {
    SweptRun run;
    Clock::time_point t = Clock::now();
    TextOptions options;
    options.size = kEm;
    options.lineSpacing = kLineSpacing;
    Expected<TextOutline> text = outlineText(utf8, fontFile, options);
    if (!text) fail(text.error().message);
    run.text = std::move(*text);
    run.stage[0] = secondsSince(t);

    t = Clock::now();
    std::vector<std::vector<CurveSample>> flat;
    flat.reserve(run.text.figure.paths.size());
    for (const FigurePath& path : run.text.figure.paths)
        flat.push_back(sampleChainAt(path.chain, flattenParams(path.chain, 1, kTolerance)));
    run.stage[1] = secondsSince(t);

    t = Clock::now();
    std::vector<Box> boxes;
    boxes.reserve(flat.size());
    for (const std::vector<CurveSample>& c : flat) boxes.push_back(boxOf(c));
    auto [order, starts] = clusters(boxes);
    run.contours.reserve(flat.size());
    for (std::uint32_t i : order) run.contours.push_back(std::move(flat[i]));
    run.pathOf = std::move(order);
    run.clusterStart = std::move(starts);
    ExtrudeParams params;
    params.depth = kDepth;
    params.rule = run.text.figure.rule;
    BasicMesh<float>& mesh = run.mesh;
    // Room for what the clusters give, about: per sample two wall vertices,
    // two wall and about two cap triangles.
    std::size_t samples = 0;
    for (const std::vector<CurveSample>& c : run.contours) samples += c.size();
    mesh.positions.reserve(2 * samples);
    mesh.normals.reserve(2 * samples + 2 * run.clusterStart.size());
    mesh.indices.reserve(13 * samples);
    mesh.normalIndices.reserve(13 * samples);
    for (std::size_t g = 0; g + 1 < run.clusterStart.size(); ++g) {
        const Span<const std::vector<CurveSample>> group(run.contours.data() + run.clusterStart[g],
                                                         run.clusterStart[g + 1] - run.clusterStart[g]);
        const SurfaceMesh<float> part = extrudeContours<float>(group, params);
        const auto vertexBase = static_cast<std::uint32_t>(mesh.positions.size());
        const auto normalBase = static_cast<std::uint32_t>(mesh.normals.size());
        mesh.positions.insert(mesh.positions.end(), part.mesh.positions.begin(), part.mesh.positions.end());
        mesh.normals.insert(mesh.normals.end(), part.mesh.normals.begin(), part.mesh.normals.end());
        for (std::size_t c = 0; c < part.mesh.indices.size(); ++c) {
            mesh.indices.push_back(vertexBase + part.mesh.indices[c]);
            mesh.normalIndices.push_back(normalBase + part.mesh.normalIndex(c));
        }
    }
    run.stage[2] = secondsSince(t);

    t = Clock::now();
    run.check = checkMesh(mesh);
    run.stage[3] = secondsSince(t);
    return run;
}

// ---------------------------------------------------------------------------
// Exact measures of the outline, for the checks and the tolerance match

/// The hodograph's control points (n (P_{i+1} - P_i)) of a polynomial piece.
std::vector<Point3> hodograph(const BezierPiece& piece) {
    std::vector<Point3> d;
    const double n = piece.degree();
    for (std::size_t i = 0; i + 1 < piece.cp.size(); ++i) d.push_back(n * (piece.cp[i + 1] - piece.cp[i]));
    return d;
}

Point3 evalBernstein(std::vector<Point3> cp, double t) {
    for (std::size_t r = 1; r < cp.size(); ++r)
        for (std::size_t i = 0; i + r < cp.size(); ++i) cp[i] = cp[i] + t * (cp[i + 1] - cp[i]);
    return cp[0];
}

/// ∮ x dy of a closed chain (its signed area, by Green's theorem), by
/// 3-point Gauss-Legendre on each piece: exact for x(t) y'(t) of degree at
/// most 5, so for lines, quadratics and cubics.
double exactSignedArea(const BezierChain& chain) {
    const std::array<double, 3> node{0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)};
    const std::array<double, 3> weight{5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
    double area = 0.0;
    for (const BezierPiece& piece : chain.pieces) {
        const std::vector<Point3> d = hodograph(piece);
        for (std::size_t q = 0; q < 3; ++q) area += weight[q] * piece.eval(node[q]).x * evalBernstein(d, node[q]).y;
    }
    return area;
}

double distanceToSegment(const Point3& p, const Point3& a, const Point3& b) {
    const Vec3 e = b - a;
    const double ee = glm::dot(e, e);
    const double s = ee > 0.0 ? std::clamp(glm::dot(p - a, e) / ee, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + s * e));
}

/// OpenSCAD's chord error with k equal steps per curved piece: on a
/// quadratic, the distance of each step's middle point from its chord (the
/// largest, see the top); on any other curved piece the largest of 64 points
/// a step (DejaVu Sans has none).
double uniformStepError(const TextOutline& text, int k) {
    double worst = 0.0;
    for (const FigurePath& path : text.figure.paths)
        for (const BezierPiece& piece : path.chain.pieces) {
            if (piece.degree() < 2) continue;
            for (int s = 0; s < k; ++s) {
                const double t0 = static_cast<double>(s) / k, t1 = static_cast<double>(s + 1) / k;
                const Point3 a = piece.eval(t0), b = piece.eval(t1);
                const int probes = piece.degree() == 2 ? 1 : 64;
                for (int j = 1; j <= probes; ++j) {
                    const double t = t0 + (t1 - t0) * (piece.degree() == 2 ? 0.5 : j / (probes + 1.0));
                    worst = std::max(worst, distanceToSegment(piece.eval(t), a, b));
                }
            }
        }
    return worst;
}

// ---------------------------------------------------------------------------
// OpenSCAD

std::string openScadProgram() {
    if (const char* p = std::getenv("SWEPT_BENCH_OPENSCAD"); p != nullptr && *p != '\0')
        return std::string(p) == "none" ? "" : p;
    const char* path = std::getenv("PATH");
    std::string dirs = path != nullptr ? path : "/usr/bin:/bin";
    std::size_t start = 0;
    while (start <= dirs.size()) {
        const std::size_t end = std::min(dirs.find(':', start), dirs.size());
        const std::string candidate = dirs.substr(start, end - start) + "/openscad";
        if (end > start && access(candidate.c_str(), X_OK) == 0) return candidate;
        start = end + 1;
    }
    return "";
}

/// Runs the program with the arguments, its output into `log`; the wall
/// seconds from spawn to exit, nullopt if it could not start or failed.
std::optional<double> runTimed(const std::vector<std::string>& argv, const std::string& log) {
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    const Clock::time_point t = Clock::now();
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) return std::nullopt;
    int status = 0;
    if (waitpid(pid, &status, 0) != pid) return std::nullopt;
    const double seconds = secondsSince(t);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
    return seconds;
}

/// A string as an OpenSCAD literal: '"' and '\' escaped.
std::string scadString(std::string_view s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

struct StlFacts {
    std::size_t triangles = 0;
    double volume = 0.0;
};

/// A binary STL's triangle count and signed volume (sum of (a·(b×c))/6).
std::optional<StlFacts> readBinaryStl(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char header[80];
    std::uint32_t count = 0;
    if (!in.read(header, 80) || !in.read(reinterpret_cast<char*>(&count), 4)) return std::nullopt;
    StlFacts facts;
    facts.triangles = count;
    std::array<char, 50> record{};
    for (std::uint32_t i = 0; i < count; ++i) {
        if (!in.read(record.data(), 50)) return std::nullopt;
        std::array<float, 9> v{};
        std::memcpy(v.data(), record.data() + 12, sizeof v);
        const Vec3 a(v[0], v[1], v[2]), b(v[3], v[4], v[5]), c(v[6], v[7], v[8]);
        facts.volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return facts;
}

/// Each character of the charset alone, extruded and judged: the ones whose
/// solid is not clean, with what is wrong, on stderr (a diagnostic).
void listFailingGlyphs(const std::vector<std::uint32_t>& charset, const std::string& fontFile) {
    std::size_t failing = 0;
    for (std::uint32_t code : charset) {
        std::string utf8;
        appendUtf8(utf8, code);
        TextOptions options;
        options.size = kEm;
        const Expected<TextOutline> text = outlineText(utf8, fontFile, options);
        if (!text) fail(text.error().message);
        std::vector<std::vector<CurveSample>> contours;
        for (const FigurePath& path : text->figure.paths)
            contours.push_back(sampleChainAt(path.chain, flattenParams(path.chain, 1, kTolerance)));
        ExtrudeParams params;
        params.depth = kDepth;
        params.rule = text->figure.rule;
        const MeshVerdict verdict = judge(checkMesh(extrudeContours<float>(contours, params).mesh), true);
        if (verdict.ok) continue;
        ++failing;
        std::string why;
        for (const std::string& f : verdict.failures) why += (why.empty() ? "" : ", ") + f;
        note("U+%04X %s (%zu contours): %s\n", static_cast<unsigned>(code), utf8.c_str(), contours.size(), why.c_str());
    }
    note("%zu of %zu characters do not extrude to a clean closed solid on their own\n", failing, charset.size());
}

}  // namespace

int main() {
    swept::setThreadCount(1);  // one thread, as the peers are run
    gQuick = std::getenv("PEERS_QUICK") != nullptr && std::string(std::getenv("PEERS_QUICK")) == "1";
    const bool keepFiles = std::getenv("SWEPT_BENCH_KEEP_FILES") != nullptr;
    const Expected<FontFile> font = findFont("DejaVu Sans");
    if (!font) fail(font.error().message);
    if (!font->warnings.empty()) fail("DejaVu Sans is not installed: " + font->warnings.front());

    // The page.
    const std::vector<std::uint32_t> charset = pageCharset(font->path);
    if (charset.empty()) fail(font->path + " has no printable characters");
    if (std::getenv("SWEPT_BENCH_LIST_FAILING") != nullptr) {
        listFailingGlyphs(charset, font->path);
        return 0;
    }
    const std::size_t lineCount = gQuick ? 10 : 100;
    const std::vector<std::string> lines = pageLines(charset, lineCount);
    std::string page;
    for (const std::string& line : lines) page += (page.empty() ? "" : "\n") + line;
    const double glyphs = static_cast<double>(lineCount * kPerLine);
    note("text: %zu lines of %zu characters from the %zu of %s's charset that make the page (%zu bytes of UTF-8)\n",
         lineCount, kPerLine, charset.size(), font->path.c_str(), page.size());

    // swept, three times; the last run's results are kept for the checks.
    std::array<Timing, 4> stages;
    Timing total;
    SweptRun run;
    for (std::size_t r = 0; r < 3; ++r) {
        run = runSwept(page, font->path);
        for (std::size_t k = 0; k < 4; ++k) stages[k].seconds[r] = run.stage[k];
        total.seconds[r] = run.stage[0] + run.stage[1] + run.stage[2] + run.stage[3];
    }
    const std::array<const char*, 4> stageNames{"outline", "flatten", "extrude", "check"};
    const std::string how = "T=" + std::to_string(kTolerance) + "mm(1e-3em) em=" + std::to_string(kEm) +
                            "mm depth=" + std::to_string(kDepth) + "mm";
    printResult(kWorkload, "swept", glyphs, total, how);
    note("swept: median %.4f s = %.2f us a glyph; stages (medians, us a glyph):", total.median(),
         total.median() / glyphs * 1e6);
    for (std::size_t k = 0; k < 4; ++k) {
        printResult(std::string(kWorkload) + ":" + stageNames[k], "swept", glyphs, stages[k], how);
        note(" %s %.2f", stageNames[k], stages[k].median() / glyphs * 1e6);
    }
    note("\n");

    // swept's checks: every glyph shaped; each cluster's solid checked on
    // its own (how many are clean closed solids), theirs with a volume of
    // their flattened region's area times the depth; the whole flattened
    // area within T times the perimeter of the exact one.
    const MeshCheck& c = run.check;
    const std::size_t clusterCount = run.clusterStart.size() - 1;
    double polygonArea = 0.0, exactArea = 0.0, perimeter = 0.0;
    std::size_t closedClusters = 0, comparedClusters = 0;
    double cleanVolume = 0.0, cleanArea = 0.0;  // of the clusters that are clean closed solids
    for (std::size_t g = 0; g < clusterCount; ++g) {
        double polygon = 0.0;
        for (std::uint32_t i = run.clusterStart[g]; i < run.clusterStart[g + 1]; ++i) {
            const std::vector<CurveSample>& loop = run.contours[i];
            for (std::size_t k = 0; k + 1 < loop.size(); ++k) {
                const Point3 &a = loop[k].position, &b = loop[k + 1].position;
                polygon += 0.5 * (a.x * b.y - b.x * a.y);
                perimeter += glm::length(b - a);
            }
        }
        polygonArea += std::abs(polygon);
        double exact = 0.0;
        for (std::uint32_t i = run.clusterStart[g]; i < run.clusterStart[g + 1]; ++i)
            exact += exactSignedArea(run.text.figure.paths[run.pathOf[i]].chain);
        exactArea += std::abs(exact);
        ExtrudeParams params;
        params.depth = kDepth;
        params.rule = run.text.figure.rule;
        const Span<const std::vector<CurveSample>> group(run.contours.data() + run.clusterStart[g],
                                                         run.clusterStart[g + 1] - run.clusterStart[g]);
        const MeshCheck part = checkMesh(extrudeContours<float>(group, params).mesh);
        if (judge(part, true).ok) ++closedClusters;
        // Where contours cross or touch (kerned glyphs, an accent on its
        // letter), the solid is their union, of less area than the sum:
        // the volume is compared where they do not.
        if (judge(part, true).ok && !contoursMeet(group)) {
            ++comparedClusters;
            cleanVolume += part.signedVolume;
            cleanArea += std::abs(polygon);
        }
    }
    printCheck("swept", "glyphs", {static_cast<double>(run.text.glyphs), glyphs});
    printCheck("swept", "contours_clusters",
               {static_cast<double>(run.text.contours), static_cast<double>(clusterCount)});
    printCheck("swept", "triangles_vertices", {static_cast<double>(c.triangles), static_cast<double>(c.vertices)});
    printCheck("swept", "closed_clusters", {static_cast<double>(closedClusters), static_cast<double>(clusterCount)});
    printCheck("swept", "boundary_nonmanifold_misoriented_degenerate_inverted",
               {static_cast<double>(c.boundaryEdges), static_cast<double>(c.nonManifoldEdges),
                static_cast<double>(c.misorientedEdges), static_cast<double>(c.degenerate),
                static_cast<double>(c.invertedFaces)});
    printCheck("swept", "volume_polygonAreaXdepth_exactAreaXdepth",
               {c.signedVolume, polygonArea * kDepth, exactArea * kDepth});
    printCheck("swept", "separate_clusters_volume_areaXdepth",
               {static_cast<double>(comparedClusters), cleanVolume, cleanArea * kDepth});
    note(
        "swept: %zu glyphs shaped (%zu missing), %zu contours in %zu clusters, %zu of them closed solids; "
        "%zu triangles, %zu vertices; %zu boundary, %zu non-manifold, %zu misoriented edges, %zu degenerate, "
        "%zu inverted, %zu slivers\n",
        run.text.glyphs, run.text.missing.size(), run.text.contours, clusterCount, closedClusters, c.triangles,
        c.vertices, c.boundaryEdges, c.nonManifoldEdges, c.misorientedEdges, c.degenerate, c.invertedFaces, c.slivers);
    const double volumeError = std::abs(cleanVolume - cleanArea * kDepth) / (cleanArea * kDepth);
    const double flatteningGap = std::abs(polygonArea - exactArea);
    note(
        "swept: volume %.6f mm^3, flattened area x depth %.6f, exact area x depth %.6f; closed clusters whose contours "
        "do not meet: volume "
        "%.6f, area x depth %.6f (relative gap %.2e); |flattened - exact area| %.4f mm^2 <= T x perimeter %.4f\n",
        c.signedVolume, polygonArea * kDepth, exactArea * kDepth, cleanVolume, cleanArea * kDepth, volumeError,
        flatteningGap, kTolerance * perimeter);
    expect(run.text.glyphs == lineCount * kPerLine && run.text.missing.empty(), "every character is one glyph");
    expect(c.triangles > 0 && c.nonFinite == 0 && c.badIndices == 0, "the mesh is finite and indexed");
    expect(volumeError < 1e-5, "closed clusters whose contours do not meet: volume = flattened area x depth");
    expect(flatteningGap <= kTolerance * perimeter, "flattened area within T x perimeter of the exact area");

    // OpenSCAD's $fn: the largest k whose uniform-step error is still >= T.
    int k = 2;
    while (k < 256 && uniformStepError(run.text, k + 1) >= kTolerance) ++k;
    int fn = 8 * (k - 1);
    if (const char* f = std::getenv("SWEPT_BENCH_OPENSCAD_FN"); f != nullptr && *f != '\0') fn = std::atoi(f);
    const int steps = std::max(fn / 8 + 1, 2);
    const double openScadError = uniformStepError(run.text, steps);
    printCheck("swept", "tolerance_mm", {kTolerance});
    printCheck("openscad", "fn_steps_chord_error_mm",
               {static_cast<double>(fn), static_cast<double>(steps), openScadError});
    note(
        "tolerance: swept T = %.6f mm (1e-3 em), guaranteed; OpenSCAD $fn=%d -> %d steps a curve, largest chord "
        "error %.6f mm = %.2f T (with %d steps: %.6f mm = %.2f T)\n",
        kTolerance, fn, steps, openScadError, openScadError / kTolerance, steps + 1,
        uniformStepError(run.text, steps + 1), uniformStepError(run.text, steps + 1) / kTolerance);
    expect(openScadError >= kTolerance, "OpenSCAD's chord error is at least swept's tolerance");

    const std::string openscad = openScadProgram();
    if (openscad.empty()) {
        note("openscad not found (set SWEPT_BENCH_OPENSCAD or install the openscad package): its RESULT is skipped\n");
        return gChecksFailed ? 1 : 0;
    }
    const std::string dir = "/dev/shm/swept-text-peers";
    mkdir(dir.c_str(), 0755);
    const std::string scad = dir + "/page.scad", stl = dir + "/page.stl", log = dir + "/openscad.log";
    const std::string emptyScad = dir + "/empty.scad", emptyStl = dir + "/empty.stl";
    {
        std::ofstream out(scad);
        out << "// " << glyphs << " glyphs of DejaVu Sans: swept-text-peers\n";
        out << "linear_extrude(height = " << kDepth << ") {\n";
        char y[64];
        for (std::size_t l = 0; l < lines.size(); ++l) {
            std::snprintf(y, sizeof y, "%.17g", -static_cast<double>(l) * kLineSpacing * kEm);
            out << "  translate([0, " << y << "]) text(" << scadString(lines[l])
                << ", font = \"DejaVu Sans\", size = " << kOpenScadSize << ", spacing = 1.024, $fn = " << fn << ");\n";
        }
        out << "}\n";
        std::ofstream empty(emptyScad);
        empty << "cube(1);\n";
        if (!out || !empty) fail("cannot write " + scad);
    }
    const std::vector<std::string> pageArgs{openscad, "--export-format", "binstl", "-o", stl, scad};
    const std::vector<std::string> emptyArgs{openscad, "--export-format", "binstl", "-o", emptyStl, emptyScad};
    // Once untimed: fontconfig's cache, the program's pages.
    if (!runTimed(emptyArgs, log)) fail("openscad failed on a cube; see " + log);
    Timing startup;
    for (double& s : startup.seconds) s = runTimed(emptyArgs, log).value_or(0.0);
    Timing timing;
    const std::optional<double> first = runTimed(pageArgs, log);
    if (!first) fail("openscad failed on the page; see " + log);
    timing.seconds = {*first, *first, *first};
    const bool once = *first > 60.0;  // a run over a minute is not repeated
    if (!once)
        for (std::size_t r = 1; r < 3; ++r) timing.seconds[r] = runTimed(pageArgs, log).value_or(*first);
    const std::optional<StlFacts> facts = readBinaryStl(stl);
    if (!facts) fail("cannot read OpenSCAD's " + stl);
    printResult(kWorkload, "openscad", glyphs, timing,
                "$fn=" + std::to_string(fn) + " steps=" + std::to_string(steps) +
                    " chord_error=" + std::to_string(openScadError) + "mm" + (once ? " one_run" : "") + " binstl");
    printResult(std::string(kWorkload) + ":startup", "openscad", glyphs, startup, "cube(1) binstl");
    printCheck("openscad", "triangles", {static_cast<double>(facts->triangles)});
    printCheck("openscad", "volume_exactAreaXdepth", {facts->volume, exactArea * kDepth});
    const double ratio = timing.median() / total.median();
    const double ratioLessStartup = (timing.median() - startup.median()) / total.median();
    note(
        "openscad: median %.3f s%s = %.1f us a glyph (start-up alone %.3f s); %zu triangles, volume %.6f mm^3 "
        "(exact area x depth %.6f)\n",
        timing.median(), once ? " (one run)" : "", timing.median() / glyphs * 1e6, startup.median(), facts->triangles,
        facts->volume, exactArea * kDepth);
    note("openscad / swept: %.1f x (%.1f x less OpenSCAD's start-up); per glyph %.2f us against %.1f us\n", ratio,
         ratioLessStartup, total.median() / glyphs * 1e6, timing.median() / glyphs * 1e6);
    printCheck("openscad", "time_ratio_over_swept", {ratio, ratioLessStartup});
    if (!keepFiles) {
        std::remove(scad.c_str()), std::remove(stl.c_str()), std::remove(emptyScad.c_str());
        std::remove(emptyStl.c_str()), std::remove(log.c_str());
    }
    return gChecksFailed ? 1 : 0;
}
