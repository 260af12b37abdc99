#include "runtime/geometry/MeshImport.h"

#include "runtime/io/File.h"

#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <regex>

#include "runtime/core/Text.h"
#include <glm/gtc/matrix_transform.hpp>

namespace kage::geometry {

namespace {

/** Reads external files for tinygltf: no shell expansion, no leaving the folder, size-capped. */
struct GltfFiles {
    static bool exists(const std::string& path, void*) {
        std::error_code ec;
        return std::filesystem::is_regular_file(path, ec);
    }
    static std::string expand(const std::string& path, void*) {
        return path;
    } // the default runs wordexp
    static bool read(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                     void* baseDir) {
        std::filesystem::path base(*static_cast<std::string*>(baseDir));
        std::filesystem::path relative = base.empty()
                                             ? std::filesystem::path(path)
                                             : std::filesystem::path(path).lexically_relative(base);
        bool escapes = relative.empty() || relative.is_absolute();
        for (const auto& part : relative)
            if (part == "..") escapes = true;
        if (escapes) {
            if (err) *err += "external file `" + path + "` is outside the glTF's folder\n";
            return false;
        }
        std::string error;
        auto bytes = io::readTextFile(path, kMaxMeshFileBytes, &error);
        if (!bytes) {
            if (err) *err += path + ": " + error + "\n";
            return false;
        }
        out->assign(bytes->begin(), bytes->end());
        return true;
    }
    static bool write(std::string* err, const std::string&, const std::vector<unsigned char>&,
                      void*) {
        if (err) *err += "writing is not allowed while importing\n";
        return false;
    }
};

/** Keeps images undecoded: Kage only needs their names here, the renderer loads textures itself. */
bool keepImageUndecoded(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                        const unsigned char*, int, void*) {
    return true;
}

class GltfReader {
public:
    GltfReader(const tinygltf::Model& model, const std::string& file, core::Diagnostics& d)
        : m_gltf(model), m_file(file), m_d(d) {}

    std::optional<ImportedModel> read() {
        readMaterials();
        for (std::size_t m = 0; m < m_gltf.meshes.size() && ok(); ++m)
            readMesh(static_cast<int>(m));
        if (ok()) readNodes();
        if (ok()) readSkins();
        if (ok()) readAnimations();
        if (ok()) checkJoints();
        if (!ok()) return std::nullopt;
        return std::move(m_out);
    }

private:
    bool ok() const { return m_errors == 0; }
    void error(const std::string& where, const std::string& message) {
        m_d.error({m_file, 0, 0}, where + ": " + message);
        ++m_errors;
    }

    /** Element count of an accessor type (SCALAR 1 ... MAT4 16). */
    static int componentsOf(int type) {
        switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return 1;
        case TINYGLTF_TYPE_VEC2:
            return 2;
        case TINYGLTF_TYPE_VEC3:
            return 3;
        case TINYGLTF_TYPE_VEC4:
            return 4;
        case TINYGLTF_TYPE_MAT2:
            return 4;
        case TINYGLTF_TYPE_MAT3:
            return 9;
        case TINYGLTF_TYPE_MAT4:
            return 16;
        default:
            return 0;
        }
    }
    static int bytesOf(int componentType) {
        switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return 2;
        case TINYGLTF_COMPONENT_TYPE_INT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return 4;
        default:
            return 0;
        }
    }

