// The viewport's VTK-free maths (editor/viewport/ViewportMath.h), without a display: the values
// the level tools' picking, snapping, gizmo drags, box selection and waypoint insertion rest on.

#include "editor/viewport/ViewportMath.h"

#include <QtTest>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>

using namespace kage::studio;
using namespace kage::studio::viewport;

namespace {

bool near(double a, double b, double tolerance = 1e-9) {
    return std::abs(a - b) <= tolerance;
}
bool near(glm::dvec3 a, glm::dvec3 b, double tolerance = 1e-6) {
    return glm::length(a - b) <= tolerance;
}

/** A ray straight down onto the ground at (x, z). */
Ray downAt(double x, double z) {
    return {{x, 10.0, z}, {0.0, -1.0, 0.0}};
}

} // namespace

class ViewportMathTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void snapsToTheGridInTheGroundPlaneOnly() {
        glm::dvec3 p = snappedToGrid({1.26, 3.3, -0.74}, 0.5);
        QVERIFY(near(p, {1.5, 3.3, -0.5}));
        QVERIFY(near(snappedToGrid({1.26, 0, 0}, 0.0), {1.26, 0, 0})); // no step: unchanged
        QCOMPARE(roundedToMillimetre(1.23456), 1.235);
        QCOMPARE(roundedToMillimetre(-1e-7), 0.0);
    }

    void rayMeetsAPlaneInFrontOnly() {
        glm::dvec3 down = glm::normalize(glm::dvec3(1, -1, 0));
        auto hit = rayPlane({0, 10, 0}, down, glm::dvec3(0), {0, 1, 0});
        QVERIFY(hit);
        QVERIFY(near(*hit, {10, 0, 0}));
        QVERIFY(!rayPlane({0, 10, 0}, -down, glm::dvec3(0), {0, 1, 0}));     // behind the origin
        QVERIFY(!rayPlane({0, 10, 0}, {1, 0, 0}, glm::dvec3(0), {0, 1, 0})); // parallel
    }

    void rayFindsItsClosestPointOnAnAxis() {
        auto s = lineParameter(glm::dvec3(0), {1, 0, 0}, {3, 5, 2}, {0, -1, 0});
        QVERIFY(s);
        QVERIFY(near(*s, 3.0));
        QVERIFY(!lineParameter(glm::dvec3(0), {1, 0, 0}, {0, 5, 0}, {1, 0, 0})); // parallel
    }

    void rayEntersBoxes() {
        auto span = rayBoxSpan({-3, 0, 0}, {1, 0, 0}, {-1, 1, -1, 1, -1, 1});
        QVERIFY(span);
        QVERIFY(near(span->first, 2.0) && near(span->second, 4.0));
        QVERIFY(!rayBoxSpan({-3, 2, 0}, {1, 0, 0}, {-1, 1, -1, 1, -1, 1}));

        // A 4 x 2 x 2 box turned a quarter about y is 2 long in x.
        glm::quat quarter = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));
        auto turned = rayOrientedBox({-5, 0, 0}, {1, 0, 0}, glm::vec3(0), quarter, {2, 1, 1});
        auto straight =
            rayOrientedBox({-5, 0, 0}, {1, 0, 0}, glm::vec3(0), glm::quat(1, 0, 0, 0), {2, 1, 1});
        QVERIFY(turned && straight);
        QVERIFY(near(*turned, 4.0, 1e-5));
        QVERIFY(near(*straight, 3.0));
        QCOMPARE(*rayOrientedBox({0, 0, 0}, {1, 0, 0}, glm::vec3(0), quarter, {2, 1, 1}), 0.0);
        QVERIFY(!rayOrientedBox({-5, 3, 0}, {1, 0, 0}, glm::vec3(0), quarter, {2, 1, 1}));
    }

    void screenPointsMapToVtkDisplayAndBack() {
        glm::dvec2 display = widgetToDisplay({10, 20}, 2.0, 600);
        QVERIFY(near(display.x, 20) && near(display.y, 559));
        glm::dvec2 back = displayToWidget(display, 2.0, 600);
        QVERIFY(near(back.x, 10) && near(back.y, 20));
        Ray ray = eyeRay({0, 0, 2, 2}, {0, 0, -8, 2});
        QVERIFY(near(ray.origin, {0, 0, 1}) && near(ray.direction, {0, 0, -1}));
        QVERIFY(inFront({0, 0, -5}, glm::dvec3(0), {0, 0, -1}));
        QVERIFY(!inFront({0, 0, 5}, glm::dvec3(0), {0, 0, -1}));
    }

    void nearestScreenPointWithinARadius() {
        QVERIFY(near(segmentDistance({5, 3}, {0, 0}, {10, 0}), 3.0));
        QVERIFY(near(segmentDistance({13, 4}, {0, 0}, {10, 0}), 5.0)); // past the end
        std::vector<std::optional<glm::dvec2>> points{glm::dvec2(0, 0), std::nullopt,
                                                      glm::dvec2(20, 0), glm::dvec2(24, 0)};
        QCOMPARE(nearestPoint(points, {21, 0}, 10.0), 2);
        QCOMPARE(nearestPoint(points, {23, 0}, 10.0), 3);
        QCOMPARE(nearestPoint(points, {100, 0}, 10.0), -1);
    }

    void boxSelectionRectangleFollowsQt() {
        ScreenRect box = selectionRect({10, 20}, {50, 40});
        QCOMPARE(box.width, 41.0); // both end pixels
        QCOMPARE(box.height, 21.0);
        QVERIFY(box.contains({30, 30}));
        QVERIFY(box.contains({50.5, 40.5}));
        QVERIFY(!box.contains({51.5, 30}));
        QVERIFY(!box.contains({30, 19.5}));
        ScreenRect backwards = selectionRect({50, 40}, {10, 20});
        QCOMPARE(backwards.x, 10.0);
        QCOMPARE(backwards.width, 41.0);
        // One pixel back is not swapped: an empty rectangle holds nothing.
        ScreenRect empty = selectionRect({10, 20}, {9, 60});
        QCOMPARE(empty.width, 0.0);
        QVERIFY(!empty.contains({10, 30}));
    }

    void gizmoTranslatesAlongItsAxisWithSnapping() {
        GizmoGrab grab = grabGizmo(0, glm::dvec3(0), downAt(1.0, 0.0));
        QVERIFY(near(grab.startParameter, 1.0));
        model::Pose start;
        start.position = {0.2f, 1.0f, 3.0f};
        SnapSteps steps; // grid 0.5
        auto unsnapped =
            draggedPose(GizmoMode::Translate, grab, start, downAt(2.3, 4.0), 1.0, steps, false);
        QVERIFY(unsnapped);
        QVERIFY(near(unsnapped->position.x, 1.5, 1e-6)); // 0.2 + 1.3
        QCOMPARE(unsnapped->position.y, 1.0f);           // the other axes stay
        QCOMPARE(unsnapped->position.z, 3.0f);
        auto snapped =
            draggedPose(GizmoMode::Translate, grab, start, downAt(2.0, 0.0), 1.0, steps, true);
        QVERIFY(near(snapped->position.x, 1.0, 1e-6)); // 1.2 snapped to 0.5 steps
        // A ray parallel to the axis gives no answer: the drag keeps its last pose.
        QVERIFY(!draggedPose(GizmoMode::Translate, grab, start, Ray{{0, 1, 0}, {1, 0, 0}}, 1.0,
                             steps, false));
    }

    void gizmoRotatesAboutItsAxisWithAngleSnapping() {
        GizmoGrab grab = grabGizmo(1, glm::dvec3(0), downAt(1.0, 0.0)); // about y, from +x
        QVERIFY(near(grab.startVector, {1, 0, 0}));
        model::Pose start;
        start.position = {2.0f, 0.0f, 0.0f};
        SnapSteps steps; // 15 degrees
        auto quarter =
            draggedPose(GizmoMode::Rotate, grab, start, downAt(0.0, -1.0), 1.0, steps, false);
        QVERIFY(quarter);
        QVERIFY(near(glm::dvec3(quarter->position), {0, 0, -2}, 1e-5)); // +x turned to -z
        double a = glm::radians(50.0);
        auto snapped = draggedPose(GizmoMode::Rotate, grab, start,
                                   downAt(std::cos(a), -std::sin(a)), 1.0, steps, true);
        double s = glm::radians(45.0);
        QVERIFY(near(glm::dvec3(snapped->position), {2 * std::cos(s), 0, -2 * std::sin(s)}, 1e-5));
        QVERIFY(near(glm::degrees(glm::angle(snapped->rotation)), 45.0, 1e-3));
    }

    void gizmoScalesWithScaleSnapping() {
        GizmoGrab grab = grabGizmo(0, glm::dvec3(0), downAt(1.0, 0.0));
        model::Pose start;
        start.scale = {2.0f, 1.0f, 1.0f};
        SnapSteps steps;
        steps.scale = 0.25;
        // Gizmo size 2: 0.9 m along the axis is a factor 1.45.
        auto unsnapped =
            draggedPose(GizmoMode::Scale, grab, start, downAt(1.9, 0.0), 2.0, steps, false);
        QVERIFY(near(unsnapped->scale.x, 2.9, 1e-6));
        auto snapped =
            draggedPose(GizmoMode::Scale, grab, start, downAt(1.9, 0.0), 2.0, steps, true);
        QVERIFY(near(snapped->scale.x, 3.0, 1e-6));
        // Never below one step, nor a factor below 0.01.
        auto tiny =
            draggedPose(GizmoMode::Scale, grab, start, downAt(-10.0, 0.0), 2.0, steps, true);
        QVERIFY(near(tiny->scale.x, 0.25, 1e-6));
        QCOMPARE(tiny->scale.y, 1.0f);
        QVERIFY(near(gizmoWorldSize(10.0, 30.0), 10.0 * std::tan(glm::radians(15.0)) * 0.28));
    }

    void waypointInsertsOnTheSegmentUnderTheCursor() {
        std::vector<std::optional<glm::dvec2>> route{glm::dvec2(0, 0), glm::dvec2(100, 0),
                                                     glm::dvec2(100, 100)};
        QCOMPARE(waypointInsertIndex(route, false, {50, 3}), 1);
        QCOMPARE(waypointInsertIndex(route, false, {97, 50}), 2);
        QCOMPARE(waypointInsertIndex(route, false, {50, 7.9}), 1);
        QCOMPARE(waypointInsertIndex(route, false, {50, 8.1}), 3); // too far: appended
        QCOMPARE(waypointInsertIndex(route, false, {50, 50}), 3);
        // The closing segment of a circular route (after the last waypoint).
        QCOMPARE(waypointInsertIndex(route, true, {50, 52}), 3);
        QCOMPARE(waypointInsertIndex(route, true, {10, 2}), 1);
        // A waypoint behind the camera has no segments on screen.
        route[1] = std::nullopt;
        QCOMPARE(waypointInsertIndex(route, false, {50, 3}), 3);
        QCOMPARE(waypointInsertIndex({glm::dvec2(0, 0)}, true, {0, 0}), 1);
        QCOMPARE(pickAfterDelete(2, 2), 1);
        QCOMPARE(pickAfterDelete(0, 2), 0);
        QCOMPARE(pickAfterDelete(0, 0), -1);
    }

    void triggerBoxIsReadBackFromItsFaces() {
        glm::vec3 c(1, 2, 3);
        model::TriggerBox box = boxFromFaceCentres(
            {c - glm::vec3(0.5f, 0, 0), c + glm::vec3(0.5f, 0, 0), c - glm::vec3(0, 1, 0),
             c + glm::vec3(0, 1, 0), c - glm::vec3(0, 0, 2), c + glm::vec3(0, 0, 2)},
            c);
        QVERIFY(box.position == c);
        QVERIFY(box.extents == glm::vec3(0.5f, 1.0f, 2.0f));
        QCOMPARE(box.rotation.w, 1.0f);
        // Turned a quarter about y: +x faces -z.
        model::TriggerBox turned =
            boxFromFaceCentres({glm::vec3(0, 0, 3), glm::vec3(0, 0, -3), glm::vec3(0, -1, 0),
                                glm::vec3(0, 1, 0), glm::vec3(-2, 0, 0), glm::vec3(2, 0, 0)},
                               glm::vec3(0));
        QVERIFY(turned.extents == glm::vec3(3.0f, 1.0f, 2.0f));
        // Its components are 4-decimal numbers like every value the widget writes: 0.7071.
        QCOMPARE(turned.rotation.w, 0.7071f);
        QCOMPARE(turned.rotation.y, 0.7071f);
        glm::vec3 x = turned.rotation * glm::vec3(1, 0, 0);
        QVERIFY(near(glm::dvec3(x), {0, 0, -1}, 1e-4));

        model::TriggerBox current;
        current.position = {1, 1, 1};
        current.extents = {1, 1, 1};
        model::TriggerBox edited = current;
        edited.position.x = 1.00005f;
        edited.extents.y = 1.5f;
        model::TriggerBox kept = keepUnchanged(edited, current);
        QCOMPARE(kept.position.x, 1.0f); // within rounding: the document's value
        QCOMPARE(kept.extents.y, 1.5f);  // resized: the drag's
    }

    void boundsAndCornersFollowThePose() {
        model::Pose pose;
        pose.position = {10, 0, 0};
        pose.scale = {2, 1, 1};
        auto b = transformedBounds(poseMatrix(pose), {-1, 1, 0, 1, -1, 1});
        QCOMPARE(b[0], 8.0);
        QCOMPARE(b[1], 12.0);
        QCOMPARE(b[3], 1.0);
        auto corners = boxCorners({0, 0, 0}, glm::quat(1, 0, 0, 0), {1, 2, 3});
        QVERIFY(corners[0] == glm::vec3(-1, -2, -3));
        QVERIFY(corners[7] == glm::vec3(1, 2, 3));
        QVERIFY(corners[1] == glm::vec3(1, -2, -3));
        QVERIFY(near(glm::dvec3(facing(pose)), {0, 0, -1}));
    }

    void flyModeMovesAndKeepsThePitch() {
        FlyKeys keys;
        keys.forward = keys.right = true;
        QVERIFY(near(flyDirection(glm::dvec3(0), {0, 0, -1}, keys), {1, 0, -1}));
        keys = {};
        keys.up = true;
        QVERIFY(near(flyDirection(glm::dvec3(0), {0, 0, -1}, keys), {0, 1, 0}));
        // Looking 80 degrees up, a 10 degree turn up stops at 85.
        double up = glm::radians(80.0);
        glm::dvec3 focal(0, std::sin(up), -std::cos(up));
        QVERIFY(near(clampedPitchTurn(glm::dvec3(0), focal, 10.0), 5.0, 1e-6));
        QVERIFY(near(clampedPitchTurn(glm::dvec3(0), focal, -10.0), -10.0));
        QCOMPARE(flySpeedAfterWheel(5.0, 120), 6.25);
        QCOMPARE(flySpeedAfterWheel(480.0, 240), 500.0);
        QCOMPARE(flySpeedAfterWheel(0.3, -120), 0.25);
    }
};

QTEST_APPLESS_MAIN(ViewportMathTest)
#include "ViewportMathTest.moc"
