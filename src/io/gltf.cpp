#include "swept/io/gltf.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include <tiny_gltf.h>
#include <glm/common.hpp>

#include "swept/io/printable.h"
#include "swept/mesh/mesh_export.h"
#include "swept/version.h"

namespace swept {

namespace {

constexpr int kArrayBuffer = 34962;         // TINYGLTF_TARGET_ARRAY_BUFFER
constexpr int kElementArrayBuffer = 34963;  // TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER
constexpr int kFloat = 5126;                // TINYGLTF_COMPONENT_TYPE_FLOAT
constexpr int kUnsignedInt = 5125;          // TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT
constexpr int kTriangles = 4;               // TINYGLTF_MODE_TRIANGLES

/// The surfaces' colours, one after another (the renderer's light grey
/// first), opaque.
constexpr std::array<std::array<double, 4>, 6> kColours{{
    {0.80, 0.80, 0.78, 1.0},
    {0.85, 0.55, 0.30, 1.0},
    {0.35, 0.55, 0.80, 1.0},
    {0.45, 0.70, 0.40, 1.0},
    {0.75, 0.40, 0.55, 1.0},
    {0.80, 0.72, 0.35, 1.0},
}};

/// Appends `bytes` to the buffer as a view (4-byte aligned); its index.
int addView(tinygltf::Model& model, const void* bytes, std::size_t size, int target) {
    std::vector<unsigned char>& data = model.buffers[0].data;
    data.resize((data.size() + 3) & ~std::size_t{3}, 0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = size;
    view.target = target;
    const auto* p = static_cast<const unsigned char*>(bytes);
    data.insert(data.end(), p, p + size);
    model.bufferViews.push_back(std::move(view));
    return static_cast<int>(model.bufferViews.size() - 1);
}

int addAccessor(tinygltf::Model& model, int view, int componentType, int type, std::size_t count) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = componentType;
    a.type = type;
    a.count = count;
    model.accessors.push_back(std::move(a));
    return static_cast<int>(model.accessors.size() - 1);
}

}  // namespace

bool writeGltf(std::ostream& out, Span<const NamedMesh> meshes, bool binary, const MeshFileOptions& options,
               std::string& error) {
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = std::string("swept ") + kVersionString;
    if (!options.description.empty())  // where it comes from, in the asset's extras
        model.asset.extras = tinygltf::Value(tinygltf::Value::Object{{"source", tinygltf::Value(options.description)}});
    model.buffers.resize(1);
    tinygltf::Scene scene;
    for (std::size_t k = 0; k < meshes.size(); ++k) {
        const PerVertexMesh split = perVertexAttributes(*meshes[k].mesh);
        const Mesh& m = split.mesh;
        const std::string name = printableText(meshes[k].name);
        tinygltf::Node node;
        node.name = name;
        if (m.triangleCount() > 0) {
            if (model.buffers[0].data.size() > std::numeric_limits<std::uint32_t>::max() - m.byteSize()) {
                error = "the meshes need more than the 4 GiB a glTF buffer can hold";
                return false;
            }
            tinygltf::Primitive primitive;
            primitive.mode = kTriangles;
            // POSITION with its bounds, as the specification asks.
            glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
            for (const glm::vec3& p : m.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
            const int position = addAccessor(
                model, addView(model, m.positions.data(), m.positions.size() * sizeof(glm::vec3), kArrayBuffer), kFloat,
                TINYGLTF_TYPE_VEC3, m.positions.size());
            model.accessors[position].minValues = {lo.x, lo.y, lo.z};
            model.accessors[position].maxValues = {hi.x, hi.y, hi.z};
            primitive.attributes["POSITION"] = position;
            if (m.normals.size() == m.positions.size())
                primitive.attributes["NORMAL"] = addAccessor(
                    model, addView(model, m.normals.data(), m.normals.size() * sizeof(glm::vec3), kArrayBuffer), kFloat,
                    TINYGLTF_TYPE_VEC3, m.normals.size());
            if (m.uvs.size() == m.positions.size()) {
                // glTF's v runs down the image, OBJ's (and swept's) up it.
                std::vector<glm::vec2> uv(m.uvs.size());
                for (std::size_t v = 0; v < uv.size(); ++v) uv[v] = glm::vec2(m.uvs[v].x, 1.0f - m.uvs[v].y);
                primitive.attributes["TEXCOORD_0"] =
                    addAccessor(model, addView(model, uv.data(), uv.size() * sizeof(glm::vec2), kArrayBuffer), kFloat,
                                TINYGLTF_TYPE_VEC2, uv.size());
            }
            primitive.indices = addAccessor(
                model, addView(model, m.indices.data(), m.indices.size() * sizeof(std::uint32_t), kElementArrayBuffer),
                kUnsignedInt, TINYGLTF_TYPE_SCALAR, m.indices.size());
            // A default material of its own: an open surface shows both sides.
            tinygltf::Material material;
            material.name = name;
            const std::array<double, 4>& colour = kColours[k % kColours.size()];
            material.pbrMetallicRoughness.baseColorFactor.assign(colour.begin(), colour.end());
            material.pbrMetallicRoughness.metallicFactor = 0.0;
            material.pbrMetallicRoughness.roughnessFactor = 0.6;
            material.doubleSided = !meshes[k].closed;
            model.materials.push_back(std::move(material));
            primitive.material = static_cast<int>(model.materials.size() - 1);

            tinygltf::Mesh mesh;
            mesh.name = name;
            mesh.primitives.push_back(std::move(primitive));
            model.meshes.push_back(std::move(mesh));
            node.mesh = static_cast<int>(model.meshes.size() - 1);
        }
        model.nodes.push_back(std::move(node));
        scene.nodes.push_back(static_cast<int>(model.nodes.size() - 1));
    }
    if (model.buffers[0].data.empty()) model.buffers.clear();  // a buffer holds at least one byte
    model.scenes.push_back(std::move(scene));
    model.defaultScene = 0;

    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, out, false, binary) || !out.flush()) {
        error = "the stream failed";
        return false;
    }
    return true;
}

}  // namespace swept
