#pragma once
// The meshes the cutting tests and benchmark build for themselves.

#include "runtime/cutting/PlaneCutter.h"
#include "runtime/geometry/Bounds.h"
#include "runtime/geometry/Mesh.h"
#include "runtime/geometry/Primitives.h"

#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace kage::cutting::corpus {

/** Reverses a mesh inside out (for the inner shell of a hollow object). */
inline geometry::Mesh flipped(geometry::Mesh m) {
    for (std::size_t t = 0; t < m.triangleCount(); ++t)
        std::swap(m.indices[3 * t + 1], m.indices[3 * t + 2]);
    for (glm::vec3& n : m.normals)
        n = -n;
    for (glm::vec4& t : m.tangents)
        t.w = -t.w;
    return m;
}

inline geometry::Mesh hollowBox() {
    geometry::Mesh m = geometry::makeBox({1.0f, 1.0f, 1.0f}, 2);
    m.append(flipped(geometry::makeBox({0.6f, 0.6f, 0.6f}, 2)));
    return m;
}

inline geometry::Mesh nestedTubes(int segments = 24) {
    geometry::Mesh m = geometry::makeTube(1.0f, 0.85f, 1.0f, segments, 2);
    m.append(geometry::makeTube(0.7f, 0.55f, 1.2f, segments, 2));
    m.append(geometry::makeTube(0.4f, 0.25f, 1.4f, segments, 2));
    return m;
}

/** A sphere with the triangles around its north pole removed: open, one boundary loop. */
inline geometry::Mesh openSphere() {
    geometry::Mesh s = geometry::makeSphere(0.5f, 24, 12);
    geometry::Mesh m = s;
    m.indices.clear();
    m.triangleSubmesh.clear();
    for (std::size_t t = 0; t < s.triangleCount(); ++t) {
        glm::uvec3 f = s.triangle(t);
        float cy = (s.positions[f.x].y + s.positions[f.y].y + s.positions[f.z].y) / 3.0f;
        if (cy > 0.4f) continue;
        m.addTriangle(f.x, f.y, f.z, s.triangleSubmesh[t]);
    }
    m.removeUnusedVertices();
    return m;
}

/**
 * A closed, star-shaped body with a head, arms and legs as lobes, UV-unwrapped into six
 * islands (so vertices are split along many seams, as an artist's character export is), with
 * normals and tangents. About 2 * segments * (rings - 1) triangles.
 */
inline geometry::Mesh characterLike(int segments, int rings) {
    geometry::Mesh base = geometry::makeSphere(1.0f, segments, rings, {.uvSeams = false});
    for (glm::vec3& p : base.positions) {
        glm::dvec3 d = glm::normalize(glm::dvec3(p));
        auto lobe = [&](glm::dvec3 axis, double power, double size) {
            return size * std::pow(std::max(0.0, glm::dot(d, glm::normalize(axis))), power);
        };
        double r = 0.45 + lobe({0, 1, 0}, 8, 0.35) + lobe({1, -0.1, 0}, 12, 0.6) +
                   lobe({-1, -0.1, 0}, 12, 0.6) + lobe({0.35, -1, 0}, 16, 0.55) +
                   lobe({-0.35, -1, 0}, 16, 0.55);
        p = glm::vec3(d * r * glm::dvec3(0.6, 1.0, 0.35));
    }
    geometry::Mesh m;
    m.submeshes = base.submeshes;
    std::map<std::pair<std::uint32_t, int>, std::uint32_t> split;
    for (std::size_t t = 0; t < base.triangleCount(); ++t) {
        glm::uvec3 f = base.triangle(t);
        glm::vec3 c = (base.positions[f.x] + base.positions[f.y] + base.positions[f.z]) / 3.0f;
        double longitude = std::atan2(double(c.z), double(c.x)) + 3.14159265358979;
        int island = std::min(2, int(longitude / (2 * 3.14159265358979 / 3))) + (c.y > 0 ? 3 : 0);
        std::uint32_t corner[3];
        for (int k = 0; k < 3; ++k) {
            std::uint32_t v = f[k];
            auto [it, inserted] =
                split.try_emplace({v, island}, static_cast<std::uint32_t>(m.positions.size()));
            if (inserted) {
                const glm::vec3& p = base.positions[v];
                m.positions.push_back(p);
                glm::vec2 cell(float(island % 3) / 3.0f, float(island / 3) / 2.0f);
                glm::vec2 local =
                    glm::vec2(0.5f + 0.4f * (island % 2 ? p.z : p.x), 0.5f + 0.4f * p.y);
                m.uv0.push_back(cell + glm::clamp(local, glm::vec2(0.0f), glm::vec2(1.0f)) *
                                           glm::vec2(1.0f / 3.0f, 0.5f));
            }
            corner[k] = it->second;
        }
        m.addTriangle(corner[0], corner[1], corner[2], base.triangleSubmesh[t]);
    }
    m.computeNormals();
    m.computeTangents();
    return m;
}

