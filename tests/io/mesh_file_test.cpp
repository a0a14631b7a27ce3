// The STL, PLY, glTF and 3MF writers, each file read back: 3MF by lib3mf's
// reader, glTF by tinygltf's loader, STL and PLY by their byte layout and
// grammar as the formats define them (three.js's loaders read them too:
// tests/interop/).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <Model/COM/NMR_DLLInterfaces.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <tiny_gltf.h>
#include <unistd.h>

#include "swept/io/atomic_file.h"
#include "swept/io/file_names.h"
#include "swept/io/gltf.h"
#include "swept/io/mesh_file.h"
#include "swept/math/parallel.h"
#include "swept/mesh/check.h"
#include "swept/mesh/mesh_export.h"
#include "test_support.h"

namespace swept::test {
namespace {

std::string written(MeshFormat format, const std::vector<NamedMesh>& meshes, const MeshFileOptions& options = {}) {
    std::ostringstream out;
    std::string error;
    EXPECT_TRUE(writeMeshFile(out, format, meshes, options, error)) << error;
    return out.str();
}

float f32At(const std::string& bytes, std::size_t at) {
    std::uint32_t bits = 0;
    for (std::size_t k = 0; k < 4; ++k) bits |= std::uint32_t(static_cast<unsigned char>(bytes[at + k])) << (8 * k);
    float v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
}

std::uint32_t u32At(const std::string& bytes, std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 4; ++k) v |= std::uint32_t(static_cast<unsigned char>(bytes[at + k])) << (8 * k);
    return v;
}

// --- Binary files written at their places on every thread ---

/// A wavy grid of n × n vertices with normals and uvs, every number
/// distinct: large enough that its binary files are written on every
/// thread at their places (BlockWriter::records, from 4 MiB).
Mesh wavyGrid(std::uint32_t n) {
    Mesh m;
    for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = 0; j < n; ++j) {
            const float x = float(i) / float(n - 1), y = float(j) / float(n - 1);
            m.positions.push_back({x, y, 0.1f * std::sin(7.0f * x + 3.0f * y)});
            m.normals.push_back(glm::normalize(glm::vec3(-0.7f * std::cos(7.0f * x + 3.0f * y), -0.3f, 1.0f)));
            m.uvs.push_back({x, y});
        }
    for (std::uint32_t i = 0; i + 1 < n; ++i)
        for (std::uint32_t j = 0; j + 1 < n; ++j) {
            const std::uint32_t a = i * n + j, b = a + 1, c = a + n, d = c + 1;
            for (std::uint32_t k : {a, c, b, b, c, d}) m.indices.push_back(k);
        }
    return m;
}

/// The file `format` makes of `meshes` when written as the CLI writes it,
/// through an AtomicFile (a temporary file, which may be written anywhere).
std::string writtenToFile(MeshFormat format, const std::vector<NamedMesh>& meshes, const std::string& path) {
    std::string error;
    {
        AtomicFile file(path);
        EXPECT_TRUE(writeMeshFile(file.stream(), format, meshes, {}, error)) << error;
        EXPECT_TRUE(file.commit()) << file.error();
    }
    return readFile(path).value_or("");
}

TEST(BinaryWriters, FilesWrittenOnEveryThreadHoldTheBytesOfTheStream) {
    const Mesh grid = wavyGrid(460);  // 211,600 vertices, 420,362 triangles: 21 MB of STL
    const Mesh small = wavyGrid(40);
    const std::vector<NamedMesh> meshes = {
        {"big", &grid, false}, {"small", &small, false}, {"big again", &grid, false}};
    const std::string dir = makeTempDir();
    for (const MeshFormat format : {MeshFormat::Stl, MeshFormat::Ply, MeshFormat::Glb}) {
        setThreadCount(1);
        const std::string expected = written(format, meshes);  // through the blocks alone
        ASSERT_GT(expected.size(), std::size_t(8) << 20);
        for (const unsigned threads : {1u, 2u, 7u}) {
            setThreadCount(threads);
            const std::string file = writtenToFile(format, meshes, dir + "/out." + std::string(infoOf(format).name));
            EXPECT_EQ(file.size(), expected.size()) << infoOf(format).name << " at " << threads << " threads";
            EXPECT_TRUE(file == expected) << infoOf(format).name << " at " << threads << " threads";
        }
    }
    setThreadCount(0);
}

