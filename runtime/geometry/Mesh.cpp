#include "runtime/geometry/Mesh.h"

#include "runtime/geometry/Topology.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

namespace kage::geometry {

std::size_t Mesh::addTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c,
                              std::uint32_t submesh) {
    indices.insert(indices.end(), {a, b, c});
    triangleSubmesh.push_back(submesh);
    return triangleCount() - 1;
}

std::uint32_t Mesh::submeshFor(const std::string& name, const std::string& material) {
    for (std::size_t i = 0; i < submeshes.size(); ++i)
        if (submeshes[i].name == name && submeshes[i].material == material)
            return static_cast<std::uint32_t>(i);
    submeshes.push_back({name, material});
    return static_cast<std::uint32_t>(submeshes.size() - 1);
}

std::string Mesh::validate() const {
    const std::size_t n = positions.size();
    auto checkSize = [&](std::size_t size, const char* name) -> std::string {
        if (size != 0 && size != n)
            return std::string(name) + " has " + std::to_string(size) + " entries for " +
                   std::to_string(n) + " vertices";
        return {};
    };
    for (auto [size, name] : {std::pair{normals.size(), "normals"},
                              {tangents.size(), "tangents"},
                              {uv0.size(), "uv0"},
                              {uv1.size(), "uv1"},
                              {colors.size(), "colors"},
                              {skinWeights.size(), "skinWeights"},
                              {skinJoints.size(), "skinJoints"}}) {
        if (std::string e = checkSize(size, name); !e.empty()) return e;
    }
    if (indices.size() % 3 != 0)
        return "index count " + std::to_string(indices.size()) + " is not a multiple of 3";
    if (triangleSubmesh.size() != triangleCount())
        return "triangleSubmesh has " + std::to_string(triangleSubmesh.size()) + " entries for " +
               std::to_string(triangleCount()) + " triangles";
    for (std::size_t i = 0; i < indices.size(); ++i)
        if (indices[i] >= n)
            return "index " + std::to_string(indices[i]) + " of triangle " + std::to_string(i / 3) +
                   " is out of range (" + std::to_string(n) + " vertices)";
    for (std::size_t t = 0; t < triangleSubmesh.size(); ++t)
        if (triangleSubmesh[t] >= submeshes.size())
            return "triangle " + std::to_string(t) + " refers to submesh " +
                   std::to_string(triangleSubmesh[t]) + " of " + std::to_string(submeshes.size());
    return {};
}

void Mesh::append(const Mesh& other) {
    const std::size_t base = positions.size();
    const std::size_t otherCount = other.positions.size();
    // An attribute present on one side only is filled with a neutral value on the other.
    auto merge = [&](auto& mine, const auto& theirs, auto fillValue) {
        if (mine.empty() && theirs.empty()) return;
        mine.resize(base, fillValue);
        if (theirs.empty())
            mine.resize(base + otherCount, fillValue);
        else
            mine.insert(mine.end(), theirs.begin(), theirs.end());
    };
    merge(normals, other.normals, glm::vec3(0, 0, 1));
    merge(tangents, other.tangents, glm::vec4(1, 0, 0, 1));
    merge(uv0, other.uv0, glm::vec2(0));
    merge(uv1, other.uv1, glm::vec2(0));
    merge(colors, other.colors, glm::vec4(1));
    merge(skinWeights, other.skinWeights, glm::vec4(1, 0, 0, 0));
    merge(skinJoints, other.skinJoints, glm::u16vec4(0));
    positions.insert(positions.end(), other.positions.begin(), other.positions.end());
    std::vector<std::uint32_t> submeshMap(other.submeshes.size());
    for (std::size_t i = 0; i < other.submeshes.size(); ++i)
        submeshMap[i] = submeshFor(other.submeshes[i].name, other.submeshes[i].material);
    indices.reserve(indices.size() + other.indices.size());
    for (std::uint32_t i : other.indices)
        indices.push_back(static_cast<std::uint32_t>(i + base));
    for (std::uint32_t s : other.triangleSubmesh)
        triangleSubmesh.push_back(s < submeshMap.size() ? submeshMap[s] : 0);
}

std::vector<DrawRange> Mesh::sortTrianglesBySubmesh() {
    const std::size_t n = triangleCount();
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return triangleSubmesh[a] < triangleSubmesh[b];
    });
    std::vector<std::uint32_t> sortedIndices(indices.size());
    std::vector<std::uint32_t> sortedSubmesh(n);
    for (std::size_t i = 0; i < n; ++i) {
        std::memcpy(&sortedIndices[3 * i], &indices[3 * order[i]], 3 * sizeof(std::uint32_t));
        sortedSubmesh[i] = triangleSubmesh[order[i]];
    }
    indices.swap(sortedIndices);
    triangleSubmesh.swap(sortedSubmesh);
    std::vector<DrawRange> ranges;
    for (std::size_t i = 0; i < n; ++i) {
        if (ranges.empty() || ranges.back().submesh != triangleSubmesh[i])
            ranges.push_back({triangleSubmesh[i], static_cast<std::uint32_t>(3 * i), 0});
        ranges.back().indexCount += 3;
    }
    return ranges;
}