struct Case {
    std::string name;
    geometry::Mesh mesh;
    bool closed = true;
};

inline std::vector<Case> corpus() {
    std::vector<Case> cases;
    cases.push_back({"torus", geometry::makeTorus(1.0f, 0.3f, 32, 16)});
    cases.push_back({"tube", geometry::makeTube(0.5f, 0.3f, 1.0f, 32, 3)});
    cases.push_back({"hollow box", hollowBox()});
    cases.push_back({"nested tubes", nestedTubes()});
    cases.push_back({"sphere", geometry::makeSphere(0.5f, 24, 16)});
    cases.push_back({"cube", geometry::makeBox({1.0f, 1.0f, 1.0f}, 1)});
    cases.push_back({"open sphere", openSphere(), false});
    cases.push_back({"character", characterLike(40, 21)});
    return cases;
}

/** Seeded planes through the mesh's (slightly grown) box with uniformly random normals. */
inline std::vector<CutPlane> randomPlanes(const geometry::Mesh& mesh, std::size_t count,
                                          std::uint32_t seed) {
    std::mt19937 rng(seed);
    auto uniform = [&rng] { return double(rng() >> 8) / double(1u << 24); };
    geometry::Aabb box = geometry::computeBounds(mesh);
    glm::dvec3 lo(box.min), size(box.size());
    lo -= 0.05 * size;
    size *= 1.1;
    std::vector<CutPlane> planes;
    while (planes.size() < count) {
        glm::dvec3 n(uniform() * 2 - 1, uniform() * 2 - 1, uniform() * 2 - 1);
        double l = glm::length(n);
        if (l < 0.1 || l > 1.0) continue;
        glm::dvec3 p = lo + glm::dvec3(uniform(), uniform(), uniform()) * size;
        planes.push_back({p, n * (0.5 + 2 * uniform())});
    }
    return planes;
}

/** Planes chosen to hit degenerate cases: through vertices, along edges and faces, tangent,
 * missing. */
inline std::vector<CutPlane> adversarialPlanes(const geometry::Mesh& mesh, std::uint32_t seed) {
    std::vector<CutPlane> planes;
    geometry::Aabb box = geometry::computeBounds(mesh);
    glm::dvec3 c(box.center()), lo(box.min), hi(box.max);
    for (glm::dvec3 axis : {glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)}) {
        planes.push_back({c, axis});
        planes.push_back({c, -axis});
        planes.push_back({lo, axis});       // tangent at the lowest points
        planes.push_back({hi, axis});       // tangent at the highest
        planes.push_back({hi + 1.0, axis}); // misses
    }
    for (glm::dvec3 n : {glm::dvec3(1, 1, 0), glm::dvec3(1, -1, 0), glm::dvec3(0, 1, 1),
                         glm::dvec3(1, 1, 1), glm::dvec3(1, -1, 1)}) {
        planes.push_back({c, n});
        planes.push_back({hi, n});
    }
    std::mt19937 rng(seed);
    const std::size_t vertexCount = mesh.positions.size();
    for (int i = 0; i < 24 && vertexCount; ++i) {
        // Through one vertex with an axis normal (takes its whole ring), through one vertex at
        // random, and through two vertices (along an edge when they are neighbours).
        glm::dvec3 a(mesh.positions[rng() % vertexCount]);
        glm::dvec3 b(mesh.positions[rng() % vertexCount]);
        planes.push_back({a, glm::dvec3(0, 1, 0)});
        planes.push_back({a, glm::dvec3(1, 0, 0)});
        glm::uvec3 f = mesh.triangle(rng() % mesh.triangleCount());
        glm::dvec3 e0(mesh.positions[f.x]), e1(mesh.positions[f.y]), e2(mesh.positions[f.z]);
        glm::dvec3 along = glm::cross(e1 - e0, glm::dvec3(0.3, 0.9, 0.1));
        if (glm::length(along) > 0) planes.push_back({e0, along}); // contains the edge e0 e1
        glm::dvec3 face = glm::cross(e1 - e0, e2 - e0);
        if (glm::length(face) > 0) planes.push_back({e0, face}); // contains the face
        glm::dvec3 through = glm::cross(b - a, glm::dvec3(0.2, 0.1, 1.0));
        if (glm::length(through) > 0) planes.push_back({a, through});
    }
    return planes;
}

} // namespace kage::cutting::corpus