TEST(BinaryWriters, AFailedWriteAtItsPlaceFailsTheFileAndNamesTheReason) {
    const Mesh grid = wavyGrid(460);
    const std::vector<NamedMesh> meshes = {{"big", &grid, false}};
    const std::string dir = makeTempDir();
    // A file-size limit in a child process: the facets past 1 MiB fail with EFBIG.
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{1 << 20, 1 << 20};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        setThreadCount(2);
        bool ok = false;
        {
            AtomicFile file(dir + "/big.stl");
            std::string error;
            const bool wrote = writeMeshFile(file.stream(), MeshFormat::Stl, meshes, {}, error);
            const bool committed = file.commit();
            ok = !wrote && !committed && file.error().find("File too large") != std::string::npos &&
                 file.error().find("big.stl") != std::string::npos;
        }  // the temporary is removed
        ::_exit(ok ? 0 : 1);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    EXPECT_TRUE(std::filesystem::is_empty(dir));
}

// --- STL ---

TEST(StlWriter, BinaryLayoutFollowsTheFormat) {
    const Mesh a = creasedRevolutionMesh(), b = torusMesh();
    const std::string bytes = written(MeshFormat::Stl, {{"goblet", &a}, {"torus", &b, true}});
    const std::size_t triangles = a.triangleCount() + b.triangleCount();
    ASSERT_EQ(bytes.size(), 84 + 50 * triangles);
    EXPECT_NE(bytes.compare(0, 5, "solid"), 0) << "readers take a header starting with 'solid' for ASCII";
    EXPECT_EQ(u32At(bytes, 80), triangles);
    std::size_t at = 84;
    for (const Mesh* m : {&a, &b})
        for (std::size_t f = 0; f < m->triangleCount(); ++f, at += 50) {
            const glm::vec3 n(f32At(bytes, at), f32At(bytes, at + 4), f32At(bytes, at + 8));
            // From the winding, in floats: within a few units of the last place of the normal in double.
            EXPECT_LT(glm::length(n - faceNormal(*m, f)), 1e-6f) << f;
            EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
            for (std::size_t k = 0; k < 3; ++k) {
                const glm::vec3 p(f32At(bytes, at + 12 + 12 * k), f32At(bytes, at + 16 + 12 * k),
                                  f32At(bytes, at + 20 + 12 * k));
                ASSERT_EQ(p, m->positions[m->indices[3 * f + k]]);
            }
            EXPECT_EQ(bytes[at + 48], 0);
            EXPECT_EQ(bytes[at + 49], 0);
        }
}

TEST(StlWriter, FacetNormalsFollowTheWindingAndAreUnit) {
    const Mesh m = torusMesh();
    for (std::size_t f = 0; f < m.triangleCount(); ++f) {
        const glm::vec3 n = faceNormal(m, f);
        EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
        // The torus's vertex normals point out; so do its faces.
        const glm::vec3 vn = m.normals[m.normalIndex(3 * f)];
        EXPECT_GT(glm::dot(n, vn), 0.5f) << f;
    }
}

/// A 3MF package read by lib3mf's reader (strict mode): the meshes' names,
/// types, vertices and triangles, the unit and the reader's warnings.
struct Read3mf {
    bool ok = false;
    std::string error;
    DWORD unit = 0;
    DWORD warnings = 0;
    struct Object {
        std::string name;
        DWORD type = 0;
        std::vector<glm::vec3> vertices;
        std::vector<std::array<std::uint32_t, 3>> triangles;
    };
    std::vector<Object> objects;
};

