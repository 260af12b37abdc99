#pragma once

#include "editor/model/LevelEdits.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <optional>
#include <utility>
#include <vector>

namespace kage::studio::viewport {

/**
 * The viewport's maths with no VTK and no widget in it, so it is unit-tested without a display
 * (tests/editor/ViewportMathTest.cpp): eye rays and their hits, the gizmo's drag projection and
 * snapping, the box selection's rectangle, where a waypoint is inserted, the trigger box read
 * back from its widget, fly-mode motion.
 *
 * Conventions: world points are metres in double precision (`glm::dvec3`); screen points are in
 * widget coordinates (`glm::dvec2`, Qt's: origin top-left, y down, logical pixels); "display"
 * points are VTK's (origin bottom-left of the framebuffer, y up, device pixels). Angles are in
 * degrees unless a name says radians.
 * \code
 * Ray ray{{0, 10, 0}, {0, -1, 0}};
 * auto ground = rayPlane(ray.origin, ray.direction, glm::dvec3(0), {0, 1, 0}); // (0, 0, 0)
 * double x = snapped(1.26, 0.5);                                                 // 1.5
 * \endcode
 */

/** An eye ray: origin on the near plane and unit direction. */
struct Ray {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0, 0.0, -1.0};
};

// --- rays and hits ---------------------------------------------------------------------------

/**
 * Closest approach of a ray (o, d) to the line (p, a): the line's parameter, or nullopt when
 * they are parallel.
 */
std::optional<double> lineParameter(glm::dvec3 p, glm::dvec3 a, glm::dvec3 o, glm::dvec3 d);
/** Where the ray (o, d) meets the plane through p with normal n; nullopt behind o or parallel. */
std::optional<glm::dvec3> rayPlane(glm::dvec3 o, glm::dvec3 d, glm::dvec3 p, glm::dvec3 n);
/**
 * The ray parameters [t0, t1] of a ray (o, d) inside an axis-aligned box (xmin, xmax, ymin, ymax,
 * zmin, zmax), clipped to t >= 0; nullopt when it misses.
 */
std::optional<std::pair<double, double>> rayBoxSpan(glm::dvec3 o, glm::dvec3 d,
                                                    const std::array<double, 6>& bounds);
/**
 * The ray parameter where a ray enters a box centred at `centre`, turned by `rotation`, with
 * half-size `extents` (a trigger volume); 0 when it starts inside, nullopt when it misses.
 */
std::optional<double> rayOrientedBox(glm::dvec3 o, glm::dvec3 d, glm::vec3 centre,
                                     glm::quat rotation, glm::vec3 extents);
/** The eye ray between two homogeneous world points (the near and far ends of a pixel). */
Ray eyeRay(glm::dvec4 nearPoint, glm::dvec4 farPoint);
/** True when p is in front of a camera at `eye` looking at `focal`. */
bool inFront(glm::dvec3 p, glm::dvec3 eye, glm::dvec3 focal);

// --- screen ----------------------------------------------------------------------------------

/** A widget point in VTK display coordinates, for a framebuffer `height` device pixels high. */
glm::dvec2 widgetToDisplay(glm::dvec2 at, double pixelRatio, int height);
glm::dvec2 displayToWidget(glm::dvec2 display, double pixelRatio, int height);
/** Distance from p to the segment a-b. */
double segmentDistance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b);
double screenDistance(glm::dvec2 a, glm::dvec2 b);
/**
 * The index of the point nearest `at` and closer than `radius` (the first of equals), or -1;
 * nullopt points (behind the camera) are skipped.
 */
int nearestPoint(const std::vector<std::optional<glm::dvec2>>& points, glm::dvec2 at,
                 double radius);

/**
 * The box selection's rectangle between the press and the release point, with the rules of
 * Qt's `QRectF(QRect(press, release).normalized())`: integer corners, the far edge one pixel
 * past the larger coordinate, and an empty rectangle containing nothing.
 */
struct ScreenRect {
    double x = 0, y = 0, width = 0, height = 0;
    bool contains(glm::dvec2 p) const;
};
ScreenRect selectionRect(glm::ivec2 press, glm::ivec2 release);

// --- poses and bounds ------------------------------------------------------------------------

/** translate * rotate * scale of a pose. */
glm::mat4 poseMatrix(const model::Pose& pose);
/** World bounds of a local box (xmin, xmax, ymin, ymax, zmin, zmax) under a matrix. */
std::array<double, 6> transformedBounds(const glm::mat4& matrix,
                                        const std::array<double, 6>& local);
