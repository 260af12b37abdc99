#pragma once

// Internal to kage_geometry (never included by a public header): the OpenMesh type behind
// HalfEdgeMesh, for the .cpp files that run OpenMesh algorithms on it.

#include "runtime/geometry/HalfEdge.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace kage::geometry {

using OMesh = OpenMesh::TriMesh_ArrayKernelT<>;

struct HalfEdgeMesh::Impl {
    OMesh mesh;
    /** The Mesh vertex of the corner at to_vertex(h) in face(h). */
    OpenMesh::HPropHandleT<std::uint32_t> cornerVertex;
    OpenMesh::FPropHandleT<std::uint32_t> faceSubmesh;
    OpenMesh::FPropHandleT<std::uint32_t> faceOrigin;
    /** Per-vertex attributes of the source Mesh (indices and triangleSubmesh left empty). */
    Mesh attributes;
    struct LooseTriangle {
        std::uint32_t origin;
        std::uint32_t submesh;
        std::uint32_t vertices[3];
    };
    /** Degenerate triangles (corners on fewer than 3 points), which OpenMesh cannot hold. */
    std::vector<LooseTriangle> degenerate;
    std::size_t separatedFaces = 0;

    Impl();
};

} // namespace kage::geometry
