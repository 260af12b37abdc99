#pragma once

#include "runtime/geometry/Mesh.h"

#include <cstddef>
#include <functional>
#include <vector>

namespace kage::geometry {

struct LodOptions {
    /** Fraction of the input's triangles to keep (0..1], used when targetTriangles is 0. */
    float ratio = 0.5f;
    /** Absolute triangle target; overrides ratio when > 0. */
    std::size_t targetTriangles = 0;
    /** Never move a UV/normal seam off its line: only collapse along it, never across. */
    bool keepSeams = true;
    /** Never collapse a boundary vertex, so open edges (and holes) keep their outline. */
    bool keepBoundaries = true;
    /** Points sampled on each surface for the error estimate (0 = vertices plus one per triangle,
     * capped at 200k). */
    std::size_t errorSamples = 0;
    /**
     * Called from the calling thread now and then while the level is built (every few hundred
     * edge collapses, then while the error is estimated) with the fraction done, 0..1. Returning
     * false cancels: generateLod stops at a consistent state and returns a level with
     * `cancelled` set (and an empty mesh). Empty: never called.
     */
    std::function<bool(float fraction)> progress = {};
};

/** One level of detail and how far it strays from the full mesh. */
struct LodLevel {
    Mesh mesh;
    std::size_t targetTriangles = 0;
    /** Symmetric Hausdorff distance estimate between the level and the input, in mesh units. */
    float geometricError = 0.0f;
    /** geometricError divided by the input's bounding-sphere radius. */
    float relativeError = 0.0f;
    /** LodOptions::progress returned false: `mesh` is empty and the errors are 0. */
    bool cancelled = false;
};

/**
 * Builds a level of detail with OpenMesh's decimater: quadric error priorities, edge collapses
 * that keep the topology (a closed input stays closed and manifold), normal flips refused.
 * With keepSeams, a vertex on one UV/normal seam may only slide along that seam, and a vertex
 * where seams meet stays; corners keep their chart's attributes, so textures do not smear.
 * Stops at the target, or earlier when no legal collapse is left (see `mesh.triangleCount()`).
 * With `options.progress` the work reports how far it got and can be cancelled part-way.
 *
 * \code
 * LodLevel far = generateLod(mesh, {.ratio = 0.1f});
 * float d = lodSwitchDistance(far.geometricError, 1.0f, glm::radians(60.0f), 1080);
 * \endcode
 */
LodLevel generateLod(const Mesh& mesh, const LodOptions& options = {});

/** Symmetric Hausdorff distance estimate: the largest distance from sample points on either
 *  surface to the other (samples: vertices and triangle centroids, strided down to `samples`). */
float hausdorffDistance(const Mesh& a, const Mesh& b, std::size_t samples = 0);

/** Camera distance beyond which an error of `geometricError` projects to under `pixels` pixels. */
float lodSwitchDistance(float geometricError, float pixels, float verticalFovRadians,
                        float viewportHeightPixels);

} // namespace kage::geometry
