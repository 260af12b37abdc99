#pragma once

#include "runtime/core/Error.h"
#include "runtime/geometry/FaceOrigin.h"
#include "runtime/geometry/Mesh.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kage::geometry {

/** What an OBJ file referenced besides geometry, and where its faces were written. */
struct ObjSideInfo {
    std::vector<std::string> materialLibraries; // mtllib names, as written
    std::vector<FaceOrigin> triangleOrigins;    // one per triangle: its `f` line and column
    FaceOrigin firstNonTriangle;                // the first `l` or `p` element (line 0: none)
};

/**
 * Wavefront OBJ reader: `v x y z [r g b]`, `vt u v`, `vn x y z`, `f` with `v`, `v/vt`, `v//vn`
 * and `v/vt/vn` corners (negative = relative), polygons fan-triangulated, `g`/`o` + `usemtl`
 * making submeshes. Each distinct (v, vt, vn) corner becomes one Mesh vertex, so seams stay
 * seams and Topology welds them back. Corners without a normal get computed normals; without
 * a UV, (0, 0) when others have UVs. Lines, points and unknown keywords are skipped.
 * A UTF-8 byte-order mark is skipped; bytes that are not text (a NUL or control byte, a UTF-16
 * byte-order mark, invalid UTF-8 outside a comment) are refused, so a binary file is never read
 * as an empty mesh.
 *
 * Problems are reported as `file:line:col: error: ...` into `diagnostics`; on any error the
 * result is empty (nothing half-loaded).
 */
std::optional<Mesh> readObj(std::string_view text, const std::string& fileName,
                            core::Diagnostics& diagnostics, ObjSideInfo* sideInfo = nullptr);

struct ObjWriteOptions {
    std::string materialLibrary; // written as `mtllib NAME` when set
    bool writeNormals = true;
    bool writeUvs = true;
    bool writeColors = true; // as `v x y z r g b`
    std::string header = "Kage OBJ export";
};

/**
 * OBJ text for a mesh: one `v` per welded position (so seams share `v` entries and other tools
 * see the real topology), `vt`/`vn` deduplicated, `f v/vt/vn` corners, and `g`/`usemtl` whenever
 * the submesh changes. Numbers are shortest round-trip, so readObj(writeObj(m)) gives back the
 * same positions, UVs and normals bit for bit.
 */
std::string writeObj(const Mesh& mesh, const ObjWriteOptions& options = {});
/** writeObj to a file through io::writeFileAtomically (temporary file, fsync, rename). False +
 * diagnostic on failure. */
bool saveObj(const Mesh& mesh, const std::string& path, core::Diagnostics& diagnostics,
             const ObjWriteOptions& options = {});

} // namespace kage::geometry