    /** Checked view of an accessor's bytes; null after reporting why it cannot be read. */
    struct View {
        const unsigned char* data = nullptr;
        std::size_t count = 0, stride = 0;
        int components = 0, componentType = 0;
        bool normalized = false;
    };
    std::optional<View> view(int index, const std::string& where,
                             std::initializer_list<int> allowedComponents) {
        if (index < 0 || index >= static_cast<int>(m_gltf.accessors.size())) {
            error(where, "accessor " + std::to_string(index) + " does not exist");
            return std::nullopt;
        }
        const tinygltf::Accessor& a = m_gltf.accessors[index];
        std::string at = where + " (accessor " + std::to_string(index) + ")";
        View v;
        v.components = componentsOf(a.type);
        v.componentType = a.componentType;
        v.count = a.count;
        v.normalized = a.normalized;
        int componentBytes = bytesOf(a.componentType);
        if (v.components == 0 || componentBytes == 0) {
            error(at, "unknown accessor type or component type");
            return std::nullopt;
        }
        if (std::find(allowedComponents.begin(), allowedComponents.end(), v.components) ==
            allowedComponents.end()) {
            error(at, "has " + std::to_string(v.components) +
                          " components per element, which this attribute cannot use");
            return std::nullopt;
        }
        if (a.sparse.isSparse) {
            error(at, "sparse accessors are not supported");
            return std::nullopt;
        }
        if (a.bufferView < 0) {
            error(at, "has no buffer view (all-zero accessors are not supported)");
            return std::nullopt;
        }
        if (a.bufferView >= static_cast<int>(m_gltf.bufferViews.size())) {
            error(at, "buffer view " + std::to_string(a.bufferView) + " does not exist");
            return std::nullopt;
        }
        const tinygltf::BufferView& bv = m_gltf.bufferViews[a.bufferView];
        if (bv.buffer < 0 || bv.buffer >= static_cast<int>(m_gltf.buffers.size())) {
            error(at, "buffer " + std::to_string(bv.buffer) + " does not exist");
            return std::nullopt;
        }
        const std::vector<unsigned char>& buffer = m_gltf.buffers[bv.buffer].data;
        std::size_t element = static_cast<std::size_t>(v.components) * componentBytes;
        v.stride = bv.byteStride ? bv.byteStride : element;
        if (v.stride < element) {
            error(at,
                  "byte stride " + std::to_string(bv.byteStride) + " is smaller than an element");
            return std::nullopt;
        }
        if (bv.byteOffset > buffer.size() || bv.byteLength > buffer.size() ||
            a.byteOffset > buffer.size()) {
            error(at, "offsets or lengths beyond the end of its buffer (" +
                          std::to_string(buffer.size()) + " bytes)");
            return std::nullopt;
        }
        // Every term is now at most the buffer size, so these sums cannot wrap.
        unsigned long long viewEnd = static_cast<unsigned long long>(bv.byteOffset) + bv.byteLength;
        unsigned long long start = static_cast<unsigned long long>(bv.byteOffset) + a.byteOffset;
        unsigned long long need =
            v.count == 0 ? 0 : (static_cast<unsigned long long>(v.count) - 1) * v.stride + element;
        if (viewEnd > buffer.size() || start + need > viewEnd || v.count > buffer.size()) {
            error(at, "reads past the end of its buffer (" + std::to_string(v.count) +
                          " elements, buffer of " + std::to_string(buffer.size()) + " bytes)");
            return std::nullopt;
        }
        v.data = buffer.data() + start;
        return v;
    }

