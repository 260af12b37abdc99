#include "runtime/cutting/PlaneCutter.h"

#include "runtime/cutting/internal/CutJob.h"
#include "runtime/cutting/internal/CutStagesPieces.h"
#include "runtime/cutting/internal/CutStagesSurface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

namespace kage::cutting {

using geometry::Mesh;
using geometry::Topology;

// The scratch buffers and every stage of a cut are in internal/ (this file's translation unit
// only, compiled with -O3).
struct PlaneCutter::Scratch : detail::CutScratch {};

PlaneCutter::PlaneCutter() : m_scratch(std::make_unique<Scratch>()) {}
PlaneCutter::~PlaneCutter() = default;
PlaneCutter::PlaneCutter(PlaneCutter&&) noexcept = default;
PlaneCutter& PlaneCutter::operator=(PlaneCutter&&) noexcept = default;

CutPlane CutPlane::fromWorld(const glm::dvec3& worldPoint, const glm::dvec3& worldNormal,
                             const glm::dmat4& objectToWorld) {
    // x_world = M x + t. n . x_world = d  <=>  (M^T n) . x = d - n . t: the normal maps by the
    // transpose of the linear part, the point by the inverse transform.
    glm::dmat3 linear(objectToWorld);
    CutPlane plane;
    plane.point = glm::dvec3(glm::inverse(objectToWorld) * glm::dvec4(worldPoint, 1.0));
    plane.normal = glm::transpose(linear) * worldNormal;
    return plane;
}

MassProperties computeMassProperties(const Mesh& mesh, const glm::dvec3& reference) {
    double volume6 = 0;
    glm::dvec3 moment(0.0);
    const std::size_t n = mesh.positions.size();
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
        if (i0 >= n || i1 >= n || i2 >= n) continue;
        glm::dvec3 a = glm::dvec3(mesh.positions[i0]) - reference;
        glm::dvec3 b = glm::dvec3(mesh.positions[i1]) - reference;
        glm::dvec3 c = glm::dvec3(mesh.positions[i2]) - reference;
        double v6 = glm::dot(a, glm::cross(b, c));
        volume6 += v6;
        moment += v6 * (a + b + c);
    }
    MassProperties p;
    p.volume = volume6 / 6.0;
    p.centerOfMass = volume6 != 0 ? reference + moment / (4.0 * volume6) : reference;
    return p;
}

double windingNumber(const Mesh& mesh, const glm::dvec3& point) {
    // Van Oosterom-Strackee solid angle of each triangle, summed over 4 pi.
    double total = 0;
    const std::size_t n = mesh.positions.size();
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
        if (i0 >= n || i1 >= n || i2 >= n) continue;
        glm::dvec3 a = glm::dvec3(mesh.positions[i0]) - point;
        glm::dvec3 b = glm::dvec3(mesh.positions[i1]) - point;
        glm::dvec3 c = glm::dvec3(mesh.positions[i2]) - point;
        double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
        double numerator = glm::dot(a, glm::cross(b, c));
        double denominator =
            la * lb * lc + glm::dot(a, b) * lc + glm::dot(b, c) * la + glm::dot(c, a) * lb;
        if (numerator == 0 && denominator == 0) continue;
        total += 2.0 * std::atan2(numerator, denominator);
    }
    return total / (4.0 * 3.14159265358979323846);
}

CutResult PlaneCutter::cut(const Mesh& mesh, const CutPlane& plane, const CutOptions& options) {
    return cut(mesh, mesh.topology(), plane, options);
}

CutResult PlaneCutter::cut(const Mesh& mesh, const Topology& topology, const CutPlane& plane,
                           const CutOptions& options) {
    m_scratch->forcedOnPlane.clear();
    return cutAttempt(mesh, topology, plane, options, 0);
}

CutResult PlaneCutter::cutAttempt(const Mesh& mesh, const Topology& topology, const CutPlane& plane,
                                  const CutOptions& options, int attempt) {
    detail::CutScratch& s = *m_scratch;
    // Whichever way the cut ends, the dense lookups go back to all kNone.
    struct LookupGuard {
        detail::CutScratch& s;
        ~LookupGuard() { s.resetLookups(); }
    } lookupGuard{s};
    // Each stage that returns false has finished job.result: an error, or the input as its only
    // piece (the plane missed or only touched it).
    detail::CutJob job(s, mesh, topology, plane, options);
    s.crossedOnto.clear();
    if (!job.checkInput() || !job.classifyPoints() || !job.classifyTriangles() ||
        !job.splitSpecialTriangles())
        return std::move(job.result);
    if (!s.crossedOnto.empty() && attempt < 8) {
        // An edge crossing rounded onto an end of its edge (floats far from the origin): cut
        // again with those ends on the plane.
        s.resetLookups();
        s.forcedOnPlane.insert(s.forcedOnPlane.end(), s.crossedOnto.begin(), s.crossedOnto.end());
        return cutAttempt(mesh, topology, plane, options, attempt + 1);
    }
    if (job.joinOnPlaneEdges() && attempt < 4) {
        // The plane contains a concave edge whose faces are both on one side: move it along its
        // normal by a few tolerances and cut again.
        s.resetLookups(); // the next attempt reuses them
        const double step = std::max({job.tolerance, topology.halfExtent() * 0x1p-20, 1e-30}) *
                            (2.5 + 3.0 * attempt);
        CutPlane moved = plane;
        moved.point += job.n * step;
        CutResult again = cutAttempt(mesh, topology, moved, options, attempt + 1);
        if (attempt == 0 && again.ok) {
            std::ostringstream note;
            note << "the plane touched a concave edge and was moved along its normal by "
                 << step * (attempt + 1) << " or more";
            again.notes.push_back(note.str());
        }
        return again;
    }
    job.weldCutPoints();
    if (!job.beginCut()) return std::move(job.result);
    job.peelOpenChains();
    job.projectCapPoints();
    job.countLoops();
    job.triangulateCap();
    if (!job.preparePieces()) return std::move(job.result);
    job.numberVertices();
    if (!job.writeTriangles()) return std::move(job.result);
    job.computeCapUvFrame();
    job.writeCap();
    job.markOpenPieces();
    job.resolveMadeVertices();
    job.deriveUncutSums();
    job.assemblePieces();
    job.mergeCavities();
    job.checkPieces();
    job.orderPieces();
    job.findFixedPoint();
    if (job.brokenByRounding && attempt < 8) {
        // Rounded cut points welded into a piece that is not closed (a mesh far from the origin,
        // where floats are coarse): move the plane by a few float spacings and cut again.
        const float far = std::max(job.maxAbs, 1e-30f);
        const double spacing =
            double(std::nextafter(far, std::numeric_limits<float>::infinity())) - double(far);
        const double step = spacing * (1.5 + attempt);
        s.resetLookups();
        CutPlane moved = plane;
        moved.point += job.n * step;
        CutResult again = cutAttempt(mesh, topology, moved, options, attempt + 1);
        if (again.ok) {
            std::ostringstream note;
            note << "cut points rounded to 32-bit floats would have left a piece open: the plane "
                    "was moved along its normal by "
                 << step << " or more";
            again.notes.push_back(note.str());
        }
        return again;
    }
    return std::move(job.result);
}

} // namespace kage::cutting
