#include "runtime/geometry/Lod.h"

#include "runtime/geometry/Bounds.h"
#include "runtime/geometry/Bvh.h"
#include "runtime/geometry/HalfEdge.h"
#include "runtime/geometry/internal/OpenMeshAdapter.h"

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <OpenMesh/Tools/Decimater/Observer.hh>

#include <algorithm>
#include <cmath>
#include <optional>

namespace kage::geometry {

namespace {

constexpr std::uint32_t kNone = 0xffffffffu;

/**
 * Binary decimation module that keeps UV seams and boundaries, and keeps each corner's source
 * vertex (its attributes) right through collapses.
 *
 * Corners are grouped into UV charts by their UV values (all one chart when the mesh has no
 * UVs); normal-only splits (hard edges) do not block collapses. A collapse v0 -> v1 removes v0.
 * It is legal when v0 is not on a boundary and either
 * * v0 is inside one chart and the two faces on the collapsed edge see the same UV at v1; or
 * * v0 lies on exactly one UV seam line (two charts, two seam edges) and v0v1 is one of them,
 *   so the seam stays a line.
 * Afterwards each corner that was at v0 takes the source vertex v1 has on the same side.
 */
template <class MeshT> class ModSeamsT : public OpenMesh::Decimater::ModBaseT<MeshT> {
public:
    DECIMATING_MODULE(ModSeamsT, MeshT, KageSeams);

    explicit ModSeamsT(MeshT& mesh) : Base(mesh, true) {}

    void configure(OpenMesh::HPropHandleT<std::uint32_t> corner, const geometry::Mesh* attributes,
                   bool keepSeams, bool keepBoundaries) {
        m_corner = corner;
        m_attributes = attributes;
        m_keepSeams = keepSeams;
        m_keepBoundaries = keepBoundaries;
    }

    float collapse_priority(const CollapseInfo& ci) override {
        return plan(ci) ? float(Base::LEGAL_COLLAPSE) : float(Base::ILLEGAL_COLLAPSE);
    }
    void preprocess_collapse(const CollapseInfo& ci) override { m_ready = plan(ci); }
    void postprocess_collapse(const CollapseInfo& ci) override {
        if (!m_ready) return;
        Mesh& mesh = Base::mesh();
        for (auto h : mesh.vih_range(ci.v1)) {
            if (mesh.is_boundary(h)) continue;
            std::uint32_t& k = mesh.property(m_corner, h);
            for (const auto& [from, to] : m_map)
                if (k == from) {
                    k = to;
                    break;
                }
        }
    }

private:
    bool sameChart(std::uint32_t a, std::uint32_t b) const {
        if (a == b) return true;
        const geometry::Mesh& m = *m_attributes;
        if (!m.uv0.empty() && (a >= m.uv0.size() || b >= m.uv0.size() || m.uv0[a] != m.uv0[b]))
            return false;
        if (!m.uv1.empty() && (a >= m.uv1.size() || b >= m.uv1.size() || m.uv1[a] != m.uv1[b]))
            return false;
        return true;
    }

    std::uint32_t cornerAt(OpenMesh::FaceHandle f, OpenMesh::VertexHandle v) {
        Mesh& mesh = Base::mesh();
        if (!f.is_valid()) return kNone;
        for (auto h : mesh.fh_range(f))
            if (mesh.to_vertex_handle(h) == v) return mesh.property(m_corner, h);
        return kNone;
    }

    /** Decides whether the collapse is legal and fills the corner remapping for it. */
    bool plan(const CollapseInfo& ci) {
        Mesh& mesh = Base::mesh();
        m_map.clear();
        bool boundary = mesh.is_boundary(ci.v0) || !ci.fl.is_valid() || !ci.fr.is_valid();
        if (boundary && m_keepBoundaries) return false;
        // Source vertices of the corners at v0, and their UV charts (at most two allowed).
        std::vector<std::uint32_t>& corners = m_cornersAtV0;
        corners.clear();
        std::uint32_t charts[2] = {kNone, kNone};
        int chartCount = 0;
        for (auto h : mesh.vih_range(ci.v0)) {
            if (mesh.is_boundary(h)) continue;
            std::uint32_t k = mesh.property(m_corner, h);
            if (std::find(corners.begin(), corners.end(), k) != corners.end()) continue;
            corners.push_back(k);
            bool known = false;
            for (int c = 0; c < chartCount; ++c)
                known = known || sameChart(k, charts[c]);
            if (known) continue;
            if (chartCount == 2) {
                if (m_keepSeams) return false; // UV seams meet here
                continue;
            }
            charts[chartCount++] = k;
        }
        std::uint32_t k0l = cornerAt(ci.fl, ci.v0), k0r = cornerAt(ci.fr, ci.v0);
        std::uint32_t k1l = cornerAt(ci.fl, ci.v1), k1r = cornerAt(ci.fr, ci.v1);
        if (k1l == kNone) k1l = k1r, k0l = k0r;
        if (k1r == kNone) k1r = k1l, k0r = k0l;
        if (k1l == kNone) return false;
        if (m_keepSeams && chartCount == 2) {
            // Exactly two UV-seam edges at v0, and v0v1 one of them.
            int seamEdges = 0;
            for (auto h : mesh.voh_range(ci.v0)) {
                auto opposite = mesh.opposite_halfedge_handle(h);
                if (mesh.is_boundary(h) || mesh.is_boundary(opposite)) continue;
                std::uint32_t here = mesh.property(
                    m_corner, mesh.prev_halfedge_handle(h)); // corner at v0 in face(h)
                std::uint32_t there =
                    mesh.property(m_corner, opposite); // corner at v0 in face(opposite)
                if (!sameChart(here, there)) ++seamEdges;
            }
            if (seamEdges != 2 || sameChart(k0l, k0r)) return false;
        } else if (m_keepSeams && !sameChart(k1l, k1r)) {
            return false; // the edge is a seam at v1's end only
        }
        // Each corner at v0 takes v1's source vertex on its side: the left face's chart or the
        // right's.
        for (std::uint32_t k : corners) {
            std::uint32_t to = k == k0l                                    ? k1l
                               : k == k0r                                  ? k1r
                               : (sameChart(k, k0l) || !sameChart(k, k0r)) ? k1l
                                                                           : k1r;
            m_map.emplace_back(k, to);
        }
        return true;
    }

    OpenMesh::HPropHandleT<std::uint32_t> m_corner;
    const geometry::Mesh* m_attributes = nullptr;
    bool m_keepSeams = true, m_keepBoundaries = true, m_ready = false;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> m_map;
    std::vector<std::uint32_t> m_cornersAtV0;
};

struct SamplePoints {
    std::vector<glm::vec3> points;
};

std::vector<glm::vec3> samplesOf(const Mesh& mesh, std::size_t budget) {
    std::vector<glm::vec3> out;
    const std::size_t n = mesh.vertexCount(), t = mesh.triangleCount();
    if (budget == 0) budget = 200000;
    std::size_t total = n + 4 * t;
    std::size_t stride = std::max<std::size_t>(1, (total + budget - 1) / budget);
    out.reserve(total / stride + 1);
    for (std::size_t v = 0; v < n; v += stride)
        out.push_back(mesh.positions[v]);
    // Centroid and edge midpoints: where a coarse surface pulls away from a fine one.
    for (std::size_t i = 0; i < t; i += stride) {
        glm::uvec3 f = mesh.triangle(i);
        if (f.x >= n || f.y >= n || f.z >= n) continue;
        const glm::vec3 &a = mesh.positions[f.x], &b = mesh.positions[f.y],
                        &c = mesh.positions[f.z];
        out.push_back((a + b + c) / 3.0f);
        out.push_back((a + b) * 0.5f);
        out.push_back((b + c) * 0.5f);
        out.push_back((c + a) * 0.5f);
    }
    return out;
}

/** Reports progress and asks whether to go on; no callback: always go on. */
using Progress = std::function<bool(float)>;

float oneSided(const std::vector<glm::vec3>& samples, const Bvh& target,
               const Progress& progress = {}, float from = 0.0f, float to = 1.0f,
               bool* cancelled = nullptr) {
    float worst = 0.0f;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const glm::vec3& p = samples[i];
        if (progress && i % 2048 == 0 &&
            !progress(from + (to - from) * float(i) / float(samples.size()))) {
            if (cancelled) *cancelled = true;
            return worst;
        }
        ClosestPoint c = target.closestPoint(p);
        if (std::isfinite(c.distance)) worst = std::max(worst, c.distance);
    }
    return worst;
}

/** Forwards the decimater's steps to LodOptions::progress; its answer stops the decimation. */
class ProgressObserver : public OpenMesh::Decimater::Observer {
public:
    ProgressObserver(const Progress& progress, std::size_t collapses, float share)
        : Observer(256), m_progress(progress), m_collapses(std::max<std::size_t>(1, collapses)),
          m_share(share) {}
    void notify(std::size_t step) override {
        m_go = m_progress(m_share * std::min(1.0f, float(step) / float(m_collapses)));
    }
    bool abort() const override { return !m_go; }
    bool cancelled() const { return !m_go; }

private:
    const Progress& m_progress;
    std::size_t m_collapses;
    float m_share;
    bool m_go = true;
};

} // namespace