/** The eight corners of a box (centre, rotation, half-size); corner i has +x when i & 1, +y when
 * i & 2, +z when i & 4. */
std::array<glm::vec3, 8> boxCorners(glm::vec3 centre, glm::quat rotation, glm::vec3 extents);
/** The direction a pose faces: its rotation applied to -z. */
glm::vec3 facing(const model::Pose& pose);

// --- snapping and the gizmo ------------------------------------------------------------------

/** The snapping steps: metres, degrees and a scale factor. */
struct SnapSteps {
    double grid = 0.5;
    double angle = 15.0;
    double scale = 0.1;
};
/** x and z snapped to the grid; y (the height) unchanged. */
glm::dvec3 snappedToGrid(glm::dvec3 p, double step);
/** A template drop's position component: millimetres, and no -0 or 1e-7 noise. */
double roundedToMillimetre(double v);

/** The same order as SceneViewport::Tool. */
enum class GizmoMode { Translate = 0, Rotate = 1, Scale = 2 };

/** The unit vector of axis 0 (x), 1 (y) or 2 (z). */
glm::dvec3 axisVector(int axis);
/** The gizmo's size in metres that keeps it a constant size on screen. */
double gizmoWorldSize(double cameraDistance, double viewAngleDegrees);

/** Where a gizmo drag started: the axis, the gizmo's origin, and the ray's grip on the axis. */
struct GizmoGrab {
    int axis = 0;
    glm::dvec3 origin{0.0};
    double startParameter = 0;   // along the axis line (translate, scale)
    glm::dvec3 startVector{0.0}; // from the origin in the axis' plane (rotate)
};
GizmoGrab grabGizmo(int axis, glm::dvec3 origin, const Ray& ray);

/**
 * An entity's pose while its gizmo is dragged: `start` moved along, turned about or scaled along
 * the grabbed axis by as much as `ray` has moved from the grab. Snapping rounds the axis value to
 * the grid, the angle to the angle step, the scale to the scale step (at least one step).
 * nullopt when the ray gives no answer (parallel to the axis or its plane): keep the last pose.
 */
std::optional<model::Pose> draggedPose(GizmoMode mode, const GizmoGrab& grab,
                                       const model::Pose& start, const Ray& ray, double gizmoSize,
                                       const SnapSteps& steps, bool snapping);

// --- trigger boxes ---------------------------------------------------------------------------

/**
 * A trigger box from the face centres of VTK's box widget (-x, +x, -y, +y, -z, +z) and its
 * centre, with values that are 4-decimal numbers kept exact (no 1.0000001 from float round trips
 * of an untouched value).
 */
model::TriggerBox boxFromFaceCentres(const std::array<glm::vec3, 6>& faces, glm::vec3 centre);
/** `edited` with what is within rounding of `current` taken from `current` (what a drag did not
 * change keeps the document's exact values). */
model::TriggerBox keepUnchanged(model::TriggerBox edited, const model::TriggerBox& current);

// --- waypoints -------------------------------------------------------------------------------

/**
 * Where a Ctrl+click inserts a waypoint: after the waypoint starting the segment nearest `at`
 * (within `tolerance` pixels), or at the end. `screen` holds the waypoints on screen (nullopt
 * behind the camera); a circular route of three or more has the closing segment too.
 */
int waypointInsertIndex(const std::vector<std::optional<glm::dvec2>>& screen, bool circular,
                        glm::dvec2 at, double tolerance = 8.0);
/** The waypoint picked after deleting the picked one: the next one (or the new last), or -1. */
int pickAfterDelete(int deleted, int remaining);

// --- fly mode --------------------------------------------------------------------------------

/** The fly keys held: W/S forward and back, D/A right and left, E/Q up and down. */
struct FlyKeys {
    bool forward = false, back = false, right = false, left = false, up = false, down = false;
};
/** The way the held keys move a camera at `eye` looking at `focal` (a sum of unit vectors). */
glm::dvec3 flyDirection(glm::dvec3 eye, glm::dvec3 focal, const FlyKeys& keys);
/** A pitch turn clamped so the view stays within 85 degrees of the horizon. */
double clampedPitchTurn(glm::dvec3 eye, glm::dvec3 focal, double turnDegrees);
/** The fly speed after a wheel turn of `angleDelta` (120 a notch): 1.25x a notch, 0.25..500. */
double flySpeedAfterWheel(double speed, int angleDelta);

} // namespace kage::studio::viewport
