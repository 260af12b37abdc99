#include "runtime/geometry/Primitives.h"

#include "runtime/geometry/Topology.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace kage::geometry {

namespace {

/** Position and normal of a surface point, from grid coordinates. */
struct SurfacePoint {
    glm::vec3 position;
    glm::vec3 normal;
};

/**
 * Adds a (cols+1) x (rows+1) vertex grid and its cells. The surface function must give
 * dP/di x dP/dj pointing outward (or `flip` set). Triangles whose corners coincide (a sphere's
 * pole row) are left out.
 */
template <class Surface>
void addGrid(Mesh& mesh, int cols, int rows, bool flip, std::uint32_t submesh, Surface surface) {
    const std::uint32_t base = static_cast<std::uint32_t>(mesh.positions.size());
    for (int j = 0; j <= rows; ++j) {
        for (int i = 0; i <= cols; ++i) {
            SurfacePoint s = surface(i, j);
            mesh.positions.push_back(s.position);
            mesh.normals.push_back(s.normal);
            float u = static_cast<float>(i) / static_cast<float>(cols);
            float v = static_cast<float>(j) / static_cast<float>(rows);
            mesh.uv0.push_back(flip ? glm::vec2(1.0f - u, v) : glm::vec2(u, v));
        }
    }
    auto at = [&](int i, int j) { return base + static_cast<std::uint32_t>(j * (cols + 1) + i); };
    auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        const glm::vec3 &pa = mesh.positions[a], &pb = mesh.positions[b], &pc = mesh.positions[c];
        if (pa == pb || pb == pc || pc == pa) return;
        if (flip) std::swap(b, c);
        mesh.addTriangle(a, b, c, submesh);
    };
    for (int j = 0; j < rows; ++j) {
        for (int i = 0; i < cols; ++i) {
            add(at(i, j), at(i + 1, j), at(i + 1, j + 1));
            add(at(i, j), at(i + 1, j + 1), at(i, j + 1));
        }
    }
}

/** k of n mapped to [-half, half]; sign-symmetric (value(n - k) == -value(k) bit for bit). */
float symmetric(int k, int n, float half) {
    return static_cast<float>(static_cast<double>(2 * k - n) / static_cast<double>(n) *
                              static_cast<double>(half));
}

/** k of n mapped to [a, b] with exact end points. */
float spanValue(int k, int n, float a, float b) {
    if (k <= 0) return a;
    if (k >= n) return b;
    return static_cast<float>(a + (static_cast<double>(b) - a) * k / n);
}

/** Angle direction of step i of n around y; i is wrapped so seam columns repeat the first. */
glm::dvec2 around(int i, int n) {
    int k = ((i % n) + n) % n;
    double angle = 2.0 * std::numbers::pi * k / n;
    return {std::cos(angle), std::sin(angle)};
}

Mesh finish(Mesh mesh, const PrimitiveOptions& options) {
    mesh.removeUnusedVertices(); // a sphere's pole rows have one corner no triangle uses
    if (options.uvSeams) {
        mesh.computeTangents();
    } else {
        weldPositions(mesh);
    }
    return mesh;
}

Mesh startMesh(const PrimitiveOptions& options, const char* defaultName) {
    Mesh mesh;
    mesh.submeshes.push_back(
        {options.submeshName.empty() ? defaultName : options.submeshName, options.material});
    return mesh;
}

} // namespace

Mesh makeBox(glm::vec3 size, int segments, const PrimitiveOptions& options) {
    segments = std::max(1, segments);
    Mesh mesh = startMesh(options, "box");
    const glm::vec3 half = size * 0.5f;
    struct Face {
        int normalAxis;
        float normalSign;
        int uAxis;
        float uSign;
        int vAxis;
        float vSign;
    };
    // u x v == n for each face, so the grid winds counter-clockwise seen from outside.
    const Face faces[6] = {{0, +1, 2, -1, 1, +1}, {0, -1, 2, +1, 1, +1}, {1, +1, 0, +1, 2, -1},
                           {1, -1, 0, +1, 2, +1}, {2, +1, 0, +1, 1, +1}, {2, -1, 0, -1, 1, +1}};
    for (const Face& f : faces) {
        addGrid(mesh, segments, segments, false, 0, [&](int i, int j) {
            glm::vec3 p(0), n(0);
            p[f.normalAxis] = f.normalSign * half[f.normalAxis];
            n[f.normalAxis] = f.normalSign;
            // Negating a sign-symmetric value keeps shared edge points bit-identical.
            p[f.uAxis] = f.uSign * symmetric(i, segments, half[f.uAxis]);
            p[f.vAxis] = f.vSign * symmetric(j, segments, half[f.vAxis]);
            return SurfacePoint{p, n};
        });
    }
    return finish(std::move(mesh), options);
}

Mesh makeSphere(float radius, int segments, int rings, const PrimitiveOptions& options) {
    segments = std::max(3, segments);
    rings = std::max(2, rings);
    Mesh mesh = startMesh(options, "sphere");
    addGrid(mesh, segments, rings, false, 0, [&](int i, int j) {
        if (j == 0) return SurfacePoint{{0, radius, 0}, {0, 1, 0}};
        if (j == rings) return SurfacePoint{{0, -radius, 0}, {0, -1, 0}};
        double theta = std::numbers::pi * j / rings;
        glm::dvec2 d = around(i, segments);
        glm::dvec3 n(std::sin(theta) * d.x, std::cos(theta), std::sin(theta) * d.y);
        return SurfacePoint{glm::vec3(n * static_cast<double>(radius)), glm::vec3(n)};
    });
    // The sphere's v runs from the top down; flip it so v = 1 is the north pole like most tools.
    for (glm::vec2& uv : mesh.uv0)
        uv.y = 1.0f - uv.y;
    return finish(std::move(mesh), options);
}