Read3mf readWithLib3mf(const std::string& bytes) {
    Read3mf r;
    NMR::PLib3MFModel* model = nullptr;
    if (NMR::lib3mf_createmodel(&model) != LIB3MF_OK) return r;
    NMR::PLib3MFModelReader* reader = nullptr;
    if (NMR::lib3mf_model_queryreader(model, "3mf", &reader) != LIB3MF_OK) {
        NMR::lib3mf_release(model);
        return r;
    }
    NMR::lib3mf_reader_setstrictmodeactive(reader, true);
    std::vector<BYTE> buffer(bytes.begin(), bytes.end());
    if (const auto rc = NMR::lib3mf_reader_readfrombuffer(reader, buffer.data(), buffer.size()); rc != LIB3MF_OK) {
        DWORD code = 0;
        LPCSTR message = nullptr;
        NMR::lib3mf_getlasterror(reader, &code, &message);
        r.error = "result " + std::to_string(rc) + ", error " + std::to_string(code) + ": " + (message ? message : "");
    } else {
        r.ok = true;
        NMR::lib3mf_reader_getwarningcount(reader, &r.warnings);
        NMR::lib3mf_model_getunit(model, &r.unit);
        NMR::PLib3MFModelResourceIterator* it = nullptr;
        NMR::lib3mf_model_getmeshobjects(model, &it);
        BOOL more = false;
        while (NMR::lib3mf_resourceiterator_movenext(it, &more) == LIB3MF_OK && more) {
            NMR::PLib3MFModelResource* object = nullptr;
            NMR::lib3mf_resourceiterator_getcurrent(it, &object);
            Read3mf::Object o;
            char name[256] = {};
            ULONG needed = 0;
            NMR::lib3mf_object_getnameutf8(object, name, sizeof name, &needed);
            o.name = name;
            NMR::lib3mf_object_gettype(object, &o.type);
            DWORD vertices = 0, triangles = 0;
            NMR::lib3mf_meshobject_getvertexcount(object, &vertices);
            NMR::lib3mf_meshobject_gettrianglecount(object, &triangles);
            std::vector<NMR::MODELMESHVERTEX> v(vertices);
            std::vector<NMR::MODELMESHTRIANGLE> t(triangles);
            if (vertices) NMR::lib3mf_meshobject_getvertices(object, v.data(), vertices, nullptr);
            if (triangles) NMR::lib3mf_meshobject_gettriangleindices(object, t.data(), triangles, nullptr);
            for (const auto& x : v) o.vertices.emplace_back(x.m_fPosition[0], x.m_fPosition[1], x.m_fPosition[2]);
            for (const auto& x : t) o.triangles.push_back({x.m_nIndices[0], x.m_nIndices[1], x.m_nIndices[2]});
            r.objects.push_back(std::move(o));
            NMR::lib3mf_release(object);
        }
        NMR::lib3mf_release(it);
    }
    NMR::lib3mf_release(reader);
    NMR::lib3mf_release(model);
    return r;
}

TEST(StlWriter, AsciiFollowsTheGrammarWithEveryCornerExact) {
    const Mesh a = creasedRevolutionMesh(), b = torusMesh();
    MeshFileOptions options;
    options.ascii = true;
    std::istringstream in(written(MeshFormat::Stl, {{"the goblet", &a}, {"torus", &b, true}}, options));
    std::string word;
    const auto expect = [&](const std::string& w) {
        in >> word;
        ASSERT_EQ(word, w);
    };
    const auto vec3 = [&]() {
        float x, y, z;
        in >> x >> y >> z;
        return glm::vec3(x, y, z);
    };
    const std::pair<const char*, const Mesh*> solids[] = {{"the_goblet", &a}, {"torus", &b}};
    for (const auto& [name, m] : solids) {
        expect("solid");
        expect(name);  // one word: readers take the rest of the line
        for (std::size_t f = 0; f < m->triangleCount(); ++f) {
            expect("facet");
            expect("normal");
            ASSERT_LT(glm::length(vec3() - faceNormal(*m, f)), 1e-6f);
            expect("outer");
            expect("loop");
            for (std::size_t k = 0; k < 3; ++k) {
                expect("vertex");
                ASSERT_EQ(vec3(), m->positions[m->indices[3 * f + k]]);
            }
            expect("endloop");
            expect("endfacet");
        }
        expect("endsolid");
        expect(name);
    }
    EXPECT_FALSE(in >> word);
}

