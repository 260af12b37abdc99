#include "editor/viewport/ViewportMath.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace kage::studio::viewport {

std::optional<double> lineParameter(glm::dvec3 p, glm::dvec3 a, glm::dvec3 o, glm::dvec3 d) {
    glm::dvec3 w = p - o;
    double A = glm::dot(a, a), B = glm::dot(a, d), C = glm::dot(d, d), D = glm::dot(a, w),
           E = glm::dot(d, w);
    double denominator = A * C - B * B;
    if (std::abs(denominator) < 1e-9 * A * C) return std::nullopt;
    return (B * E - C * D) / denominator;
}

std::optional<glm::dvec3> rayPlane(glm::dvec3 o, glm::dvec3 d, glm::dvec3 p, glm::dvec3 n) {
    double denominator = glm::dot(d, n);
    if (std::abs(denominator) < 1e-9) return std::nullopt;
    double t = glm::dot(p - o, n) / denominator;
    if (t < 0) return std::nullopt;
    return o + d * t;
}

std::optional<std::pair<double, double>> rayBoxSpan(glm::dvec3 o, glm::dvec3 d,
                                                    const std::array<double, 6>& b) {
    double t0 = 0, t1 = 1e300;
    for (int k = 0; k < 3; ++k) {
        if (std::abs(d[k]) < 1e-15) {
            if (o[k] < b[std::size_t(2 * k)] || o[k] > b[std::size_t(2 * k + 1)])
                return std::nullopt;
            continue;
        }
        double a = (b[std::size_t(2 * k)] - o[k]) / d[k],
               c = (b[std::size_t(2 * k + 1)] - o[k]) / d[k];
        if (a > c) std::swap(a, c);
        t0 = std::max(t0, a);
        t1 = std::min(t1, c);
        if (t0 > t1) return std::nullopt;
    }
    return std::make_pair(t0, t1);
}

std::optional<double> rayOrientedBox(glm::dvec3 o, glm::dvec3 d, glm::vec3 centre,
                                     glm::quat rotation, glm::vec3 extents) {
    glm::dquat q = glm::normalize(glm::dquat(rotation));
    glm::dquat inverse = glm::inverse(q);
    glm::dvec3 lo = inverse * (o - glm::dvec3(centre)), ld = inverse * d;
    double t0 = -1e300, t1 = 1e300;
    for (int i = 0; i < 3; ++i) {
        double e = extents[i];
        if (std::abs(ld[i]) < 1e-12) {
            if (std::abs(lo[i]) > e) return std::nullopt;
            continue;
        }
        double a = (-e - lo[i]) / ld[i], b = (e - lo[i]) / ld[i];
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
    }
    if (t0 > t1 || t1 < 0) return std::nullopt;
    return std::max(t0, 0.0);
}

Ray eyeRay(glm::dvec4 nearPoint, glm::dvec4 farPoint) {
    glm::dvec3 a(nearPoint[0] / nearPoint[3], nearPoint[1] / nearPoint[3],
                 nearPoint[2] / nearPoint[3]);
    glm::dvec3 b(farPoint[0] / farPoint[3], farPoint[1] / farPoint[3], farPoint[2] / farPoint[3]);
    return {a, glm::normalize(b - a)};
}

bool inFront(glm::dvec3 p, glm::dvec3 eye, glm::dvec3 focal) {
    return glm::dot(p - eye, focal - eye) > 0;
}

glm::dvec2 widgetToDisplay(glm::dvec2 at, double pixelRatio, int height) {
    return {at.x * pixelRatio, height - 1 - at.y * pixelRatio};
}

glm::dvec2 displayToWidget(glm::dvec2 display, double pixelRatio, int height) {
    return {display.x / pixelRatio, (height - 1 - display.y) / pixelRatio};
}

double segmentDistance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    glm::dvec2 ab = b - a;
    double length2 = glm::dot(ab, ab);
    double t = length2 > 0 ? std::clamp(glm::dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
    glm::dvec2 closest = a + t * ab;
    return std::hypot(p.x - closest.x, p.y - closest.y);
}

double screenDistance(glm::dvec2 a, glm::dvec2 b) {
    return std::hypot(a.x - b.x, a.y - b.y);
}

int nearestPoint(const std::vector<std::optional<glm::dvec2>>& points, glm::dvec2 at,
                 double radius) {
    int best = -1;
    double bestDistance = radius;
    for (std::size_t i = 0; i < points.size(); ++i)
        if (points[i])
            if (double distance = screenDistance(*points[i], at); distance < bestDistance) {
                bestDistance = distance;
                best = int(i);
            }
    return best;
}

