#pragma once
// Property checks every cut must pass (shared by the cutting tests).

#include "runtime/cutting/PlaneCutter.h"
#include "runtime/geometry/Primitives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace kage::cutting::checks {

/** Returns "" when the cut result satisfies every invariant, else the first failure. */
inline std::string checkCut(const geometry::Mesh& input, const CutPlane& plane,
                            const CutResult& result, const CutOptions& options = {}) {
    auto where = [&](std::size_t piece, const std::string& what) {
        return "piece " + std::to_string(piece) + ": " + what;
    };
    if (!result.ok) return "cut failed: " + result.error;
    if (result.pieces.empty()) return "no pieces";
    const geometry::Topology& inputTopology = input.topology();
    const bool closedInput = inputTopology.isClosed();
    const glm::dvec3 n = glm::normalize(plane.normal);
    double volumeSum = 0, massSum = 0;
    for (std::size_t i = 0; i < result.pieces.size(); ++i) {
        const CutPiece& piece = result.pieces[i];
        const geometry::Mesh& m = piece.mesh;
        if (std::string e = m.validate(); !e.empty()) return where(i, "invalid mesh: " + e);
        if (m.triangleCount() == 0) return where(i, "empty");
        const geometry::Topology& t = m.topology();
        if (!t.nonManifoldEdges().empty()) return where(i, "non-manifold edges");
        if (!t.isConsistentlyOriented()) return where(i, "inconsistently oriented");
        if (piece.closed != t.isClosed())
            return where(i, std::string("closed flag says ") + (piece.closed ? "closed" : "open"));
        if (closedInput && !piece.closed) return where(i, "open piece of a closed input");
        if (closedInput && !(piece.volume > 0))
            return where(i, "volume " + std::to_string(piece.volume));
        double check = geometry::signedVolume(m);
        if (piece.closed && std::abs(check - piece.volume) > 1e-9 + 1e-6 * std::abs(check))
            return where(i, "volume property differs");
        if (i > 0) {
            const CutPiece& prev = result.pieces[i - 1];
            if (prev.side == CutSide::Below && piece.side == CutSide::Above)
                return "pieces below come before pieces above";
            if (prev.side == piece.side && prev.volume < piece.volume)
                return "pieces on one side are not by descending volume";
        }
        // The cap: last capTriangleCount triangles, facing +n below and -n above, UVs in the
        // region.
        const std::size_t first = m.triangleCount() - piece.capTriangleCount;
        const glm::dvec3 outward = piece.side == CutSide::Below ? n : -n;
        for (std::size_t f = first; f < m.triangleCount(); ++f) {
            glm::uvec3 tri = m.triangle(f);
            glm::dvec3 a(m.positions[tri.x]), b(m.positions[tri.y]), c(m.positions[tri.z]);
            glm::dvec3 cr = glm::cross(b - a, c - a);
            if (!(glm::length(cr) > 0)) return where(i, "zero-area cap triangle");
            if (!(glm::dot(cr, outward) > 0)) return where(i, "flipped cap triangle");
            for (std::uint32_t v : {tri.x, tri.y, tri.z}) {
                if (!m.normals.empty() && glm::length(glm::dvec3(m.normals[v]) - outward) > 1e-5)
                    return where(i, "cap normal");
                if (!m.uv0.empty()) {
                    glm::vec2 uv = m.uv0[v];
                    if (uv.x < options.capUvRegion.min.x || uv.y < options.capUvRegion.min.y ||
                        uv.x > options.capUvRegion.max.x || uv.y > options.capUvRegion.max.y)
                        return where(i, "cap UV outside its rectangle");
                }
            }
        }
        volumeSum += piece.volume;
        massSum += piece.mass;
    }
    if (closedInput) {
        double inputVolume = geometry::signedVolume(input);
        if (std::abs(volumeSum - inputVolume) > 1e-6 * std::abs(inputVolume))
            return "piece volumes add up to " + std::to_string(volumeSum) + ", input " +
                   std::to_string(inputVolume);
        if (std::abs(massSum - options.mass) > 1e-9 * options.mass) return "masses do not add up";
    }
    return {};
}

inline bool sameMesh(const geometry::Mesh& a, const geometry::Mesh& b) {
    return a.positions == b.positions && a.normals == b.normals && a.tangents == b.tangents &&
           a.uv0 == b.uv0 && a.uv1 == b.uv1 && a.colors == b.colors && a.indices == b.indices &&
           a.triangleSubmesh == b.triangleSubmesh && a.submeshes == b.submeshes;
}

} // namespace kage::cutting::checks