TEST(StlWriter, TooManyTrianglesIsAnErrorNotAWrappedCount) {
    // 2^32 triangles cannot be counted in 32 bits: the meshes are not
    // built, only their index arrays claim the size (through many views
    // of one mesh).
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.indices.assign(3u << 20, 0);  // 2^20 triangles
    std::vector<NamedMesh> many(4096, NamedMesh{"m", &m});
    std::ostringstream out;
    std::string error;
    EXPECT_FALSE(writeMeshFile(out, MeshFormat::Stl, many, {}, error));
    EXPECT_NE(error.find("4294967296 triangles"), std::string::npos) << error;
    EXPECT_TRUE(out.str().empty());
}

// --- PLY ---

TEST(PlyWriter, HeaderFollowsTheGrammar) {
    const Mesh a = creasedRevolutionMesh();
    MeshFileOptions o;
    o.description = "made by a test";
    const std::string bytes = written(MeshFormat::Ply, {{"goblet", &a}}, o);
    const PerVertexMesh split = perVertexAttributes(a);
    const std::string header =
        "ply\nformat binary_little_endian 1.0\ncomment made by a test\n"
        "comment surface goblet: faces 0 to " +
        std::to_string(a.triangleCount()) + "\nelement vertex " + std::to_string(split.mesh.vertexCount()) +
        "\nproperty float x\nproperty float y\nproperty float z\n"
        "property float nx\nproperty float ny\nproperty float nz\n"
        "property float s\nproperty float t\nelement face " +
        std::to_string(a.triangleCount()) + "\nproperty list uchar uint vertex_indices\nend_header\n";
    ASSERT_EQ(bytes.substr(0, header.size()), header);
    const std::size_t V = split.mesh.vertexCount(), F = a.triangleCount();
    ASSERT_EQ(bytes.size(), header.size() + 32 * V + 13 * F);
    // Every vertex: its position, unit normal and uv; every face: 3, then
    // the corners, which land on the corners' positions and normals.
    for (std::size_t v = 0; v < V; ++v) {
        const std::size_t at = header.size() + 32 * v;
        EXPECT_EQ(glm::vec3(f32At(bytes, at), f32At(bytes, at + 4), f32At(bytes, at + 8)), split.mesh.positions[v]);
        const glm::vec3 n(f32At(bytes, at + 12), f32At(bytes, at + 16), f32At(bytes, at + 20));
        EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
    }
    for (std::size_t f = 0; f < F; ++f) {
        const std::size_t at = header.size() + 32 * V + 13 * f;
        ASSERT_EQ(bytes[at], 3);
        for (std::size_t k = 0; k < 3; ++k) {
            const std::uint32_t v = u32At(bytes, at + 1 + 4 * k);
            ASSERT_LT(v, V);
            const std::size_t c = 3 * f + k;
            EXPECT_EQ(split.mesh.positions[v], a.positions[a.indices[c]]);
            EXPECT_EQ(split.mesh.normals[v], a.normals[a.normalIndex(c)]);
            EXPECT_EQ(split.mesh.uvs[v], a.uvs[a.uvIndex(c)]);
        }
    }
}