bool ScreenRect::contains(glm::dvec2 p) const {
    // Qt's QRectF::contains: edges included, an empty rectangle holds nothing.
    if (width == 0 || height == 0) return false;
    return p.x >= x && p.x <= x + width && p.y >= y && p.y <= y + height;
}

ScreenRect selectionRect(glm::ivec2 press, glm::ivec2 release) {
    // QRect(topLeft, bottomRight).normalized(): swapped only when the far corner is more than one
    // pixel before the near one; the width counts both end pixels.
    auto span = [](int from, int to) {
        if (to < from - 1) std::swap(from, to);
        return std::make_pair(double(from), double(to - from + 1));
    };
    auto [x, width] = span(press.x, release.x);
    auto [y, height] = span(press.y, release.y);
    return {x, y, width, height};
}

glm::mat4 poseMatrix(const model::Pose& p) {
    return glm::translate(glm::mat4(1), p.position) * glm::mat4_cast(glm::normalize(p.rotation)) *
           glm::scale(glm::mat4(1), p.scale);
}

std::array<double, 6> transformedBounds(const glm::mat4& m, const std::array<double, 6>& l) {
    std::array<double, 6> b{1e300, -1e300, 1e300, -1e300, 1e300, -1e300};
    for (int i = 0; i < 8; ++i) {
        glm::vec3 p =
            glm::vec3(m * glm::vec4(l[i & 1 ? 1 : 0], l[i & 2 ? 3 : 2], l[i & 4 ? 5 : 4], 1));
        for (int k = 0; k < 3; ++k) {
            b[std::size_t(2 * k)] = std::min(b[std::size_t(2 * k)], double(p[k]));
            b[std::size_t(2 * k + 1)] = std::max(b[std::size_t(2 * k + 1)], double(p[k]));
        }
    }
    return b;
}

std::array<glm::vec3, 8> boxCorners(glm::vec3 centre, glm::quat rotation, glm::vec3 extents) {
    glm::mat4 m = glm::translate(glm::mat4(1), centre) * glm::mat4_cast(glm::normalize(rotation)) *
                  glm::scale(glm::mat4(1), extents);
    std::array<glm::vec3, 8> corner;
    for (int i = 0; i < 8; ++i)
        corner[std::size_t(i)] =
            glm::vec3(m * glm::vec4(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1, 1));
    return corner;
}

glm::vec3 facing(const model::Pose& pose) {
    return glm::normalize(pose.rotation) * glm::vec3(0, 0, -1);
}

glm::dvec3 snappedToGrid(glm::dvec3 p, double step) {
    p.x = model::snapped(p.x, step);
    p.z = model::snapped(p.z, step);
    return p;
}

double roundedToMillimetre(double v) {
    return std::abs(v) < 1e-6 ? 0.0 : std::round(v * 1000.0) / 1000.0;
}

glm::dvec3 axisVector(int axis) {
    glm::dvec3 v(0.0);
    v[axis] = 1.0;
    return v;
}

double gizmoWorldSize(double cameraDistance, double viewAngleDegrees) {
    return std::max(1e-3, cameraDistance * std::tan(glm::radians(viewAngleDegrees / 2)) * 0.28);
}

GizmoGrab grabGizmo(int axis, glm::dvec3 origin, const Ray& ray) {
    GizmoGrab grab;
    grab.axis = axis;
    grab.origin = origin;
    glm::dvec3 a = axisVector(axis);
    grab.startParameter = lineParameter(origin, a, ray.origin, ray.direction).value_or(0.0);
    if (auto hit = rayPlane(ray.origin, ray.direction, origin, a)) grab.startVector = *hit - origin;
    return grab;
}

std::optional<model::Pose> draggedPose(GizmoMode mode, const GizmoGrab& grab,
                                       const model::Pose& start, const Ray& ray, double gizmoSize,
                                       const SnapSteps& steps, bool snapping) {
    const glm::dvec3 o = ray.origin, d = ray.direction;
    glm::dvec3 axis = axisVector(grab.axis);
    model::Pose p = start;
    if (mode == GizmoMode::Translate) {
        auto s = lineParameter(grab.origin, axis, o, d);
        if (!s) return std::nullopt;
        double moved = start.position[grab.axis] + (*s - grab.startParameter);
        p.position[grab.axis] = float(snapping ? model::snapped(moved, steps.grid) : moved);
    } else if (mode == GizmoMode::Scale) {
        auto s = lineParameter(grab.origin, axis, o, d);
        if (!s) return std::nullopt;
        double factor = std::max(0.01, 1.0 + (*s - grab.startParameter) / gizmoSize);
        double scaled = start.scale[grab.axis] * factor;
        if (snapping) scaled = std::max(steps.scale, model::snapped(scaled, steps.scale));
        p.scale[grab.axis] = float(scaled);
    } else {
        auto hit = rayPlane(o, d, grab.origin, axis);
        if (!hit) return std::nullopt;
        glm::dvec3 v = *hit - grab.origin;
        if (glm::length(v) < 1e-9 || glm::length(grab.startVector) < 1e-9) return std::nullopt;
        double angle = std::atan2(glm::dot(glm::cross(grab.startVector, v), axis),
                                  glm::dot(grab.startVector, v));
        if (snapping) angle = glm::radians(model::snapped(glm::degrees(angle), steps.angle));
        glm::quat turn = glm::angleAxis(float(angle), glm::vec3(axis));
        p.rotation = glm::normalize(turn * start.rotation);
        p.position = glm::vec3(grab.origin) + turn * (start.position - glm::vec3(grab.origin));
    }
    return p;
}