    static float component(const View& v, std::size_t i, int c) {
        const unsigned char* p =
            v.data + i * v.stride + static_cast<std::size_t>(c) * bytesOf(v.componentType);
        switch (v.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float f;
            std::memcpy(&f, p, 4);
            return f;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return v.normalized ? p[0] / 255.0f : p[0];
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            float x = static_cast<signed char>(p[0]);
            return v.normalized ? std::max(x / 127.0f, -1.0f) : x;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t s;
            std::memcpy(&s, p, 2);
            return v.normalized ? s / 65535.0f : s;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t s;
            std::memcpy(&s, p, 2);
            return v.normalized ? std::max(s / 32767.0f, -1.0f) : s;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            std::uint32_t u;
            std::memcpy(&u, p, 4);
            return static_cast<float>(u);
        }
        default:
            return 0;
        }
    }
    static std::uint32_t integer(const View& v, std::size_t i, int c) {
        const unsigned char* p =
            v.data + i * v.stride + static_cast<std::size_t>(c) * bytesOf(v.componentType);
        switch (v.componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return p[0];
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t s;
            std::memcpy(&s, p, 2);
            return s;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            std::uint32_t u;
            std::memcpy(&u, p, 4);
            return u;
        }
        default:
            return 0xffffffffu;
        }
    }

    template <int N>
    bool readVectors(int accessor, const std::string& where, std::size_t expectedCount,
                     std::vector<glm::vec<N, float>>& out,
                     std::initializer_list<int> allowed = {N}) {
        std::optional<View> v = view(accessor, where, allowed);
        if (!v) return false;
        if (expectedCount != 0 && v->count != expectedCount) {
            error(where, "has " + std::to_string(v->count) + " elements, POSITION has " +
                             std::to_string(expectedCount));
            return false;
        }
        out.resize(v->count);
        for (std::size_t i = 0; i < v->count; ++i) {
            glm::vec<N, float> x(N == 4 ? 1.0f : 0.0f); // a vec3 colour gets alpha 1
            for (int c = 0; c < std::min(N, v->components); ++c)
                x[c] = component(*v, i, c);
            for (int c = 0; c < N; ++c)
                if (!std::isfinite(x[c])) {
                    error(where, "element " + std::to_string(i) + " is not finite");
                    return false;
                }
            out[i] = x;
        }
        return true;
    }

    std::string imageName(int textureIndex) const {
        if (textureIndex < 0 || textureIndex >= static_cast<int>(m_gltf.textures.size())) return {};
        int source = m_gltf.textures[textureIndex].source;
        if (source < 0 || source >= static_cast<int>(m_gltf.images.size())) return {};
        const tinygltf::Image& image = m_gltf.images[source];
        if (!image.uri.empty() && image.uri.rfind("data:", 0) != 0) return image.uri;
        return image.name.empty() ? "image" + std::to_string(source) : image.name;
    }

    void readMaterials() {
        for (std::size_t i = 0; i < m_gltf.materials.size(); ++i) {
            const tinygltf::Material& m = m_gltf.materials[i];
            ImportedMaterial out;
            out.name = m.name.empty() ? "material" + std::to_string(i) : m.name;
            const auto& pbr = m.pbrMetallicRoughness;
            for (int c = 0; c < 4 && c < static_cast<int>(pbr.baseColorFactor.size()); ++c)
                out.baseColorFactor[c] = static_cast<float>(pbr.baseColorFactor[c]);
            out.metallicFactor = static_cast<float>(pbr.metallicFactor);
            out.roughnessFactor = static_cast<float>(pbr.roughnessFactor);
            out.baseColorTexture = imageName(pbr.baseColorTexture.index);
            out.metallicRoughnessTexture = imageName(pbr.metallicRoughnessTexture.index);
            out.normalTexture = imageName(m.normalTexture.index);
            out.occlusionTexture = imageName(m.occlusionTexture.index);
            out.emissiveTexture = imageName(m.emissiveTexture.index);
            m_out.materials.push_back(std::move(out));
        }
    }

    void readMesh(int meshIndex) {
        const tinygltf::Mesh& gm = m_gltf.meshes[meshIndex];
        std::string meshName = gm.name.empty() ? "mesh" + std::to_string(meshIndex) : gm.name;
        Mesh mesh;
        std::vector<FaceOrigin> origins; // each triangle's primitive, for located messages
        auto noTriangles = [&](std::size_t p) {
            if (!m_out.noTrianglesAt.known())
                m_out.noTrianglesAt = {0, 0, static_cast<int>(p), meshIndex};
        };
        for (std::size_t p = 0; p < gm.primitives.size() && ok(); ++p) {
            const tinygltf::Primitive& prim = gm.primitives[p];
            std::string where =
                "meshes[" + std::to_string(meshIndex) + "].primitives[" + std::to_string(p) + "]";
            if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
                prim.mode != TINYGLTF_MODE_TRIANGLE_FAN && prim.mode != -1) {
                m_d.warning({m_file, 0, 0}, where + ": points and lines are skipped");
                noTriangles(p);
                continue;
            }
            auto attribute = [&](const char* name) {
                auto it = prim.attributes.find(name);
                return it == prim.attributes.end() ? -1 : it->second;
            };
            Mesh part;
            int position = attribute("POSITION");
            if (position < 0) {
                error(where, "has no POSITION attribute");
                return;
            }
            if (!readVectors<3>(position, where + ".POSITION", 0, part.positions)) return;
            const std::size_t n = part.positions.size();
            if (int a = attribute("NORMAL");
                a >= 0 && !readVectors<3>(a, where + ".NORMAL", n, part.normals))
                return;
            if (int a = attribute("TANGENT");
                a >= 0 && !readVectors<4>(a, where + ".TANGENT", n, part.tangents))
                return;
            if (int a = attribute("TEXCOORD_0");
                a >= 0 && !readVectors<2>(a, where + ".TEXCOORD_0", n, part.uv0))
                return;
            if (int a = attribute("TEXCOORD_1");
                a >= 0 && !readVectors<2>(a, where + ".TEXCOORD_1", n, part.uv1))
                return;
            if (int a = attribute("COLOR_0");
                a >= 0 && !readVectors<4>(a, where + ".COLOR_0", n, part.colors, {3, 4}))
                return;
            if (int a = attribute("WEIGHTS_0");
                a >= 0 && !readVectors<4>(a, where + ".WEIGHTS_0", n, part.skinWeights))
                return;
            if (int a = attribute("JOINTS_0"); a >= 0) {
                std::optional<View> v = view(a, where + ".JOINTS_0", {4});
                if (!v) return;
                if (v->count != n || (v->componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                                      v->componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)) {
                    error(where + ".JOINTS_0", "must be unsigned byte or short, one per vertex");
                    return;
                }
                part.skinJoints.resize(n);
                for (std::size_t i = 0; i < n; ++i)
                    for (int c = 0; c < 4; ++c)
                        part.skinJoints[i][c] = static_cast<std::uint16_t>(integer(*v, i, c));
            }
            if (!part.skinJoints.empty() && part.skinWeights.empty())
                part.skinWeights.assign(n, glm::vec4(1, 0, 0, 0));
            if (part.skinJoints.empty() && !part.skinWeights.empty())
                part.skinJoints.assign(n, glm::u16vec4(0));

            std::vector<std::uint32_t> indices;
            if (prim.indices >= 0) {
                std::optional<View> v = view(prim.indices, where + ".indices", {1});
                if (!v) return;
                if (v->componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                    v->componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                    v->componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
                    error(where + ".indices", "must be unsigned byte, short or int");
                    return;
                }
                indices.resize(v->count);
                for (std::size_t i = 0; i < v->count; ++i) {
                    indices[i] = integer(*v, i, 0);
                    if (indices[i] >= n) {
                        error(where + ".indices", "index " + std::to_string(indices[i]) + " at " +
                                                      std::to_string(i) + " is out of range (" +
                                                      std::to_string(n) + " vertices)");
                        return;
                    }
                }
            } else {
                indices.resize(n);
                for (std::size_t i = 0; i < n; ++i)
                    indices[i] = static_cast<std::uint32_t>(i);
            }
            std::string material;
            if (prim.material >= 0) {
                if (prim.material >= static_cast<int>(m_out.materials.size())) {
                    error(where, "material " + std::to_string(prim.material) + " does not exist");
                    return;
                }
                material = m_out.materials[prim.material].name;
            }
            part.submeshes.push_back({meshName, material});
            auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
                if (a != b && b != c && c != a) part.addTriangle(a, b, c, 0);
            };
            if (prim.mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
                for (std::size_t i = 2; i < indices.size(); ++i)
                    if (i % 2 == 0)
                        add(indices[i - 2], indices[i - 1], indices[i]);
                    else
                        add(indices[i - 1], indices[i - 2], indices[i]);
            } else if (prim.mode == TINYGLTF_MODE_TRIANGLE_FAN) {
                for (std::size_t i = 2; i < indices.size(); ++i)
                    add(indices[0], indices[i - 1], indices[i]);
            } else {
                if (indices.size() % 3 != 0) {
                    error(where, std::to_string(indices.size()) +
                                     " indices is not a whole number of triangles");
                    return;
                }
                for (std::size_t i = 0; i + 2 < indices.size(); i += 3)
                    part.addTriangle(indices[i], indices[i + 1], indices[i + 2], 0);
            }
            if (part.normals.empty()) part.computeNormals();
            if (part.triangleCount() == 0) noTriangles(p);
            origins.insert(origins.end(), part.triangleCount(),
                           FaceOrigin{0, 0, static_cast<int>(p), meshIndex});
            mesh.append(part);
        }
        if (mesh.submeshes.empty()) mesh.submeshes.push_back({meshName, ""});
        m_out.triangleOrigins.push_back(std::move(origins));
        m_out.meshes.push_back(std::move(mesh));
        m_out.meshNames.push_back(meshName);
    }

    void readNodes() {
        const std::size_t count = m_gltf.nodes.size();
        m_out.nodes.resize(count);
        for (std::size_t i = 0; i < count; ++i) {
            const tinygltf::Node& g = m_gltf.nodes[i];
            ImportedNode& n = m_out.nodes[i];
            std::string where = "nodes[" + std::to_string(i) + "]";
            n.name = g.name.empty() ? "node" + std::to_string(i) : g.name;
            if (g.mesh >= static_cast<int>(m_gltf.meshes.size()) ||
                g.skin >= static_cast<int>(m_gltf.skins.size())) {
                error(where, "refers to a mesh or skin that does not exist");
                return;
            }
            n.mesh = g.mesh;
            n.skin = g.skin;
            if (g.matrix.size() == 16) {
                for (int k = 0; k < 16; ++k)
                    glm::value_ptr(n.local)[k] = static_cast<float>(g.matrix[k]);
                n.translation = glm::vec3(n.local[3]);
                n.scale = {glm::length(glm::vec3(n.local[0])), glm::length(glm::vec3(n.local[1])),
                           glm::length(glm::vec3(n.local[2]))};
                glm::mat3 rotation(glm::vec3(n.local[0]) / (n.scale.x > 0 ? n.scale.x : 1),
                                   glm::vec3(n.local[1]) / (n.scale.y > 0 ? n.scale.y : 1),
                                   glm::vec3(n.local[2]) / (n.scale.z > 0 ? n.scale.z : 1));
                n.rotation = glm::quat_cast(rotation);
            } else {
                if (g.translation.size() == 3)
                    n.translation = {g.translation[0], g.translation[1], g.translation[2]};
                if (g.rotation.size() == 4)
                    n.rotation = glm::quat(
                        static_cast<float>(g.rotation[3]), static_cast<float>(g.rotation[0]),
                        static_cast<float>(g.rotation[1]), static_cast<float>(g.rotation[2]));
                if (g.scale.size() == 3) n.scale = {g.scale[0], g.scale[1], g.scale[2]};
                n.local = glm::translate(glm::mat4(1.0f), n.translation) *
                          glm::mat4_cast(n.rotation) * glm::scale(glm::mat4(1.0f), n.scale);
            }
            for (int c : g.children) {
                if (c < 0 || c >= static_cast<int>(count) || c == static_cast<int>(i)) {
                    error(where, "child " + std::to_string(c) + " does not exist");
                    return;
                }
                if (m_out.nodes[c].parent >= 0) {
                    error(where, "node " + std::to_string(c) + " has two parents");
                    return;
                }
                m_out.nodes[c].parent = static_cast<int>(i);
                n.children.push_back(c);
            }
        }
        // Roots: the default scene's nodes, else every parentless node. Then world matrices
        // top-down; a cycle leaves nodes unvisited, which is an error.
        int sceneIndex =
            m_gltf.defaultScene >= 0 ? m_gltf.defaultScene : (m_gltf.scenes.empty() ? -1 : 0);
        if (sceneIndex >= static_cast<int>(m_gltf.scenes.size())) {
            error("scene", "default scene " + std::to_string(sceneIndex) + " does not exist");
            return;
        }
        std::vector<int> roots;
        if (sceneIndex >= 0) {
            for (int r : m_gltf.scenes[sceneIndex].nodes) {
                if (r < 0 || r >= static_cast<int>(count) || m_out.nodes[r].parent >= 0) {
                    error("scenes[" + std::to_string(sceneIndex) + "]",
                          "root node " + std::to_string(r) + " does not exist or has a parent");
                    return;
                }
                roots.push_back(r);
            }
        } else {
            for (std::size_t i = 0; i < count; ++i)
                if (m_out.nodes[i].parent < 0) roots.push_back(static_cast<int>(i));
        }
        m_out.rootNodes = roots;
        std::vector<char> visited(count, 0);
        std::vector<int> stack(roots.rbegin(), roots.rend());
        for (int r : roots)
            m_out.nodes[r].world = m_out.nodes[r].local;
        while (!stack.empty()) {
            int i = stack.back();
            stack.pop_back();
            if (visited[i]) continue;
            visited[i] = 1;
            for (int c : m_out.nodes[i].children) {
                m_out.nodes[c].world = m_out.nodes[i].world * m_out.nodes[c].local;
                stack.push_back(c);
            }
        }
        // Nodes outside the shown scene (or in a parent cycle) are kept but do not place meshes.
        for (std::size_t i = 0; i < count; ++i) {
            if (visited[i]) continue;
            int steps = 0;
            for (int p = m_out.nodes[i].parent; p >= 0; p = m_out.nodes[p].parent)
                if (++steps > static_cast<int>(count)) break;
            if (steps > static_cast<int>(count)) {
                error("nodes[" + std::to_string(i) + "]", "is part of a parent cycle");
                return;
            }
            m_out.nodes[i].mesh = -1;
        }
    }

    void readSkins() {
        for (std::size_t s = 0; s < m_gltf.skins.size() && ok(); ++s) {
            const tinygltf::Skin& g = m_gltf.skins[s];
            std::string where = "skins[" + std::to_string(s) + "]";
            ImportedSkin skin;
            skin.name = g.name.empty() ? "skin" + std::to_string(s) : g.name;
            skin.skeleton = g.skeleton;
            for (int j : g.joints) {
                if (j < 0 || j >= static_cast<int>(m_gltf.nodes.size())) {
                    error(where, "joint node " + std::to_string(j) + " does not exist");
                    return;
                }
                skin.joints.push_back(j);
            }
            if (g.inverseBindMatrices >= 0) {
                std::optional<View> v =
                    view(g.inverseBindMatrices, where + ".inverseBindMatrices", {16});
                if (!v) return;
                if (v->count < skin.joints.size() ||
                    v->componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
                    error(where, "needs one float MAT4 inverse bind matrix per joint");
                    return;
                }
                for (std::size_t i = 0; i < skin.joints.size(); ++i) {
                    glm::mat4 m;
                    for (int k = 0; k < 16; ++k)
                        glm::value_ptr(m)[k] = component(*v, i, k);
                    skin.inverseBindMatrices.push_back(m);
                }
            } else {
                skin.inverseBindMatrices.assign(skin.joints.size(), glm::mat4(1.0f));
            }
            m_out.skins.push_back(std::move(skin));
        }
    }

    void readAnimations() {
        for (std::size_t a = 0; a < m_gltf.animations.size() && ok(); ++a) {
            const tinygltf::Animation& g = m_gltf.animations[a];
            ImportedAnimation anim;
            anim.name = g.name.empty() ? "animation" + std::to_string(a) : g.name;
            for (std::size_t c = 0; c < g.channels.size(); ++c) {
                const tinygltf::AnimationChannel& gc = g.channels[c];
                std::string where =
                    "animations[" + std::to_string(a) + "].channels[" + std::to_string(c) + "]";
                if (gc.sampler < 0 || gc.sampler >= static_cast<int>(g.samplers.size()) ||
                    gc.target_node < 0 || gc.target_node >= static_cast<int>(m_gltf.nodes.size())) {
                    error(where, "sampler or target node does not exist");
                    return;
                }
                const tinygltf::AnimationSampler& gs = g.samplers[gc.sampler];
                ImportedChannel ch;
                ch.node = gc.target_node;
                if (gc.target_path == "translation")
                    ch.path = ImportedChannel::Path::Translation;
                else if (gc.target_path == "rotation")
                    ch.path = ImportedChannel::Path::Rotation;
                else if (gc.target_path == "scale")
                    ch.path = ImportedChannel::Path::Scale;
                else if (gc.target_path == "weights")
                    ch.path = ImportedChannel::Path::Weights;
                else {
                    error(where, "unknown target path `" + gc.target_path + "`");
                    return;
                }
                if (gs.interpolation == "STEP")
                    ch.interpolation = ImportedChannel::Interpolation::Step;
                else if (gs.interpolation == "CUBICSPLINE")
                    ch.interpolation = ImportedChannel::Interpolation::CubicSpline;
                std::vector<glm::vec1> times;
                if (!readVectors<1>(gs.input, where + ".input", 0, times)) return;
                for (const glm::vec1& t : times)
                    ch.times.push_back(t.x);
                if (!readVectors<4>(gs.output, where + ".output", 0, ch.values, {1, 3, 4})) return;
                if (ch.path != ImportedChannel::Path::Weights) {
                    std::size_t perKey =
                        ch.interpolation == ImportedChannel::Interpolation::CubicSpline ? 3 : 1;
                    if (ch.values.size() != ch.times.size() * perKey) {
                        error(where, std::to_string(ch.values.size()) + " values for " +
                                         std::to_string(ch.times.size()) + " key times");
                        return;
                    }
                }
                if (!ch.times.empty()) anim.duration = std::max(anim.duration, ch.times.back());
                anim.channels.push_back(std::move(ch));
            }
            m_out.animations.push_back(std::move(anim));
        }
    }

    void checkJoints() {
        for (std::size_t i = 0; i < m_out.nodes.size(); ++i) {
            const ImportedNode& n = m_out.nodes[i];
            if (n.mesh < 0 || n.skin < 0) continue;
            const std::size_t joints = m_out.skins[n.skin].joints.size();
            for (const glm::u16vec4& j : m_out.meshes[n.mesh].skinJoints)
                for (int c = 0; c < 4; ++c)
                    if (j[c] >= joints) {
                        error("nodes[" + std::to_string(i) + "]",
                              "mesh uses joint " + std::to_string(j[c]) + " but its skin has " +
                                  std::to_string(joints));
                        return;
                    }
        }
    }

    const tinygltf::Model& m_gltf;
    std::string m_file;
    core::Diagnostics& m_d;
    int m_errors = 0;
    ImportedModel m_out;
};

