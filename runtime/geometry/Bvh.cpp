#include "runtime/geometry/Bvh.h"

#include <algorithm>
#include <cmath>

namespace kage::geometry {

namespace {

constexpr int kBins = 12;
constexpr std::uint32_t kLeafSize = 4;
// Ize's robust traversal: growing the far slab distance by 2 * gamma(3) keeps rounding from
// culling a box the ray does touch.
constexpr float kFarScale = 1.0f + 2.0f * 3.0f * std::numeric_limits<float>::epsilon() /
                                       (1.0f - 3.0f * std::numeric_limits<float>::epsilon());

struct BuildItem {
    Aabb box;
    glm::vec3 centroid;
    std::uint32_t triangle;
};

/** Entry and exit distances of a ray through a box, or false. */
bool slab(const Aabb& box, const glm::vec3& origin, const glm::vec3& inverse, float tMin,
          float tMax, float& tNear) {
    float lo = tMin, hi = tMax;
    for (int k = 0; k < 3; ++k) {
        float t0 = (box.min[k] - origin[k]) * inverse[k];
        float t1 = (box.max[k] - origin[k]) * inverse[k];
        if (std::isnan(t0) || std::isnan(t1))
            continue; // ray in the slab's plane, parallel to it: no constraint
        if (t0 > t1) std::swap(t0, t1);
        lo = std::max(lo, t0);
        hi = std::min(hi, t1 * kFarScale);
        if (lo > hi) return false;
    }
    tNear = lo;
    return true;
}

float boxDistanceSquared(const Aabb& box, const glm::vec3& p) {
    glm::vec3 d = glm::max(glm::max(box.min - p, p - box.max), glm::vec3(0));
    return glm::dot(d, d);
}

/** Closest point on triangle abc to p (Ericson, Real-Time Collision Detection 5.1.5). */
glm::vec3 closestOnTriangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                            const glm::vec3& c) {
    glm::vec3 ab = b - a, ac = c - a, ap = p - a;
    float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return a;
    glm::vec3 bp = p - b;
    float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return b;
    float vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
    glm::vec3 cp = p - c;
    float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return c;
    float vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
    float va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    float denom = va + vb + vc;
    if (!(std::abs(denom) > 0)) return a; // degenerate triangle
    float v = vb / denom, w = vc / denom;
    return a + ab * v + ac * w;
}

} // namespace

std::optional<RayHit> Bvh::intersect(const Ray& ray, const glm::vec3& a, const glm::vec3& b,
                                     const glm::vec3& c) {
    glm::vec3 e1 = b - a, e2 = c - a;
    glm::vec3 p = glm::cross(ray.direction, e2);
    float det = glm::dot(e1, p);
    if (!(std::abs(det) > 0)) return std::nullopt; // parallel or degenerate
    float inv = 1.0f / det;
    glm::vec3 s = ray.origin - a;
    float u = glm::dot(s, p) * inv;
    if (u < 0 || u > 1) return std::nullopt;
    glm::vec3 q = glm::cross(s, e1);
    float v = glm::dot(ray.direction, q) * inv;
    if (v < 0 || u + v > 1) return std::nullopt;
    float t = glm::dot(e2, q) * inv;
    if (!(t >= ray.tMin && t <= ray.tMax)) return std::nullopt;
    return RayHit{0, t, {u, v}};
}

