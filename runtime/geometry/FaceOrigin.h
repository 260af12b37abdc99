#pragma once

namespace kage::geometry {

/**
 * Where one face of a mesh file was written, so a message about a triangle (a non-manifold edge,
 * a cut that cannot start) can point a designer at it. Text formats (OBJ, OFF, ASCII PLY) give the
 * face's line and column; binary PLY only its number; glTF the primitive it belongs to
 * (`meshes[mesh].primitives[face]`). A polygon's fan triangles share its origin.
 */
struct FaceOrigin {
    int line = 0;   // 1-based; 0 when the format has no lines
    int column = 0; // 1-based, in bytes
    int face = -1;  // the face's number in the file (0-based), or the glTF primitive's
    int mesh = -1;  // glTF: the mesh the primitive belongs to; -1 for the other formats

    bool known() const { return line > 0 || face >= 0; }
};

} // namespace kage::geometry
