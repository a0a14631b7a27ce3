// Work split across threads (math/parallel.h) never changes a result: the
// surface builders and the writers give the same meshes and the same bytes,
// bit for bit, at 1, 2 and 7 threads; and parallelFor's ranges cover the
// work once, in order.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <functional>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "swept/io/mesh_file.h"
#include "swept/io/obj.h"
#include "swept/math/parallel.h"
#include "swept/scene/build.h"
#include "swept/scene/swp_parse.h"
#include "swept/surface/revolve.h"

namespace swept {
namespace {

/// Sets the process's thread count for a scope.
class Threads {
public:
    explicit Threads(unsigned n) { setThreadCount(n); }
    ~Threads() { setThreadCount(0); }
    Threads(const Threads&) = delete;
    Threads& operator=(const Threads&) = delete;
};

constexpr unsigned kCounts[] = {1, 2, 7};

TEST(ParallelFor, RangesCoverTheWorkOnceInOrderAndKeepTheGrain) {
    Threads seven(7);
    for (const std::size_t n : {0u, 1u, 5u, 6u, 7u, 13u, 100u, 1001u, 65536u}) {
        for (const std::size_t grain : {1u, 3u, 64u, 1000u}) {
            const unsigned ranges = rangeCount(n, grain);
            EXPECT_GE(ranges, 1u);
            EXPECT_LE(ranges, 7u);
            if (ranges > 1) {
                EXPECT_GE(n / ranges, grain) << n << " " << grain;
            }
            std::vector<std::size_t> begins(ranges, SIZE_MAX), ends(ranges, SIZE_MAX);
            std::vector<std::atomic<int>> hits(n);
            parallelForRanges(n, ranges, [&](unsigned k, std::size_t b, std::size_t e) {
                begins[k] = b, ends[k] = e;
                for (std::size_t i = b; i < e; ++i) ++hits[i];
            });
            for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(hits[i].load(), 1) << n << " " << i;
            if (n == 0) continue;
            EXPECT_EQ(begins.front(), 0u);
            EXPECT_EQ(ends.back(), n);
            for (unsigned k = 1; k < ranges; ++k) EXPECT_EQ(begins[k], ends[k - 1]);
        }
    }
}

TEST(ParallelFor, NestedCallsStayOnTheirThreadAndLimitsApply) {
    Threads seven(7);
    std::atomic<unsigned> nested{0};
    parallelFor(7000, 10, [&](std::size_t, std::size_t) { nested += rangeCount(7000, 10); });
    EXPECT_EQ(nested.load(), 7u);  // 7 ranges, each seeing 1
    {
        const ThreadLimit two(2);
        EXPECT_EQ(threadCount(), 2u);
        EXPECT_EQ(rangeCount(7000, 10), 2u);
    }
    EXPECT_EQ(threadCount(), 7u);
}

TEST(ParallelFor, AnExceptionComesBackAfterEveryRangeIsDone) {
    Threads seven(7);
    std::atomic<int> done{0};
    EXPECT_THROW(parallelFor(7000, 10,
                             [&](std::size_t b, std::size_t) {
                                 ++done;
                                 if (b > 0) throw std::runtime_error("range failed");
                             }),
                 std::runtime_error);
    EXPECT_EQ(done.load(), 7);
}

/// Large enough that every builder splits its rings at 2 and 7 threads:
/// poles, creases, uvs, screws and partial turns with caps, a turned axis,
/// a closed sweep, a sweep with twist and scale and caps, and a B-spline
/// surface of three knot spans each way (meshSurface's strips).
constexpr const char* kModel = R"(
bez2 thread 10 13
[0.5 -0.2] [0.5 -0.2] [0.8 -0.05] [0.8 -0.05]
[0.8 -0.05] [0.8 0.05] [0.8 0.05]
[0.8 0.05] [0.5 0.2] [0.5 0.2]
[0.5 0.2] [0.5 -0.2] [0.5 -0.2]
srev screw 1000 thread turns=6 pitch=0.5

bez2 core 30 16
[0 -0.4] [0 -0.4] [0.52 -0.4] [0.52 -0.4]
[0.52 -0.4] [0.52 3.1] [0.52 3.1]
[0.52 3.1] [1.2 3.1] [1.2 3.1]
[1.2 3.1] [1.2 3.5] [1.2 3.5]
[1.2 3.5] [0 3.5] [0 3.5]
srev bolt 2000 core
srev quarter 20000 thread angle=90 axis=1,1,0

circ section 300 0.3
catmull3 trefoil 200 12
[0 -1 0] [2.232 -0.134 -1] [2.598 1.5 0] [1 2 1] [-0.866 0.5 0] [-1.232 -1.866 -1]
[0 -3 0] [1.232 -1.866 1] [0.866 0.5 0] [-1 2 -1] [-2.598 1.5 0] [-2.232 -0.134 1]
closed=yes
gcyl knot section trefoil

bez2 band 40 13
[0.4 -0.06] [0.4 -0.06] [0.4 0.06] [0.4 0.06]
[0.4 0.06] [-0.4 0.06] [-0.4 0.06]
[-0.4 0.06] [-0.4 -0.06] [-0.4 -0.06]
[-0.4 -0.06] [0.4 -0.06] [0.4 -0.06]
bez3 arc 3000 4 [-2 0 0] [-1 1.5 0] [1 1.5 0] [2 0 0]
gcyl ribbon band arc twist=180 scale=1,0.5,1

nsurf hills 120 3 3 6 6 [0 0 -0.6] [0 1 0.3] [0 2 -0.3] [0 3 0.6] [0 4 0.0] [0 5 -0.6] [1 0 0.0] [1 1 -0.6] [1 2 0.3] [1 3 -0.3] [1 4 0.6] [1 5 0.0] [2 0 0.6] [2 1 0.0] [2 2 -0.6] [2 3 0.3] [2 4 -0.3] [2 5 0.6] [3 0 -0.3] [3 1 0.6] [3 2 0.0] [3 3 -0.6] [3 4 0.3] [3 5 -0.3] [4 0 0.3] [4 1 -0.3] [4 2 0.6] [4 3 0.0] [4 4 -0.6] [4 5 0.3] [5 0 -0.6] [5 1 0.3] [5 2 -0.3] [5 3 0.6] [5 4 0.0] [5 5 -0.6]

patch tiles 250 2 2 36
[0 0 0.0] [0 1 0.0] [0 2 -0.0] [1 0 0.252] [1 1 0.136] [1 2 -0.105] [2 0 0.273] [2 1 0.147] [2 2 -0.114]
[0 2 -0.0] [0 3 -0.0] [0 4 -0.0] [1 2 -0.105] [1 3 -0.25] [1 4 -0.165] [2 2 -0.114] [2 3 -0.27] [2 4 -0.178]
[2 0 0.273] [2 1 0.147] [2 2 -0.114] [3 0 0.042] [3 1 0.023] [3 2 -0.018] [4 0 -0.227] [4 1 -0.123] [4 2 0.094]
[2 2 -0.114] [2 3 -0.27] [2 4 -0.178] [3 2 -0.018] [3 3 -0.042] [3 4 -0.028] [4 2 0.094] [4 3 0.225] [4 4 0.148]
)";

/// A stream that keeps only a hash and the count of what is written to it:
/// files of tens of megabytes compared without holding them. The bytes are
/// hashed 64 KiB at a time (std::hash of each block, combined), so the hash
/// does not depend on how the writer cut its writes.
class HashingStream : public std::ostream {
public:
    HashingStream() : std::ostream(&buffer_) {}
    [[nodiscard]] std::pair<std::size_t, std::uint64_t> digest() {
        buffer_.take();
        return {buffer_.hash, buffer_.bytes};
    }

private:
    struct Buffer : std::streambuf {
        std::vector<char> block = std::vector<char>(std::size_t(1) << 16);
        std::size_t hash = 0;
        std::uint64_t bytes = 0;
        Buffer() { setp(block.data(), block.data() + block.size()); }
        void take() {
            const std::size_t n = static_cast<std::size_t>(pptr() - pbase());
            hash = hash * 1000003u ^ std::hash<std::string_view>{}(std::string_view(pbase(), n));
            bytes += n;
            setp(block.data(), block.data() + block.size());
        }
        int_type overflow(int_type c) override {
            take();
            if (c != traits_type::eof()) sputc(traits_type::to_char_type(c));
            return traits_type::not_eof(c);
        }
    } buffer_;
};

template <class T, class A>
bool sameBits(const std::vector<T, A>& a, const std::vector<T, A>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

template <class Real>
void expectSameMesh(const BasicMesh<Real>& a, const BasicMesh<Real>& b, const std::string& what) {
    EXPECT_TRUE(sameBits(a.positions, b.positions)) << what << ": positions";
    EXPECT_TRUE(sameBits(a.normals, b.normals)) << what << ": normals";
    EXPECT_TRUE(sameBits(a.uvs, b.uvs)) << what << ": uvs";
    EXPECT_TRUE(sameBits(a.indices, b.indices)) << what << ": indices";
    EXPECT_TRUE(sameBits(a.normalIndices, b.normalIndices)) << what << ": normal indices";
    EXPECT_TRUE(sameBits(a.uvIndices, b.uvIndices)) << what << ": uv indices";
}

SwpModel model() {
    ParseResult parsed = parseSwp(kModel, "threads.swp");
    EXPECT_TRUE(parsed.errors.empty()) << (parsed.errors.empty() ? "" : parsed.errors.front().message);
    return parsed.model.value_or(SwpModel{});
}

template <class Real>
void expectSameSurfacesAtEveryCount() {
    const SwpModel m = model();
    BuildOptions options;
    for (std::size_t index = 0; index < m.objects.size(); ++index) {
        if (!isSurface(m.objects[index].kind)) continue;
        std::vector<SurfaceMesh<Real>> built;
        for (const unsigned threads : kCounts) {
            const Threads scope(threads);
            built.push_back(buildSurface<Real>(m, index, options));
        }
        const std::string name = m.objects[index].name;
        ASSERT_GT(built[0].mesh.triangleCount(), 100000u) << name << ": too small to be split";
        for (std::size_t k = 1; k < built.size(); ++k) {
            expectSameMesh(built[0].mesh, built[k].mesh, name + " at " + std::to_string(kCounts[k]) + " threads");
            EXPECT_EQ(built[0].closed, built[k].closed) << name;
        }
    }
}

TEST(ThreadCount, SurfacesAreTheSameBitForBitAtOneTwoAndSevenThreads) {
    expectSameSurfacesAtEveryCount<float>();
    expectSameSurfacesAtEveryCount<double>();
}

TEST(ThreadCount, RebuildingInPlaceOverOldNumbersGivesTheFreshMesh) {
    // The in-place builders reuse arrays whose old numbers are still there
    // (mesh.h: resize leaves new elements unset): every element is written.
    const SwpModel m = model();
    auto find = [&](const std::string& name) {
        for (std::size_t k = 0; k < m.objects.size(); ++k)
            if (m.objects[k].name == name) return k;
        ADD_FAILURE() << name;
        return std::size_t(0);
    };
    for (const auto& [surface, profile] : {std::pair("bolt", "core"), {"screw", "thread"}, {"quarter", "thread"}}) {
        const std::vector<CurveSample> samples = sampleObject(m.objects[find(profile)]);
        const RevolveParams params = revolveParamsOf(m, find(surface), BuildOptions{});
        for (const unsigned threads : kCounts) {
            const Threads scope(threads);
            const SurfaceMesh<float> fresh = revolveProfile<float>(samples, params);
            SurfaceMesh<float> reused = fresh;
            for (auto* points : {&reused.mesh.positions, &reused.mesh.normals}) {
                points->resize(points->size() + 1000);
                std::fill(points->begin(), points->end(), glm::vec3(-1e30f));
            }
            for (auto* corners : {&reused.mesh.indices, &reused.mesh.normalIndices, &reused.mesh.uvIndices}) {
                corners->resize(corners->size() + 3000);
                std::fill(corners->begin(), corners->end(), 0xffffffffu);
            }
            std::fill(reused.mesh.uvs.begin(), reused.mesh.uvs.end(), glm::vec2(7.0f));
            revolveProfileInto(Span<const CurveSample>(samples.data(), samples.size()), params, reused);
            expectSameMesh(fresh.mesh, reused.mesh, std::string(surface) + " at " + std::to_string(threads));
        }
    }
}

TEST(ThreadCount, EveryFileFormatIsTheSameByteForByteAtOneTwoAndSevenThreads) {
    const SwpModel m = model();
    std::vector<SurfaceMesh<float>> surfaces;
    std::vector<std::string> names;
    for (std::size_t index = 0; index < m.objects.size(); ++index) {
        if (!isSurface(m.objects[index].kind)) continue;
        surfaces.push_back(buildSurface<float>(m, index, BuildOptions{}));
        names.push_back(m.objects[index].name);
    }
    std::vector<NamedMesh> meshes;
    for (std::size_t k = 0; k < surfaces.size(); ++k)
        meshes.push_back({names[k], &surfaces[k].mesh, surfaces[k].closed});
    for (const MeshFormat format : {MeshFormat::Obj, MeshFormat::Stl, MeshFormat::Ply, MeshFormat::Glb}) {
        for (const ObjFlavor flavor : {ObjFlavor::Swept, ObjFlavor::Mit6837}) {
            if (format != MeshFormat::Obj && flavor == ObjFlavor::Mit6837) continue;
            MeshFileOptions options;
            options.objFlavor = flavor;
            std::vector<std::pair<std::size_t, std::uint64_t>> files;  // (hash, bytes)
            for (const unsigned threads : kCounts) {
                const Threads scope(threads);
                HashingStream out;
                std::string error;
                ASSERT_TRUE(
                    writeMeshFile(out, format, Span<const NamedMesh>(meshes.data(), meshes.size()), options, error))
                    << error;
                files.push_back(out.digest());
            }
            ASSERT_GT(files[0].second, std::uint64_t(1) << 24);
            for (std::size_t k = 1; k < files.size(); ++k)
                EXPECT_TRUE(files[0] == files[k]) << infoOf(format).name << " at " << kCounts[k] << " threads";
        }
    }
}

TEST(ThreadCount, ObjChunksJoinIntoTheLinesOfTheOneThreadWriter) {
    // Across chunk boundaries (4096 lines) and for every kind of line: the
    // text read back line by line numbers every vertex once, in order.
    Mesh mesh;
    for (std::uint32_t k = 0; k < 10001; ++k) {
        mesh.positions.push_back({static_cast<float>(k), 0.5f, -static_cast<float>(k) / 3.0f});
        mesh.normals.push_back({0.0f, 1.0f, 0.0f});
        mesh.uvs.push_back({static_cast<float>(k) / 7.0f, 0.25f});
    }
    for (std::uint32_t k = 0; k + 2 < 10001; ++k) mesh.indices.insert(mesh.indices.end(), {k, k + 1, k + 2});
    const Threads seven(7);
    std::ostringstream out;
    ObjWriter writer(out, ObjFlavor::Swept);
    writer.write(mesh, "strip");
    writer.write(mesh, "again");
    ASSERT_TRUE(writer.finish());
    std::istringstream in(out.str());
    std::string line;
    std::size_t v = 0, vt = 0, vn = 0, f = 0;
    while (std::getline(in, line)) {
        if (line.rfind("v ", 0) == 0) {
            std::istringstream fields(line.substr(2));
            float x = 0, y = 0, z = 0;
            fields >> x >> y >> z;
            EXPECT_EQ(x, mesh.positions[v % 10001].x) << line;
            ++v;
        } else if (line.rfind("vt ", 0) == 0) {
            ++vt;
        } else if (line.rfind("vn ", 0) == 0) {
            ++vn;
        } else if (line.rfind("f ", 0) == 0) {
            unsigned a = 0;
            std::sscanf(line.c_str(), "f %u/", &a);
            EXPECT_EQ(a, f % 9999 + 1 + (f / 9999) * 10001) << line;
            ++f;
        }
    }
    EXPECT_EQ(v, 20002u);
    EXPECT_EQ(vt, 20002u);
    EXPECT_EQ(vn, 20002u);
    EXPECT_EQ(f, 19998u);
}

}  // namespace
}  // namespace swept
