#pragma once

#include "runtime/geometry/Mesh.h"

#include <memory>

namespace kage::geometry {

/**
 * A Mesh in OpenMesh's half-edge structure, for tools that walk or change connectivity
 * (decimation in Lod.h, repair). The OpenMesh type stays inside kage_geometry: this class is a
 * handle, and code in this library reaches the OpenMesh mesh through
 * runtime/geometry/internal/OpenMeshAdapter.h, which no public header includes.
 *
 * Conversion is exact both ways: OpenMesh vertices are the welded points (so its topology is the
 * real one, seams included), each half-edge corner remembers the Mesh vertex it came from, each
 * face its submesh and original triangle index. `fromHalfEdge(toHalfEdge(m))` gives back m's
 * vertices (all that a triangle uses, in order), indices, submeshes and attributes bit for bit.
 * Faces OpenMesh cannot hold (a third triangle on an edge, a bowtie) are added on duplicated
 * points as OpenMesh's own importer does; degenerate triangles are kept aside. Both come back.
 *
 * \code
 * HalfEdgeMesh he = toHalfEdge(mesh);
 * he.faceCount();            // triangles OpenMesh holds
 * Mesh back = fromHalfEdge(he);
 * \endcode
 */
class HalfEdgeMesh {
public:
    struct Impl;

    HalfEdgeMesh();
    ~HalfEdgeMesh();
    HalfEdgeMesh(HalfEdgeMesh&&) noexcept;
    HalfEdgeMesh& operator=(HalfEdgeMesh&&) noexcept;

    std::size_t vertexCount() const;
    std::size_t faceCount() const;
    std::size_t edgeCount() const;
    std::size_t boundaryEdgeCount() const;
    /** Faces that had to be added on duplicated points (non-manifold in the source). */
    std::size_t separatedFaceCount() const;

    Impl& impl() { return *m_impl; }
    const Impl& impl() const { return *m_impl; }

private:
    std::unique_ptr<Impl> m_impl;
};

HalfEdgeMesh toHalfEdge(const Mesh& mesh);
Mesh fromHalfEdge(const HalfEdgeMesh& halfEdge);

} // namespace kage::geometry
