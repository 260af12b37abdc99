#pragma once

#include "runtime/ai/PatrolRoute.h"

#include <QString>
#include <QStringList>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace kage::studio::model {

class Document;

/**
 * The level tools' edits of the document (the viewport's gizmo, trigger box, waypoints and
 * template drop): each builds the entity's new document form from Document::entity() and goes
 * through Document::editEntity, so it is one undo step; a non-empty `mergeKey` merges
 * consecutive edits (a drag). Only values that change are written as overrides, so a file keeps
 * only what differs from its templates. No widgets here: the model stays testable headless.
 */

/** The name of an entity's first component of `typeName` (resolved through its template), or "". */
QString componentOfType(const Document& document, const QString& entity, const QString& typeName);

/** Where an entity is: its Transform's effective position, rotation and scale. */
struct Pose {
    glm::vec3 position{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
};
/** The effective Transform of an entity, or nullopt when it has none. */
std::optional<Pose> pose(const Document& document, const QString& entity);
/** Writes the Transform values of `pose` that differ from the entity's current ones (one step). */
bool setPose(Document& document, const QString& entity, const Pose& pose, const QString& text,
             const QString& mergeKey = {});
/** Several entities' poses as one undo step (a gizmo drag over a multi-selection). */
bool setPoses(Document& document, const std::vector<std::pair<QString, Pose>>& poses,
              const QString& text);

/**
 * A trigger volume's box: the entity's Transform position and rotation, and the TriggerVolume's
 * `extents` (half-size). The Transform's scale does not size the box (the runtime's volume is
 * `extents` rotated by the Transform).
 */
struct TriggerBox {
    glm::vec3 position{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 extents{1.0f};
};
std::optional<TriggerBox> triggerBox(const Document& document, const QString& entity);
bool setTriggerBox(Document& document, const QString& entity, const TriggerBox& box,
                   const QString& mergeKey = {});

/** A PatrolRoute component's waypoints as the scene stores them (world positions). */
std::vector<ai::Waypoint> waypoints(const Document& document, const QString& entity,
                                    const QString& component);
/** Replaces the waypoints (the `<waypoint>` children of the component in the scene) as one step. */
bool setWaypoints(Document& document, const QString& entity, const QString& component,
                  const std::vector<ai::Waypoint>& waypoints, const QString& text,
                  const QString& mergeKey = {});
ai::RouteType routeType(const Document& document, const QString& entity, const QString& component);

/**
 * The patrol routes a guard walks: its own PatrolRoute component (the guard itself), and every
 * route entity named by one of its Agent's values (`Route1`, `@Route1` or `@Route1.Route`).
 */
QStringList routesOfGuard(const Document& document, const QString& guard);

/**
 * The hearing radius drawn around a guard: where a full-loudness noise (1 at its source, fading
 * linearly to nothing at `kNoiseRange` metres, the default range of sounds) is still at least the
 * Agent's hearingThreshold loud. The perception work may replace the falloff; the overlay follows.
 */
inline constexpr float kNoiseRange = 10.0f;
float hearingRadius(float hearingThreshold);

/**
 * An entity's LOD switching as the runtime reads its Mesh (render::Renderer::submitScene): the
 * switch distances of lod1..lod3 and how many coarser levels are drawn. Only levels contiguous
 * from lod1 that have a mesh count: with lod1Mesh empty, a set lod2Mesh is never drawn.
 */
struct LodSwitching {
    std::array<float, 3> distances{20.0f, 40.0f, 60.0f};
    int levels = 0;
};
/** Reads the switching from a Mesh's property texts (`text("lod1Mesh")`, `text("lod1Distance")`).
 */
LodSwitching lodSwitching(const std::function<std::string(const std::string& property)>& text);
/**
 * The level (0 = the full mesh, up to 3) drawn at `distance` metres: the runtime's
 * geometry::selectLevelOfDetail for a camera coming from nearer (levels walked in order from 0).
 */
int lodLevel(const LodSwitching& lod, double distance);
/** lodLevel of an entity's Mesh component; -1 when the entity has none. */
int lodLevel(const Document& document, const QString& entity, double distance);

/**
 * Places an entity of `templateName` with its Transform at `position` as ONE undo step
 * (a macro: create, set position) and selects it. Returns the new name, or "" with `error`.
 */
QString placeTemplate(Document& document, const QString& templateName, const glm::vec3& position,
                      QString* error = nullptr);

/** `value` rounded to the nearest multiple of `step` (unchanged when step <= 0). */
double snapped(double value, double step);

} // namespace kage::studio::model