TEST(PlyWriter, AsciiHoldsTheSameNumbers) {
    const Mesh a = torusMesh();
    MeshFileOptions o;
    o.ascii = true;
    const std::string text = written(MeshFormat::Ply, {{"torus", &a, true}}, o);
    std::istringstream in(text);
    std::string line;
    std::size_t vertices = 0, faces = 0;
    while (std::getline(in, line) && line != "end_header") {
        if (line.rfind("element vertex ", 0) == 0) vertices = std::stoul(line.substr(15));
        if (line.rfind("element face ", 0) == 0) faces = std::stoul(line.substr(13));
        if (line.rfind("format ", 0) == 0) {
            EXPECT_EQ(line, "format ascii 1.0");
        }
    }
    const PerVertexMesh split = perVertexAttributes(a);
    ASSERT_EQ(vertices, split.mesh.vertexCount());
    ASSERT_EQ(faces, a.triangleCount());
    for (std::size_t v = 0; v < vertices; ++v) {
        float x, y, z, nx, ny, nz, s, t;
        in >> x >> y >> z >> nx >> ny >> nz >> s >> t;
        ASSERT_EQ(glm::vec3(x, y, z), split.mesh.positions[v]);  // shortest round-trip text
        ASSERT_EQ(glm::vec2(s, t), split.mesh.uvs[v]);
    }
    for (std::size_t f = 0; f < faces; ++f) {
        int n;
        std::uint32_t i, j, k;
        in >> n >> i >> j >> k;
        ASSERT_EQ(n, 3);
        EXPECT_EQ((std::array<std::uint32_t, 3>{i, j, k}),
                  (std::array<std::uint32_t, 3>{split.mesh.indices[3 * f], split.mesh.indices[3 * f + 1],
                                                split.mesh.indices[3 * f + 2]}));
    }
}

// --- glTF ---

tinygltf::Model loadGltf(const std::string& bytes, bool binary) {
    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    std::string error, warning;
    const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &error, &warning,
                                                         reinterpret_cast<const unsigned char*>(bytes.data()),
                                                         static_cast<unsigned>(bytes.size()))
                           : loader.LoadASCIIFromString(&model, &error, &warning, bytes.data(),
                                                        static_cast<unsigned>(bytes.size()), "");
    EXPECT_TRUE(ok) << error;
    EXPECT_EQ(warning, "");
    return model;
}

template <class T>
const T* accessorData(const tinygltf::Model& model, int accessor) {
    const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(accessor)];
    const tinygltf::BufferView& v = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
    return reinterpret_cast<const T*>(model.buffers[static_cast<std::size_t>(v.buffer)].data.data() + v.byteOffset +
                                      a.byteOffset);
}

