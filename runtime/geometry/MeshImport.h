#pragma once

#include "runtime/core/Error.h"
#include "runtime/geometry/FaceOrigin.h"
#include "runtime/geometry/Mesh.h"

#include <glm/gtc/quaternion.hpp>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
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

    /** The name diagnostics give the file (the path, or the package path scenes use). */
    std::string file;
    /** Per mesh, per triangle: the face it came from (see FaceOrigin). */
    std::vector<std::vector<FaceOrigin>> triangleOrigins;
    /** Where a file without triangles shows it: its first line or point element (OBJ), its face
     *  count (OFF, PLY), its first primitive that gives no triangles (glTF). */
    FaceOrigin noTrianglesAt;

    /**
     * All meshes in one, in world space: each node that references a mesh adds a copy
     * transformed by its world matrix (normals and tangents too); skinned meshes stay in bind
     * pose, as glTF says. Without nodes, the meshes are appended as they are.
     */
    Mesh flatten() const;

    /**
     * Where triangle `t` of flatten() was written, as a diagnostic names it: the location
     * (`{file, line, column}` for text formats, `{file}` otherwise) and what the message starts
     * with where the location cannot say it (`"meshes[0].primitives[1]: "` for glTF, `"face 12: "`
     * for binary PLY, `""` for text formats).
     *
     * \code
     * auto [where, prefix] = model.placeOfTriangle(t);
     * diagnostics.error(where, prefix + "this face shares an edge with two others");
     * \endcode
     */
    std::pair<core::SourceLocation, std::string> placeOfTriangle(std::size_t t) const;
    /** The same for an origin of this model's file (noTrianglesAt, an entry of triangleOrigins). */
    std::pair<core::SourceLocation, std::string> placeOf(const FaceOrigin& origin) const;
};

enum class MeshFormat { Unknown, Obj, Ply, Off, Gltf, Glb };

/** From the extension, case-insensitive. */
MeshFormat meshFormatOf(const std::filesystem::path& path);

/**
 * Reads a mesh file of any supported format (OBJ, PLY, OFF, glTF 2.0 .gltf/.glb).
 * Never throws and never crashes on bad input: problems go to `diagnostics` as
 * `file:line:col: error: ...` (line for text formats where the reader knows it, the JSON path
 * for glTF) and the result is empty. Files above kMaxMeshFileBytes (1 GiB) are refused. So are
 * files that are not what they say: bytes that are not text in a text format (a binary or
 * UTF-16 file; a UTF-8 byte-order mark is skipped), coordinates that are not finite 32-bit
 * numbers (in the file or once node transforms are applied), and a file with no triangles.
 * `displayName` replaces the path in diagnostics (scenes pass the package path).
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
/**
 * Reports the first face, in file order, that lies on a non-manifold edge (an edge three or more
 * faces share) of `flat`, flatten()'s mesh, at that face: `file:line:col` for text formats, the
 * JSON path for glTF. An error for callers that refuse such a mesh (a cut), a warning for those
 * that describe it (`kage mesh`). Returns false, reporting nothing, when every edge is manifold.
 */
bool reportNonManifoldEdge(const ImportedModel& model, const Mesh& flat,
                           core::Diagnostics& diagnostics, bool asError);

/**
 * importModel(...)->flatten(), refused (with a diagnostic) when that is not finite or empty.
 * `model`, when given, receives the model too, to locate triangles later (placeOfTriangle).
 */
std::optional<Mesh> importMesh(const std::filesystem::path& path, core::Diagnostics& diagnostics,
                               const std::string& displayName = {}, ImportedModel* model = nullptr);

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