std::size_t Mesh::removeUnusedVertices() {
    const std::size_t n = positions.size();
    std::vector<std::uint32_t> remap(n, 0xffffffffu);
    for (std::uint32_t i : indices)
        if (i < n) remap[i] = 0;
    std::uint32_t next = 0;
    for (std::size_t v = 0; v < n; ++v)
        if (remap[v] == 0) remap[v] = next++;
    if (next == n) return 0;
    auto compact = [&](auto& array) {
        if (array.empty()) return;
        for (std::size_t v = 0; v < n; ++v)
            if (remap[v] != 0xffffffffu) array[remap[v]] = array[v];
        array.resize(next);
    };
    compact(positions);
    compact(normals);
    compact(tangents);
    compact(uv0);
    compact(uv1);
    compact(colors);
    compact(skinWeights);
    compact(skinJoints);
    for (std::uint32_t& i : indices)
        if (i < n) i = remap[i];
    return n - next;
}

void Mesh::computeNormals() {
    std::vector<glm::vec3> sum(positions.size(), glm::vec3(0));
    for (std::size_t t = 0; t < triangleCount(); ++t) {
        glm::uvec3 f = triangle(t);
        if (f.x >= positions.size() || f.y >= positions.size() || f.z >= positions.size()) continue;
        // The unnormalised cross product weights each face by its area.
        glm::vec3 n = glm::cross(positions[f.y] - positions[f.x], positions[f.z] - positions[f.x]);
        sum[f.x] += n;
        sum[f.y] += n;
        sum[f.z] += n;
    }
    for (glm::vec3& n : sum) {
        float length = glm::length(n);
        n = length > 0 ? n / length : glm::vec3(0, 0, 1);
    }
    normals = std::move(sum);
}

void Mesh::computeTangents() {
    if (normals.size() != positions.size() || uv0.size() != positions.size()) return;
    std::vector<glm::vec3> tan(positions.size(), glm::vec3(0)),
        bitan(positions.size(), glm::vec3(0));
    for (std::size_t t = 0; t < triangleCount(); ++t) {
        glm::uvec3 f = triangle(t);
        if (f.x >= positions.size() || f.y >= positions.size() || f.z >= positions.size()) continue;
        glm::vec3 e1 = positions[f.y] - positions[f.x], e2 = positions[f.z] - positions[f.x];
        glm::vec2 d1 = uv0[f.y] - uv0[f.x], d2 = uv0[f.z] - uv0[f.x];
        float det = d1.x * d2.y - d2.x * d1.y;
        if (std::abs(det) < 1e-20f) continue;
        float r = 1.0f / det;
        glm::vec3 sdir = (e1 * d2.y - e2 * d1.y) * r;
        glm::vec3 tdir = (e2 * d1.x - e1 * d2.x) * r;
        for (std::uint32_t v : {f.x, f.y, f.z}) {
            tan[v] += sdir;
            bitan[v] += tdir;
        }
    }
    tangents.resize(positions.size());
    for (std::size_t v = 0; v < positions.size(); ++v) {
        const glm::vec3& n = normals[v];
        glm::vec3 tv = tan[v] - n * glm::dot(n, tan[v]); // Gram-Schmidt against the normal
        float length = glm::length(tv);
        if (!(length > 1e-12f)) {
            // No usable UV gradient: any unit vector perpendicular to the normal.
            tv = std::abs(n.x) < 0.9f ? glm::cross(n, glm::vec3(1, 0, 0))
                                      : glm::cross(n, glm::vec3(0, 1, 0));
            length = glm::length(tv);
            if (!(length > 0)) tv = glm::vec3(1, 0, 0), length = 1;
        }
        tv /= length;
        float w = glm::dot(glm::cross(n, tv), bitan[v]) < 0 ? -1.0f : 1.0f;
        tangents[v] = glm::vec4(tv, w);
    }
}

std::uint64_t geometryFingerprint(const Mesh& mesh) {
    // Word-wise multiply-xorshift; a few GB/s, so checking the cache costs far less than a rebuild.
    std::uint64_t h = 0x243F6A8885A308D3ull ^ (mesh.positions.size() * 0x9E3779B97F4A7C15ull) ^
                      mesh.indices.size();
    auto mix = [&h](std::uint64_t w) {
        h ^= w;
        h *= 0xFF51AFD7ED558CCDull;
        h ^= h >> 32;
    };
    for (const glm::vec3& p : mesh.positions) {
        std::uint32_t b[3];
        std::memcpy(b, &p, 12);
        for (std::uint32_t& x : b)
            if (x == 0x80000000u) x = 0;
        mix((std::uint64_t(b[0]) << 32) | b[1]);
        mix(b[2]);
    }
    const std::size_t n = mesh.indices.size();
    std::size_t i = 0;
    for (; i + 1 < n; i += 2)
        mix((std::uint64_t(mesh.indices[i]) << 32) | mesh.indices[i + 1]);
    if (i < n) mix(mesh.indices[i]);
    return h;
}

const Topology& Mesh::topology() const {
    return *sharedTopology();
}

std::shared_ptr<const Topology> Mesh::sharedTopology() const {
    std::uint64_t fingerprint = geometryFingerprint(*this);
    if (!m_topology || fingerprint != m_topologyFingerprint) {
        m_topology = std::make_shared<const Topology>(Topology::build(*this));
        m_topologyFingerprint = fingerprint;
    }
    return m_topology;
}

} // namespace kage::geometry
