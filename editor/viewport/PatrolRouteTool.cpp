#include "editor/viewport/PatrolRouteTool.h"

#include "editor/model/Document.h"
#include "editor/model/LevelEdits.h"
#include "editor/viewport/ViewportCamera.h"

#include <QKeyEvent>
#include <QMouseEvent>

namespace kage::studio::viewport {

namespace {

glm::dvec2 toGlm(QPointF p) {
    return {p.x(), p.y()};
}

} // namespace

const Entry* PatrolRouteTool::selectedRoute(QString* name) const {
    const QStringList selection = m_context.document.selection();
    if (selection.size() != 1) return nullptr;
    const Entry* entry = m_context.scene.find(selection.front());
    if (!entry || entry->routeComponent.isEmpty()) return nullptr;
    if (name) *name = selection.front();
    return entry;
}

int PatrolRouteTool::waypointHit(QPointF at) const {
    const Entry* route = selectedRoute();
    if (!route) return -1;
    std::vector<std::optional<glm::dvec2>> screen;
    for (const ai::Waypoint& w : route->waypoints) {
        auto p = m_context.camera.project(waypointHandle(w));
        screen.push_back(p ? std::optional(toGlm(*p)) : std::nullopt);
    }
    return nearestPoint(screen, toGlm(at), 10.0);
}

void PatrolRouteTool::selectWaypoint(const QString& route, int index) {
    m_picked = {route, index};
    m_context.scene.markBatchesDirty();
    m_context.host.requestRender();
}

bool PatrolRouteTool::waypointPicked() const {
    QString name;
    const Entry* route = selectedRoute(&name);
    return route && name == m_picked.route && m_picked.index >= 0 &&
           m_picked.index < int(route->waypoints.size());
}

void PatrolRouteTool::selectionChanged(const QStringList& selection) {
    if (selection.size() != 1 || selection.front() != m_picked.route) m_picked = {};
}

void PatrolRouteTool::entityChanged(const QString& name, std::size_t waypointsBefore) {
    if (name != m_picked.route) return;
    const Entry* route = m_context.scene.find(m_picked.route);
    if (!route || route->waypoints.size() != waypointsBefore ||
        m_picked.index >= int(route->waypoints.size()))
        selectWaypoint(route ? m_picked.route : QString(), -1);
}

ToolAnswer PatrolRouteTool::mousePress(const QMouseEvent& event) {
    QString route;
    const Entry* entry = selectedRoute(&route);
    if (!entry) return ToolAnswer::Pass;
    if (int index = waypointHit(event.localPos()); index >= 0) {
        selectWaypoint(route, index);
        ++m_dragCount;
        m_drag = Drag{index, selectedRoute()->waypoints};
        return ToolAnswer::Handled;
    }
    if (event.modifiers() & Qt::ControlModifier) {
        addWaypoint(event.localPos());
        return ToolAnswer::Handled;
    }
    return ToolAnswer::Pass;
}

ToolAnswer PatrolRouteTool::mouseMove(const QMouseEvent& event) {
    if (!m_drag) return ToolAnswer::Pass;
    moveWaypoint(event.localPos(), event.modifiers());
    return ToolAnswer::Handled;
}

ToolAnswer PatrolRouteTool::mouseRelease(const QMouseEvent&) {
    if (!m_drag) return ToolAnswer::Pass;
    m_drag.reset();
    return ToolAnswer::Handled;
}

bool PatrolRouteTool::overridesShortcut(const QKeyEvent& event) const {
    return event.key() == Qt::Key_Delete && waypointPicked();
}

bool PatrolRouteTool::keyPress(const QKeyEvent& event) {
    if (event.key() != Qt::Key_Delete || !waypointPicked()) return false;
    deleteWaypoint();
    return true;
}

void PatrolRouteTool::addWaypoint(QPointF at) {
    QString name;
    const Entry* route = selectedRoute(&name);
    if (!route) return;
    std::vector<ai::Waypoint> list = route->waypoints;
    std::vector<std::optional<glm::dvec2>> screen;
    for (const ai::Waypoint& w : list) {
        auto p = m_context.camera.project(waypointHandle(w));
        screen.push_back(p ? std::optional(toGlm(*p)) : std::nullopt);
    }
    int insertAt =
        waypointInsertIndex(screen, route->routeType == ai::RouteType::Circular, toGlm(at));
    glm::dvec3 p = m_context.scene.surfaceAt(at);
    if (insertAt < int(list.size())) { // on the segment: between its ends' heights, at the cursor
        Ray ray = m_context.camera.ray(at);
        const ai::Waypoint& from = list[std::size_t(insertAt - 1)];
        if (auto hit =
                rayPlane(ray.origin, ray.direction, glm::dvec3(from.position), glm::dvec3(0, 1, 0)))
            p = *hit;
    }
    if (m_context.settings.snap) p = snappedToGrid(p, m_context.settings.steps.grid);
    ai::Waypoint waypoint;
    waypoint.position = glm::vec3(p);
    bool appended = insertAt == int(list.size());
    list.insert(list.begin() + insertAt, waypoint);
    model::setWaypoints(m_context.document, name, route->routeComponent, list,
                        appended ? QStringLiteral("Add waypoint to %1").arg(name)
                                 : QStringLiteral("Insert waypoint in %1").arg(name));
    selectWaypoint(name, insertAt);
}

void PatrolRouteTool::moveWaypoint(QPointF at, Qt::KeyboardModifiers modifiers) {
    QString name;
    const Entry* route = selectedRoute(&name);
    Drag& drag = *m_drag;
    if (!route || drag.index >= int(drag.start.size())) return;
    Ray ray = m_context.camera.ray(at);
    glm::vec3 height = drag.start[std::size_t(drag.index)].position;
    auto hit = rayPlane(ray.origin, ray.direction, glm::dvec3(height), glm::dvec3(0, 1, 0));
    if (!hit) return;
    if (m_context.settings.snapEnabled(modifiers))
        hit = snappedToGrid(*hit, m_context.settings.steps.grid);
    std::vector<ai::Waypoint> list = route->waypoints;
    if (drag.index >= int(list.size())) return;
    list[std::size_t(drag.index)].position = glm::vec3(float(hit->x), height.y, float(hit->z));
    // Live edits merged into one undo step per drag.
    model::setWaypoints(m_context.document, name, route->routeComponent, list,
                        QStringLiteral("Move waypoint of %1").arg(name),
                        QStringLiteral("waypoint-drag-%1").arg(m_dragCount));
}

void PatrolRouteTool::deleteWaypoint() {
    QString name;
    const Entry* route = selectedRoute(&name);
    if (!route || !waypointPicked()) return;
    std::vector<ai::Waypoint> list = route->waypoints;
    list.erase(list.begin() + m_picked.index);
    model::setWaypoints(m_context.document, name, route->routeComponent, list,
                        QStringLiteral("Delete waypoint of %1").arg(name));
    // Read after the edit: its entityChanged may have dropped the pick already.
    selectWaypoint(name, pickAfterDelete(m_picked.index, int(list.size())));
}

} // namespace kage::studio::viewport
