#pragma once

// Internal to kage_geometry (MeshImport.cpp and ModelChecks.cpp): what every import refuses once
// a reader has produced a model, whatever the format.

#include "runtime/geometry/MeshImport.h"

namespace kage::geometry::detail {

/**
 * Refuses a model that cannot be drawn, cut or flattened: a vertex attribute that is not finite,
 * a position beyond 1e18 or a node transform entry beyond 1e9 (either overflows once
 * transformed), and a model with no triangles at all (located at ImportedModel::noTrianglesAt).
 */
bool checkModel(const ImportedModel& model, core::Diagnostics& diagnostics);

/**
 * Refuses a flatten() result with a position, normal or tangent that is not finite once the node
 * transforms are applied (naming the node), or with no triangles (no node draws a mesh that has
 * any).
 */
bool checkFlattened(const ImportedModel& model, const Mesh& flat, core::Diagnostics& diagnostics);

} // namespace kage::geometry::detail