TEST(GltfWriter, NodesMeshesAndAccessorsHoldEachSurface) {
    const Mesh a = creasedRevolutionMesh(), b = torusMesh();
    for (const bool binary : {true, false}) {
        SCOPED_TRACE(binary ? "glb" : "gltf");
        const std::string bytes =
            written(binary ? MeshFormat::Glb : MeshFormat::Gltf, {{"goblet", &a}, {"torus", &b, true}});
        if (binary) {
            EXPECT_EQ(bytes.substr(0, 4), "glTF");
            EXPECT_EQ(u32At(bytes, 4), 2u);
            EXPECT_EQ(u32At(bytes, 8), bytes.size());
        } else {
            EXPECT_NE(bytes.find("data:application/octet-stream;base64,"), std::string::npos);
        }
        const tinygltf::Model model = loadGltf(bytes, binary);
        ASSERT_EQ(model.nodes.size(), 2u);
        ASSERT_EQ(model.meshes.size(), 2u);
        ASSERT_EQ(model.materials.size(), 2u);
        EXPECT_EQ(model.asset.version, "2.0");
        const Mesh* meshes[] = {&a, &b};
        const char* names[] = {"goblet", "torus"};
        for (std::size_t k = 0; k < 2; ++k) {
            EXPECT_EQ(model.nodes[k].name, names[k]);
            const tinygltf::Primitive& p = model.meshes[static_cast<std::size_t>(model.nodes[k].mesh)].primitives[0];
            EXPECT_EQ(p.mode, TINYGLTF_MODE_TRIANGLES);
            // An open surface is seen from both sides; a closed one from outside.
            EXPECT_EQ(model.materials[static_cast<std::size_t>(p.material)].doubleSided, k == 0);
            const Mesh& m = *meshes[k];
            const tinygltf::Accessor& position = model.accessors[static_cast<std::size_t>(p.attributes.at("POSITION"))];
            const tinygltf::Accessor& index = model.accessors[static_cast<std::size_t>(p.indices)];
            ASSERT_EQ(index.count, 3 * m.triangleCount());
            EXPECT_EQ(index.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
            const glm::vec3* pos = accessorData<glm::vec3>(model, p.attributes.at("POSITION"));
            const glm::vec3* nrm = accessorData<glm::vec3>(model, p.attributes.at("NORMAL"));
            const glm::vec2* uv = accessorData<glm::vec2>(model, p.attributes.at("TEXCOORD_0"));
            const std::uint32_t* idx = accessorData<std::uint32_t>(model, p.indices);
            glm::vec3 lo(1e30f), hi(-1e30f);
            for (std::size_t v = 0; v < position.count; ++v) lo = glm::min(lo, pos[v]), hi = glm::max(hi, pos[v]);
            EXPECT_EQ(position.minValues, (std::vector<double>{lo.x, lo.y, lo.z}));
            EXPECT_EQ(position.maxValues, (std::vector<double>{hi.x, hi.y, hi.z}));
            for (std::size_t c = 0; c < index.count; ++c) {
                const std::uint32_t v = idx[c];
                ASSERT_LT(v, position.count);
                ASSERT_EQ(pos[v], m.positions[m.indices[c]]);
                ASSERT_EQ(nrm[v], m.normals[m.normalIndex(c)]);
                // glTF's v runs down the texture.
                ASSERT_EQ(uv[v], glm::vec2(m.uvs[m.uvIndex(c)].x, 1.0f - m.uvs[m.uvIndex(c)].y));
            }
        }
    }
}

TEST(GltfWriter, ABufferBesideHoldsTheBytesOfTheGlbChunk) {
    const Mesh a = creasedRevolutionMesh(), b = torusMesh();
    const std::vector<NamedMesh> meshes = {{"goblet", &a}, {"torus", &b, true}};
    std::ostringstream text, buffer;
    std::string error;
    ASSERT_TRUE(writeGltf(text, meshes, false, {}, error, {"two%20surfaces.bin"})) << error;
    ASSERT_TRUE(writeGltfBuffer(buffer, meshes, error)) << error;
    EXPECT_NE(text.str().find("\"uri\":\"two%20surfaces.bin\""), std::string::npos);
    EXPECT_EQ(text.str().find("base64"), std::string::npos);
    // The GLB's BIN chunk is the same buffer.
    const std::string glb = written(MeshFormat::Glb, meshes);
    const std::uint32_t jsonLength = u32At(glb, 12);
    const std::size_t bin = 20 + jsonLength;
    ASSERT_EQ(u32At(glb, bin), buffer.str().size());
    EXPECT_EQ(glb.substr(bin + 8), buffer.str());
    // tinygltf finds and reads it beside the .gltf.
    const std::string dir = makeTempDir();
    writeFile(dir, "two surfaces.bin", buffer.str());
    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    std::string warning;
    ASSERT_TRUE(loader.LoadASCIIFromString(&model, &error, &warning, text.str().data(),
                                           static_cast<unsigned>(text.str().size()), dir))
        << error;
    EXPECT_EQ(model.buffers[0].data.size(), buffer.str().size());
}

// --- 3MF ---

TEST(ThreeMfWriter, Lib3mfReadsBackObjectsNamesTypesAndUnit) {
    const Mesh a = creasedRevolutionMesh(), b = torusMesh();
    MeshFileOptions o;
    o.unit = LengthUnit::Inch;
    const std::string bytes = written(MeshFormat::ThreeMf, {{"goblet", &a}, {"torus", &b, true}}, o);
    EXPECT_EQ(bytes.substr(0, 2), "PK");  // a zip package
    const Read3mf r = readWithLib3mf(bytes);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.warnings, 0u);
    EXPECT_EQ(r.unit, DWORD(NMR::MODELUNIT_INCH));
    ASSERT_EQ(r.objects.size(), 2u);
    EXPECT_EQ(r.objects[0].name, "goblet");
    EXPECT_EQ(r.objects[0].type, DWORD(NMR::MODELOBJECTTYPE_SURFACE));
    EXPECT_EQ(r.objects[1].name, "torus");
    EXPECT_EQ(r.objects[1].type, DWORD(NMR::MODELOBJECTTYPE_MODEL));
    const Mesh* meshes[] = {&a, &b};
    for (std::size_t k = 0; k < 2; ++k) {
        const Mesh& m = *meshes[k];
        // The welded positions: 3MF indexes vertices only. lib3mf writes
        // 6 decimals (a micron in a metre), rounded to the nearest: within
        // half of the last decimal, and of a float's rounding beyond it.
        ASSERT_EQ(r.objects[k].vertices.size(), m.positions.size());
        double sum = 0.0;
        for (std::size_t v = 0; v < m.positions.size(); ++v)
            for (int c = 0; c < 3; ++c) {
                const double x = m.positions[v][c], error = double(r.objects[k].vertices[v][c]) - x;
                ASSERT_LE(std::abs(error), 0.5e-6 + 2e-7 * std::abs(x)) << x;
                sum += x >= 0 ? error : -error;
            }
        // Rounded, not cut: a cut would move the coordinates towards the
        // origin by 5e-7 on average; what is left is lib3mf's float
        // arithmetic (1.1e-7 here).
        EXPECT_LT(std::abs(sum) / (3.0 * double(m.positions.size())), 2e-7);
        ASSERT_EQ(r.objects[k].triangles.size(), m.triangleCount());
        for (std::size_t f = 0; f < m.triangleCount(); ++f)
            for (std::size_t c = 0; c < 3; ++c) ASSERT_EQ(r.objects[k].triangles[f][c], m.indices[3 * f + c]);
    }
}

