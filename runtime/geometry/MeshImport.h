#pragma once

#include "runtime/core/Error.h"
#include "runtime/geometry/Mesh.h"

#include <glm/gtc/quaternion.hpp>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace kage::geometry {

/** Largest mesh file the importers read (1 GiB); bigger inputs are refused, not attempted. */
constexpr std::size_t kMaxMeshFileBytes = std::size_t(1) << 30;

/** A material as the source file describes it; textures are kept as names (URIs) for the renderer.
 */
struct ImportedMaterial {
    std::string name;
    glm::vec4 baseColorFactor{1.0f};
    float metallicFactor = 1.0f;
    float roughnessFactor = 1.0f;
    std::string baseColorTexture;
    std::string metallicRoughnessTexture;
    std::string normalTexture;
    std::string occlusionTexture;
    std::string emissiveTexture;
};

/** A scene-graph node. `local` is translation * rotation * scale (or the file's matrix). */
struct ImportedNode {
    std::string name;
    int parent = -1;
    std::vector<int> children;
    int mesh = -1; // into ImportedModel::meshes
    int skin = -1; // into ImportedModel::skins
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
    glm::mat4 local{1.0f};
    glm::mat4 world{1.0f};
};

/** Joints (node ids) with their inverse bind matrices; Mesh::skinJoints index `joints`. */
struct ImportedSkin {
    std::string name;
    int skeleton = -1;
    std::vector<int> joints;
    std::vector<glm::mat4> inverseBindMatrices;
};

/** One animated property of one node: key times and values (vec3 in xyz, quaternion as xyzw). */
struct ImportedChannel {
    enum class Path { Translation, Rotation, Scale, Weights };
    enum class Interpolation { Linear, Step, CubicSpline };
    int node = -1;
    Path path = Path::Translation;
    Interpolation interpolation = Interpolation::Linear;
    std::vector<float> times;
    std::vector<glm::vec4> values; // CubicSpline: in-tangent, value, out-tangent per key
};

struct ImportedAnimation {
    std::string name;
    std::vector<ImportedChannel> channels;
    float duration = 0.0f;
};

/**
 * Everything a mesh file holds that Kage keeps. OBJ, PLY and OFF give one mesh and no nodes;
 * glTF gives its meshes (each glTF primitive a submesh), materials, node hierarchy with world
 * transforms, skins and animations (kept for the animation controller).
 */
struct ImportedModel {
    std::vector<Mesh> meshes;
    std::vector<std::string> meshNames;
    std::vector<ImportedMaterial> materials;
    std::vector<ImportedNode> nodes;
    std::vector<int> rootNodes;
    std::vector<ImportedSkin> skins;
    std::vector<ImportedAnimation> animations;
    std::vector<std::string> materialLibraries; // OBJ mtllib names

    /**
     * All meshes in one, in world space: each node that references a mesh adds a copy
     * transformed by its world matrix (normals and tangents too); skinned meshes stay in bind
     * pose, as glTF says. Without nodes, the meshes are appended as they are.
     */
    Mesh flatten() const;
};

enum class MeshFormat { Unknown, Obj, Ply, Off, Gltf, Glb };

/** From the extension, case-insensitive. */
MeshFormat meshFormatOf(const std::filesystem::path& path);

/**
 * Reads a mesh file of any supported format (OBJ, PLY, OFF, glTF 2.0 .gltf/.glb).
 * Never throws and never crashes on bad input: problems go to `diagnostics` as
 * `file:line:col: error: ...` (line for text formats where the reader knows it) and the
 * result is empty. Files above kMaxMeshFileBytes (1 GiB) are refused. `displayName` replaces the
 * path in diagnostics (scenes pass the package path).
 *
 * \code
 * core::Diagnostics d;
 * if (auto model = importModel("packages/Reference/meshes/crate.gltf", d)) use(model->flatten());
 * else std::cerr << d.toString();
 * \endcode
 */
std::optional<ImportedModel> importModel(const std::filesystem::path& path,
                                         core::Diagnostics& diagnostics,
                                         const std::string& displayName = {});
/** importModel on bytes already in memory (from a package archive, a fuzzer). `baseDir` resolves
 *  a glTF's external buffers ("" = none allowed outside the current folder). */
std::optional<ImportedModel> importModelFromBytes(const std::string& bytes, MeshFormat format,
                                                  const std::string& fileName,
                                                  core::Diagnostics& diagnostics,
                                                  const std::string& baseDir = {},
                                                  const std::string& meshName = "mesh");
/** importModel(...)->flatten(). */
std::optional<Mesh> importMesh(const std::filesystem::path& path, core::Diagnostics& diagnostics,
                               const std::string& displayName = {});

/** Reads a glTF 2.0 document from memory (.glb when `binary`); `baseDir` resolves external buffers.
 */
std::optional<ImportedModel> readGltf(const std::string& bytes, bool binary,
                                      const std::string& baseDir, const std::string& fileName,
                                      core::Diagnostics& diagnostics);

/**
 * Resolves a package path (`Package/sub/path.obj`, as scenes reference meshes) against folders
 * that hold packages (e.g. `<project>/packages`). Rejects absolute paths and `..` steps that
 * would leave the package. Empty when not found (with a diagnostic).
 */
std::optional<std::filesystem::path>
resolvePackagePath(const std::string& packagePath,
                   const std::vector<std::filesystem::path>& packageRoots,
                   core::Diagnostics& diagnostics);
/** resolvePackagePath + importMesh, with diagnostics naming the package path. */
std::optional<Mesh> importPackageMesh(const std::string& packagePath,
                                      const std::vector<std::filesystem::path>& packageRoots,
                                      core::Diagnostics& diagnostics);

} // namespace kage::geometry