model::TriggerBox boxFromFaceCentres(const std::array<glm::vec3, 6>& faces, glm::vec3 centre) {
    model::TriggerBox box;
    box.position = centre;
    glm::vec3 axes[3] = {(faces[1] - faces[0]) * 0.5f, (faces[3] - faces[2]) * 0.5f,
                         (faces[5] - faces[4]) * 0.5f};
    glm::mat3 rotation;
    for (int i = 0; i < 3; ++i) {
        box.extents[i] = glm::length(axes[i]);
        rotation[i] = box.extents[i] > 0 ? axes[i] / box.extents[i] : glm::vec3(0);
    }
    box.rotation = glm::normalize(glm::quat_cast(rotation));
    auto clean = [](float v) {
        return std::abs(v - std::round(v * 1e4f) / 1e4f) < 1e-5f ? std::round(v * 1e4f) / 1e4f : v;
    };
    for (int i = 0; i < 3; ++i) {
        box.position[i] = clean(box.position[i]);
        box.extents[i] = clean(box.extents[i]);
    }
    for (int i = 0; i < 4; ++i)
        box.rotation[i] = clean(box.rotation[i]);
    return box;
}

model::TriggerBox keepUnchanged(model::TriggerBox box, const model::TriggerBox& current) {
    if (glm::length(box.position - current.position) < 1e-4f) box.position = current.position;
    if (std::abs(glm::dot(box.rotation, glm::normalize(current.rotation))) > 1 - 1e-6f)
        box.rotation = current.rotation;
    for (int i = 0; i < 3; ++i)
        if (std::abs(box.extents[i] - current.extents[i]) < 1e-4f)
            box.extents[i] = current.extents[i];
    return box;
}

int waypointInsertIndex(const std::vector<std::optional<glm::dvec2>>& screen, bool circular,
                        glm::dvec2 at, double tolerance) {
    const std::size_t count = screen.size();
    int insertAt = int(count);
    std::size_t segments = count < 2 ? 0 : count - 1 + (circular && count > 2);
    double bestDistance = tolerance;
    for (std::size_t i = 0; i < segments; ++i) {
        const auto& a = screen[i];
        const auto& b = screen[(i + 1) % count];
        if (a && b)
            if (double distance = segmentDistance(at, *a, *b); distance < bestDistance) {
                bestDistance = distance;
                insertAt = int(i) + 1;
            }
    }
    return insertAt;
}

int pickAfterDelete(int deleted, int remaining) {
    return remaining <= 0 ? -1 : std::min(deleted, remaining - 1);
}

glm::dvec3 flyDirection(glm::dvec3 eye, glm::dvec3 focal, const FlyKeys& keys) {
    glm::dvec3 forward = glm::normalize(focal - eye), up(0, 1, 0);
    glm::dvec3 right = glm::cross(forward, up);
    if (glm::length(right) < 1e-6) right = glm::dvec3(1, 0, 0);
    right = glm::normalize(right);
    glm::dvec3 move(0.0);
    if (keys.forward) move += forward;
    if (keys.back) move -= forward;
    if (keys.right) move += right;
    if (keys.left) move -= right;
    if (keys.up) move += up;
    if (keys.down) move -= up;
    return move;
}

double clampedPitchTurn(glm::dvec3 eye, glm::dvec3 focal, double turnDegrees) {
    double pitch = glm::degrees(std::asin(std::clamp(glm::normalize(focal - eye).y, -1.0, 1.0)));
    return std::clamp(turnDegrees, -85.0 - pitch, 85.0 - pitch);
}

double flySpeedAfterWheel(double speed, int angleDelta) {
    return std::clamp(speed * std::pow(1.25, angleDelta / 120.0), 0.25, 500.0);
}

} // namespace kage::studio::viewport