TEST(ThreeMfWriter, TheSameMeshesGiveTheSameBytes) {
    const Mesh a = torusMesh();
    EXPECT_EQ(written(MeshFormat::ThreeMf, {{"torus", &a, true}}), written(MeshFormat::ThreeMf, {{"torus", &a, true}}));
}

// --- choosing a format ---

TEST(MeshFormat, ExtensionsAndNamesPickFormatsInAnyCase) {
    EXPECT_EQ(meshFormatOfPath("a/b/vase.stl"), MeshFormat::Stl);
    EXPECT_EQ(meshFormatOfPath("VASE.GLB"), MeshFormat::Glb);
    EXPECT_EQ(meshFormatOfPath("x.gltf"), MeshFormat::Gltf);
    EXPECT_EQ(meshFormatOfPath("x.3mf"), MeshFormat::ThreeMf);
    EXPECT_EQ(meshFormatOfPath("x.Ply"), MeshFormat::Ply);
    EXPECT_EQ(meshFormatOfPath("x.obj"), MeshFormat::Obj);
    EXPECT_EQ(meshFormatOfPath("x.jpg"), std::nullopt);
    EXPECT_EQ(meshFormatOfPath("dir.stl/name"), std::nullopt);
    EXPECT_EQ(meshFormatOfPath(".stl"), std::nullopt);
    EXPECT_EQ(extensionOf("dir.v2/model"), "");
    EXPECT_EQ(extensionOf("model.tar.gz"), "gz");
    EXPECT_EQ(meshFormatNamed("3MF"), MeshFormat::ThreeMf);
    EXPECT_EQ(meshFormatNamed("stla"), std::nullopt);
    EXPECT_EQ(meshFormatOfPath("part.STP"), MeshFormat::Step);
    EXPECT_EQ(meshFormatOfPath("part.step"), MeshFormat::Step);
    EXPECT_EQ(meshFormatOfPath("part.igs"), MeshFormat::Iges);
    EXPECT_EQ(meshFormatOfPath("part.IGES"), MeshFormat::Iges);
    EXPECT_EQ(writtenExtension(MeshFormat::Step), "step");
    EXPECT_EQ(writtenExtension(MeshFormat::Iges), "igs");
    EXPECT_TRUE(infoOf(MeshFormat::Step).exact);
    EXPECT_FALSE(infoOf(MeshFormat::Glb).exact);
    EXPECT_EQ(meshExtensionList(), ".obj, .stl, .ply, .glb, .gltf, .3mf, .step, .stp, .igs, .iges");
    for (const MeshFormatInfo& f : meshFormats()) {
        EXPECT_EQ(meshFormatNamed(f.name), f.format);
        EXPECT_EQ(&infoOf(f.format), &f);
    }
}

}  // namespace
}  // namespace swept::test