float hausdorffDistance(const Mesh& a, const Mesh& b, std::size_t samples) {
    if (a.empty() || b.empty())
        return a.empty() && b.empty() ? 0.0f : std::numeric_limits<float>::infinity();
    Bvh bvhA = Bvh::build(a), bvhB = Bvh::build(b);
    return std::max(oneSided(samplesOf(a, samples), bvhB), oneSided(samplesOf(b, samples), bvhA));
}

float lodSwitchDistance(float geometricError, float pixels, float verticalFovRadians,
                        float viewportHeightPixels) {
    if (!(pixels > 0) || !(verticalFovRadians > 0) || !(viewportHeightPixels > 0)) return 0.0f;
    // An object of size s at distance d covers s * H / (2 d tan(fov / 2)) pixels.
    return geometricError * viewportHeightPixels /
           (2.0f * std::tan(verticalFovRadians * 0.5f) * pixels);
}

LodLevel generateLod(const Mesh& mesh, const LodOptions& options) {
    LodLevel level;
    const Progress& progress = options.progress;
    auto cancel = [&level] {
        LodLevel empty;
        empty.targetTriangles = level.targetTriangles;
        empty.cancelled = true;
        level = std::move(empty);
        return level;
    };
    const std::size_t input = mesh.triangleCount();
    float ratio = std::clamp(options.ratio, 0.0f, 1.0f);
    level.targetTriangles =
        options.targetTriangles > 0
            ? std::min(options.targetTriangles, input)
            : static_cast<std::size_t>(std::llround(static_cast<double>(input) * ratio));
    if (progress && !progress(0.0f)) return cancel();
    if (level.targetTriangles >= input || input == 0) {
        level.mesh = mesh;
        if (progress && !progress(1.0f)) return cancel();
        return level;
    }

    HalfEdgeMesh halfEdge = toHalfEdge(mesh);
    HalfEdgeMesh::Impl& he = halfEdge.impl();
    OMesh& om = he.mesh;
    om.request_vertex_status();
    om.request_edge_status();
    om.request_face_status();
    om.request_face_normals();
    om.update_face_normals();

    // Faces kept aside (degenerate) are not decimated; count them against the target.
    std::size_t aside = he.degenerate.size();
    std::size_t targetFaces = level.targetTriangles > aside ? level.targetTriangles - aside : 1;
    // The decimation is about 80% of the work; the error estimate's two passes the rest.
    constexpr float kDecimationShare = 0.8f;
    {
        using Decimater = OpenMesh::Decimater::DecimaterT<OMesh>;
        Decimater decimater(om);
        OpenMesh::Decimater::ModQuadricT<OMesh>::Handle quadric;
        OpenMesh::Decimater::ModNormalFlippingT<OMesh>::Handle flipping;
        ModSeamsT<OMesh>::Handle seams;
        decimater.add(quadric);
        decimater.add(flipping);
        decimater.add(seams);
        decimater.module(quadric).unset_max_err();
        decimater.module(seams).configure(he.cornerVertex, &he.attributes, options.keepSeams,
                                          options.keepBoundaries);
        // A collapse removes two faces (one at a boundary).
        std::size_t faces = om.n_faces();
        std::size_t collapses = faces > targetFaces ? (faces - targetFaces) / 2 : 1;
        std::optional<ProgressObserver> observer;
        if (progress) {
            observer.emplace(progress, collapses, kDecimationShare);
            decimater.set_observer(&*observer);
        }
        if (decimater.initialize()) decimater.decimate_to_faces(0, targetFaces);
        decimater.set_observer(nullptr);
        if (observer && observer->cancelled()) return cancel();
    }
    if (progress && !progress(kDecimationShare)) return cancel();
    om.garbage_collection();
    level.mesh = fromHalfEdge(halfEdge);
    if (progress) {
        bool cancelled = false;
        if (mesh.empty() || level.mesh.empty()) {
            level.geometricError = hausdorffDistance(mesh, level.mesh, options.errorSamples);
        } else {
            Bvh full = Bvh::build(mesh), coarse = Bvh::build(level.mesh);
            const float half = kDecimationShare + (1.0f - kDecimationShare) * 0.5f;
            float there = oneSided(samplesOf(mesh, options.errorSamples), coarse, progress,
                                   kDecimationShare, half, &cancelled);
            float back = cancelled ? 0.0f
                                   : oneSided(samplesOf(level.mesh, options.errorSamples), full,
                                              progress, half, 1.0f, &cancelled);
            level.geometricError = std::max(there, back);
        }
        if (cancelled || !progress(1.0f)) return cancel();
    } else {
        level.geometricError = hausdorffDistance(mesh, level.mesh, options.errorSamples);
    }
    float radius = computeBoundingSphere(mesh).radius;
    level.relativeError = radius > 0 ? level.geometricError / radius : 0.0f;
    return level;
}

} // namespace kage::geometry