Bvh Bvh::build(const Mesh& mesh) {
    Bvh bvh;
    const std::size_t n = mesh.vertexCount();
    std::vector<BuildItem> items;
    items.reserve(mesh.triangleCount());
    for (std::uint32_t t = 0; t < mesh.triangleCount(); ++t) {
        glm::uvec3 f = mesh.triangle(t);
        if (f.x >= n || f.y >= n || f.z >= n) continue;
        BuildItem item;
        item.box.extend(mesh.positions[f.x]);
        item.box.extend(mesh.positions[f.y]);
        item.box.extend(mesh.positions[f.z]);
        item.centroid = item.box.center();
        item.triangle = t;
        items.push_back(item);
    }
    if (items.empty()) return bvh;
    bvh.m_nodes.reserve(2 * items.size() / kLeafSize + 1);

    struct Task {
        std::uint32_t node, begin, end;
    };
    bvh.m_nodes.push_back({});
    std::vector<Task> stack{{0, 0, static_cast<std::uint32_t>(items.size())}};
    while (!stack.empty()) {
        Task task = stack.back();
        stack.pop_back();
        Aabb box, centroids;
        for (std::uint32_t i = task.begin; i < task.end; ++i) {
            box.extend(items[i].box);
            centroids.extend(items[i].centroid);
        }
        bvh.m_nodes[task.node].bounds = box;
        std::uint32_t count = task.end - task.begin;
        auto makeLeaf = [&] {
            bvh.m_nodes[task.node].first = task.begin;
            bvh.m_nodes[task.node].count = count;
        };
        if (count <= kLeafSize) {
            makeLeaf();
            continue;
        }
        // Binned SAH over the axis of widest centroid spread.
        glm::vec3 extent = centroids.size();
        int axis =
            extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
        std::uint32_t mid = task.begin;
        if (extent[axis] > 0) {
            struct Bin {
                Aabb box;
                std::uint32_t count = 0;
            } bins[kBins];
            float scale = kBins / extent[axis];
            auto binOf = [&](const BuildItem& item) {
                int b = static_cast<int>((item.centroid[axis] - centroids.min[axis]) * scale);
                return std::clamp(b, 0, kBins - 1);
            };
            for (std::uint32_t i = task.begin; i < task.end; ++i) {
                Bin& bin = bins[binOf(items[i])];
                bin.box.extend(items[i].box);
                bin.count++;
            }
            float rightArea[kBins];
            std::uint32_t rightCount[kBins];
            Aabb acc;
            std::uint32_t accCount = 0;
            for (int b = kBins - 1; b > 0; --b) {
                acc.extend(bins[b].box);
                accCount += bins[b].count;
                rightArea[b] = acc.empty() ? 0 : acc.surfaceArea();
                rightCount[b] = accCount;
            }
            float bestCost = std::numeric_limits<float>::infinity();
            int bestSplit = -1;
            Aabb left;
            std::uint32_t leftCount = 0;
            for (int b = 0; b < kBins - 1; ++b) {
                left.extend(bins[b].box);
                leftCount += bins[b].count;
                if (leftCount == 0 || rightCount[b + 1] == 0) continue;
                float cost = left.surfaceArea() * leftCount + rightArea[b + 1] * rightCount[b + 1];
                if (cost < bestCost) bestCost = cost, bestSplit = b;
            }
            if (bestSplit >= 0) {
                auto it =
                    std::partition(items.begin() + task.begin, items.begin() + task.end,
                                   [&](const BuildItem& item) { return binOf(item) <= bestSplit; });
                mid = static_cast<std::uint32_t>(it - items.begin());
            }
        }
        if (mid == task.begin || mid == task.end) {
            // All centroids in one place (or one bin): split the range in half by order.
            mid = task.begin + count / 2;
            std::nth_element(items.begin() + task.begin, items.begin() + mid,
                             items.begin() + task.end, [&](const BuildItem& a, const BuildItem& b) {
                                 return a.centroid[axis] < b.centroid[axis];
                             });
        }
        std::uint32_t left = static_cast<std::uint32_t>(bvh.m_nodes.size());
        bvh.m_nodes.push_back({});
        bvh.m_nodes.push_back({});
        bvh.m_nodes[task.node].first = left;
        bvh.m_nodes[task.node].count = 0;
        stack.push_back({left + 1, mid, task.end});
        stack.push_back({left, task.begin, mid});
    }
    bvh.m_order.resize(items.size());
    bvh.m_corners.resize(items.size() * 3);
    for (std::size_t i = 0; i < items.size(); ++i) {
        std::uint32_t t = items[i].triangle;
        bvh.m_order[i] = t;
        glm::uvec3 f = mesh.triangle(t);
        bvh.m_corners[3 * i] = mesh.positions[f.x];
        bvh.m_corners[3 * i + 1] = mesh.positions[f.y];
        bvh.m_corners[3 * i + 2] = mesh.positions[f.z];
    }
    return bvh;
}

std::optional<RayHit> Bvh::raycast(const Ray& ray) const {
    if (m_nodes.empty()) return std::nullopt;
    glm::vec3 inverse = 1.0f / ray.direction;
    std::optional<RayHit> best;
    float tMax = ray.tMax;
    std::vector<std::uint32_t> stack;
    stack.reserve(64);
    stack.push_back(0);
    float tNear;
    while (!stack.empty()) {
        const Node& node = m_nodes[stack.back()];
        stack.pop_back();
        if (!slab(node.bounds, ray.origin, inverse, ray.tMin, tMax, tNear)) continue;
        if (node.count > 0) {
            Ray bounded = ray;
            bounded.tMax = tMax;
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
                std::optional<RayHit> hit = intersect(bounded, m_corners[3 * i],
                                                      m_corners[3 * i + 1], m_corners[3 * i + 2]);
                if (!hit) continue;
                hit->triangle = m_order[i];
                if (!best || hit->t < best->t ||
                    (hit->t == best->t && hit->triangle < best->triangle)) {
                    best = hit;
                    tMax = hit->t;
                }
            }
        } else {
            // Visit the nearer child first so the far one is usually culled.
            float nearLeft = 0, nearRight = 0;
            bool hitLeft =
                slab(m_nodes[node.first].bounds, ray.origin, inverse, ray.tMin, tMax, nearLeft);
            bool hitRight = slab(m_nodes[node.first + 1].bounds, ray.origin, inverse, ray.tMin,
                                 tMax, nearRight);
            if (hitLeft && hitRight) {
                bool leftFirst = nearLeft <= nearRight;
                stack.push_back(leftFirst ? node.first + 1 : node.first);
                stack.push_back(leftFirst ? node.first : node.first + 1);
            } else if (hitLeft) {
                stack.push_back(node.first);
            } else if (hitRight) {
                stack.push_back(node.first + 1);
            }
        }
    }
    return best;
}