Mesh makeTorus(float majorRadius, float minorRadius, int majorSegments, int minorSegments,
               const PrimitiveOptions& options) {
    majorSegments = std::max(3, majorSegments);
    minorSegments = std::max(3, minorSegments);
    Mesh mesh = startMesh(options, "torus");
    addGrid(mesh, majorSegments, minorSegments, false, 0, [&](int i, int j) {
        glm::dvec2 major = around(i, majorSegments);
        glm::dvec2 minor = around(j, minorSegments);
        double ring = majorRadius + minorRadius * minor.x;
        glm::dvec3 p(ring * major.x, minorRadius * minor.y, -ring * major.y);
        glm::dvec3 n(minor.x * major.x, minor.y, -minor.x * major.y);
        return SurfacePoint{glm::vec3(p), glm::vec3(n)};
    });
    return finish(std::move(mesh), options);
}

Mesh makeTube(float outerRadius, float innerRadius, float height, int segments, int heightSegments,
              const PrimitiveOptions& options) {
    segments = std::max(3, segments);
    heightSegments = std::max(1, heightSegments);
    if (innerRadius > outerRadius) std::swap(innerRadius, outerRadius);
    Mesh mesh = startMesh(options, "tube");
    const float top = height * 0.5f, bottom = -height * 0.5f;
    // Every ring point goes through this one formula so walls and caps weld exactly.
    auto ringPoint = [&](double radius, int i, float y) {
        glm::dvec2 d = around(i, segments);
        return glm::vec3(static_cast<float>(radius * d.x), y, static_cast<float>(-radius * d.y));
    };
    auto radial = [&](int i) {
        glm::dvec2 d = around(i, segments);
        return glm::vec3(static_cast<float>(d.x), 0.0f, static_cast<float>(-d.y));
    };
    addGrid(mesh, segments, heightSegments, false, 0, [&](int i, int j) {
        return SurfacePoint{ringPoint(outerRadius, i, spanValue(j, heightSegments, bottom, top)),
                            radial(i)};
    });
    addGrid(mesh, segments, heightSegments, true, 0, [&](int i, int j) {
        return SurfacePoint{ringPoint(innerRadius, i, spanValue(j, heightSegments, bottom, top)),
                            -radial(i)};
    });
    addGrid(mesh, segments, 1, true, 0, [&](int i, int j) {
        return SurfacePoint{ringPoint(j == 0 ? innerRadius : outerRadius, i, top), {0, 1, 0}};
    });
    addGrid(mesh, segments, 1, false, 0, [&](int i, int j) {
        return SurfacePoint{ringPoint(j == 0 ? innerRadius : outerRadius, i, bottom), {0, -1, 0}};
    });
    return finish(std::move(mesh), options);
}

void weldPositions(Mesh& mesh) {
    Topology topology = Topology::build(mesh);
    const std::size_t points = topology.pointCount();
    Mesh welded;
    welded.positions.resize(points);
    for (std::uint32_t p = 0; p < points; ++p)
        welded.positions[p] = topology.pointPosition(p);
    if (mesh.normals.size() == mesh.positions.size()) {
        std::vector<glm::vec3> sum(points, glm::vec3(0));
        for (std::size_t v = 0; v < mesh.positions.size(); ++v)
            sum[topology.pointOfVertex(static_cast<std::uint32_t>(v))] += mesh.normals[v];
        for (glm::vec3& n : sum) {
            float length = glm::length(n);
            n = length > 0 ? n / length : glm::vec3(0, 0, 1);
        }
        welded.normals = std::move(sum);
    }
    // Colours and skinning belong to the position, not the corner: keep the first vertex's value.
    auto keepFirst = [&](const auto& source, auto& target) {
        if (source.size() != mesh.positions.size()) return;
        target.resize(points);
        std::vector<char> done(points, 0);
        for (std::size_t v = 0; v < source.size(); ++v) {
            std::uint32_t p = topology.pointOfVertex(static_cast<std::uint32_t>(v));
            if (!done[p]) target[p] = source[v], done[p] = 1;
        }
    };
    keepFirst(mesh.colors, welded.colors);
    keepFirst(mesh.skinWeights, welded.skinWeights);
    keepFirst(mesh.skinJoints, welded.skinJoints);
    welded.indices.resize(mesh.indices.size());
    for (std::size_t i = 0; i < mesh.indices.size(); ++i)
        welded.indices[i] = mesh.indices[i] < mesh.positions.size()
                                ? topology.pointOfVertex(mesh.indices[i])
                                : mesh.indices[i];
    welded.triangleSubmesh = std::move(mesh.triangleSubmesh);
    welded.submeshes = std::move(mesh.submeshes);
    mesh = std::move(welded);
}

double signedVolume(const Mesh& mesh) {
    double sum = 0;
    const std::size_t n = mesh.positions.size();
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        glm::uvec3 f = mesh.triangle(t);
        if (f.x >= n || f.y >= n || f.z >= n) continue;
        glm::dvec3 a(mesh.positions[f.x]), b(mesh.positions[f.y]), c(mesh.positions[f.z]);
        sum += glm::dot(a, glm::cross(b, c));
    }
    return sum / 6.0;
}

double surfaceArea(const Mesh& mesh) {
    double sum = 0;
    const std::size_t n = mesh.positions.size();
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        glm::uvec3 f = mesh.triangle(t);
        if (f.x >= n || f.y >= n || f.z >= n) continue;
        glm::dvec3 a(mesh.positions[f.x]), b(mesh.positions[f.y]), c(mesh.positions[f.z]);
        sum += 0.5 * glm::length(glm::cross(b - a, c - a));
    }
    return sum;
}

} // namespace kage::geometry