/** tinygltf's JSON errors carry "line N, column M"; lift them into the location. */
core::SourceLocation locate(const std::string& file, const std::string& message) {
    static const std::regex lineColumn(R"(line (\d+), column (\d+))");
    std::smatch m;
    if (std::regex_search(message, m, lineColumn)) return {file, std::stoi(m[1]), std::stoi(m[2])};
    return {file, 0, 0};
}

} // namespace

std::optional<ImportedModel> readGltf(const std::string& bytes, bool binary,
                                      const std::string& baseDir, const std::string& fileName,
                                      core::Diagnostics& diagnostics) {
    if (bytes.size() > 0xffffffffu) {
        diagnostics.error({fileName, 0, 0}, "file too large for glTF");
        return std::nullopt;
    }
    tinygltf::TinyGLTF loader;
    std::string base = baseDir;
    tinygltf::FsCallbacks fs{&GltfFiles::exists, &GltfFiles::expand, &GltfFiles::read,
                             &GltfFiles::write, &base};
    loader.SetFsCallbacks(fs);
    loader.SetImageLoader(&keepImageUndecoded, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    bool ok = false;
    try {
        ok = binary
                 ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                               reinterpret_cast<const unsigned char*>(bytes.data()),
                                               static_cast<unsigned int>(bytes.size()), baseDir)
                 : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(),
                                              static_cast<unsigned int>(bytes.size()), baseDir);
    } catch (const std::exception& e) {
        err += e.what();
        ok = false;
    }
    auto report = [&](const std::string& text, bool isError) {
        for (std::string_view line : core::splitTokens(text, "\n")) {
            std::string message(core::trim(line));
            if (message.empty()) continue;
            // Textures are kept as names for the renderer, which resolves them in the package;
            // tinygltf's attempt to open them next to the file is not the mesh's problem.
            if (!isError &&
                (message.rfind("File not found", 0) == 0 ||
                 message.find("Failed to load external 'uri' for image") != std::string::npos))
                continue;
            if (isError)
                diagnostics.error(locate(fileName, message), message);
            else
                diagnostics.warning(locate(fileName, message), message);
        }
    };
    report(warn, false);
    if (!ok || !err.empty()) {
        report(err.empty() ? std::string("not a readable glTF 2.0 file") : err, true);
        return std::nullopt;
    }
    return GltfReader(model, fileName, diagnostics).read();
}

} // namespace kage::geometry