bool Bvh::occluded(const Ray& ray) const {
    if (m_nodes.empty()) return false;
    glm::vec3 inverse = 1.0f / ray.direction;
    std::vector<std::uint32_t> stack{0};
    float tNear;
    while (!stack.empty()) {
        const Node& node = m_nodes[stack.back()];
        stack.pop_back();
        if (!slab(node.bounds, ray.origin, inverse, ray.tMin, ray.tMax, tNear)) continue;
        if (node.count > 0) {
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
                if (intersect(ray, m_corners[3 * i], m_corners[3 * i + 1], m_corners[3 * i + 2]))
                    return true;
        } else {
            stack.push_back(node.first);
            stack.push_back(node.first + 1);
        }
    }
    return false;
}

std::vector<std::uint32_t> Bvh::trianglesOnPlane(const Plane& plane) const {
    std::vector<std::uint32_t> out;
    if (m_nodes.empty()) return out;
    std::vector<std::uint32_t> stack{0};
    while (!stack.empty()) {
        const Node& node = m_nodes[stack.back()];
        stack.pop_back();
        glm::vec3 c = node.bounds.center(), h = node.bounds.size() * 0.5f;
        float reach = std::abs(plane.normal.x) * h.x + std::abs(plane.normal.y) * h.y +
                      std::abs(plane.normal.z) * h.z;
        // Box test padded by a relative epsilon so a rounding error never drops a touching
        // triangle.
        float d = plane.signedDistance(c);
        if (std::abs(d) > reach * (1.0f + 1e-5f) + 1e-30f) continue;
        if (node.count > 0) {
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
                float d0 = plane.signedDistance(m_corners[3 * i]),
                      d1 = plane.signedDistance(m_corners[3 * i + 1]),
                      d2 = plane.signedDistance(m_corners[3 * i + 2]);
                bool allAbove = d0 > 0 && d1 > 0 && d2 > 0, allBelow = d0 < 0 && d1 < 0 && d2 < 0;
                if (!allAbove && !allBelow) out.push_back(m_order[i]);
            }
        } else {
            stack.push_back(node.first);
            stack.push_back(node.first + 1);
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<std::uint32_t> Bvh::trianglesInBox(const Aabb& box) const {
    std::vector<std::uint32_t> out;
    if (m_nodes.empty() || box.empty()) return out;
    std::vector<std::uint32_t> stack{0};
    while (!stack.empty()) {
        const Node& node = m_nodes[stack.back()];
        stack.pop_back();
        if (!node.bounds.overlaps(box)) continue;
        if (node.count > 0) {
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
                Aabb t;
                t.extend(m_corners[3 * i]);
                t.extend(m_corners[3 * i + 1]);
                t.extend(m_corners[3 * i + 2]);
                if (t.overlaps(box)) out.push_back(m_order[i]);
            }
        } else {
            stack.push_back(node.first);
            stack.push_back(node.first + 1);
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

ClosestPoint Bvh::closestPoint(const glm::vec3& p, float maxDistance) const {
    ClosestPoint best;
    if (m_nodes.empty()) return best;
    float bestSquared = maxDistance * maxDistance;
    if (std::isinf(maxDistance)) bestSquared = std::numeric_limits<float>::infinity();
    std::vector<std::uint32_t> stack{0};
    bool found = false;
    while (!stack.empty()) {
        const Node& node = m_nodes[stack.back()];
        stack.pop_back();
        if (boxDistanceSquared(node.bounds, p) > bestSquared) continue;
        if (node.count > 0) {
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
                glm::vec3 q = closestOnTriangle(p, m_corners[3 * i], m_corners[3 * i + 1],
                                                m_corners[3 * i + 2]);
                float d = glm::dot(q - p, q - p);
                if (d < bestSquared || (!found && d <= bestSquared)) {
                    bestSquared = d;
                    best.point = q;
                    best.triangle = m_order[i];
                    found = true;
                }
            }
        } else {
            float dl = boxDistanceSquared(m_nodes[node.first].bounds, p),
                  dr = boxDistanceSquared(m_nodes[node.first + 1].bounds, p);
            // Push the farther child first so the nearer one is searched first.
            if (dl < dr) {
                stack.push_back(node.first + 1);
                stack.push_back(node.first);
            } else {
                stack.push_back(node.first);
                stack.push_back(node.first + 1);
            }
        }
    }
    if (found) best.distance = std::sqrt(bestSquared);
    return best;
}

} // namespace kage::geometry
