#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/type_precision.hpp>

#include "runtime/geometry/Topology.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace kage::geometry {

/** One part of a mesh drawn with one material. Triangles refer to it by index
 * (Mesh::triangleSubmesh). */
struct Submesh {
    std::string name;     // e.g. the OBJ group or glTF primitive ("" when the file has none)
    std::string material; // material name as the source file spells it ("" = default material)

    bool operator==(const Submesh&) const = default;
};

/** A contiguous run of the index buffer drawn with one submesh (see Mesh::sortTrianglesBySubmesh).
 */
struct DrawRange {
    std::uint32_t submesh = 0;
    std::uint32_t firstIndex = 0; // into Mesh::indices
    std::uint32_t indexCount = 0;
};

/**
 * The render-ready triangle mesh every Kage layer shares: flat vertex arrays plus a triangle
 * index buffer, split into submeshes with one material each.
 *
 * Layout (the contract other layers rely on; keep it stable):
 * * `positions` defines the vertex count. Every other per-vertex array is either empty (the
 *   attribute is absent) or exactly `positions.size()` long.
 * * A vertex is a *render* vertex: a position shared by triangles on both sides of a UV or
 *   normal seam is stored once per side. Topology (Topology.h) welds equal positions back
 *   together, so seams never split edges.
 * * `indices` holds 3 vertex indices per triangle, counter-clockwise seen from outside.
 * * `triangleSubmesh` holds one submesh id per triangle (always `triangleCount()` long, ids
 *   < `submeshes.size()`). Edits that add, drop or reorder triangles must keep it in step;
 *   that is how a cut piece remembers which material each face had.
 *
 * The arrays are contiguous and tightly packed, so they upload to OpenGL as they are
 * (`glBufferData(GL_ARRAY_BUFFER, positions.size() * 12, positions.data(), ...)`), and Bullet
 * (`btTriangleIndexVertexArray`, stride 12 / 12) and Recast (`float* verts`, `int* tris`) read
 * `positions.data()` and `indices.data()` directly. Copying a Mesh copies the arrays (memcpy
 * speed) and shares the cached topology until the copy is edited.
 *
 * \code
 * Mesh m = makeBox({1, 1, 1});                 // Primitives.h
 * m.triangleCount();                            // 12
 * const Topology& t = m.topology();             // built once, rebuilt after edits
 * bool closed = t.isClosed();                   // true
 * \endcode
 */
struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;             // unit length
    std::vector<glm::vec4> tangents;            // xyz unit tangent along +u, w = ±1 bitangent sign
    std::vector<glm::vec2> uv0;                 // first texture coordinate set
    std::vector<glm::vec2> uv1;                 // second set (light maps, decals)
    std::vector<glm::vec4> colors;              // linear RGBA
    std::vector<glm::vec4> skinWeights;         // up to four joint influences, summing to 1
    std::vector<glm::u16vec4> skinJoints;       // indices into the skin's joint list
    std::vector<std::uint32_t> indices;         // 3 per triangle
    std::vector<std::uint32_t> triangleSubmesh; // 1 per triangle
    std::vector<Submesh> submeshes;

    std::size_t vertexCount() const { return positions.size(); }
    std::size_t triangleCount() const { return indices.size() / 3; }
    bool empty() const { return indices.empty(); }

    glm::uvec3 triangle(std::size_t t) const {
        return {indices[3 * t], indices[3 * t + 1], indices[3 * t + 2]};
    }
    /** Adds a triangle in submesh `submesh` (which must exist) and returns its index. */
    std::size_t addTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c,
                            std::uint32_t submesh = 0);
    /** Index of the submesh with this name and material, added when missing. */
    std::uint32_t submeshFor(const std::string& name, const std::string& material);

    /** "" when the layout contract above holds, else what is wrong (for loaders and asserts). */
    std::string validate() const;

    /** Appends `other`'s vertices, triangles and submeshes (submeshes with equal name and material
     * merge). */
    void append(const Mesh& other);

    /** Reorders triangles (stably) so each submesh is one contiguous range; returns the ranges. */
    std::vector<DrawRange> sortTrianglesBySubmesh();

    /** Drops vertices no triangle uses, keeping the order of the rest. Returns how many went. */
    std::size_t removeUnusedVertices();

    /** Recomputes `normals` as area-weighted averages over the triangles sharing each vertex. */
    void computeNormals();
    /** Recomputes `tangents` from `normals` and `uv0` (both must be present). */
    void computeTangents();

    /** The adjacency index over welded positions, built on first use and cached. The cache is
     *  checked against a fingerprint of positions and indices on every call, so edits through
     *  the public arrays are picked up. The reference stays valid until the next call after an
     *  edit (use sharedTopology() to keep one longer). Not safe to call concurrently on one Mesh.
     */
    const Topology& topology() const;
    /** The same index, shared: stays valid after the mesh changes or dies. */
    std::shared_ptr<const Topology> sharedTopology() const;

private:
    mutable std::shared_ptr<const Topology> m_topology;
    mutable std::uint64_t m_topologyFingerprint = 0;
};

/** 64-bit hash of positions (bit patterns, -0 == +0) and indices; what the topology cache keys on.
 */
std::uint64_t geometryFingerprint(const Mesh& mesh);

} // namespace kage::geometry
