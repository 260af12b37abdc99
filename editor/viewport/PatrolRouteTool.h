#pragma once

#include "editor/viewport/SceneActors.h"
#include "editor/viewport/ViewportTool.h"

#include <QPointF>
#include <QString>

#include <optional>
#include <vector>

namespace kage::studio::viewport {

/**
 * Editing the waypoints of the selected patrol route: a press on a waypoint handle picks it and
 * drags it in its own horizontal plane (snapped to the grid when snapping; one undo step per
 * drag), Ctrl+click on a segment inserts a waypoint there and elsewhere appends one, Del deletes
 * the picked waypoint.
 */
class PatrolRouteTool : public ViewportTool {
public:
    explicit PatrolRouteTool(ToolContext context) : m_context(context) {}

    ToolAnswer mousePress(const QMouseEvent& event) override;
    ToolAnswer mouseMove(const QMouseEvent& event) override;
    ToolAnswer mouseRelease(const QMouseEvent& event) override;
    bool overridesShortcut(const QKeyEvent& event) const override;
    bool keyPress(const QKeyEvent& event) override;

    /** The waypoint handle of the selected route under a point, or -1. */
    int waypointHit(QPointF at) const;
    /** Picks a waypoint (-1: none) and redraws its handle. */
    void selectWaypoint(const QString& route, int index);
    const WaypointPick& picked() const { return m_picked; }

    /** Drops the pick when the selection is no longer its route alone. */
    void selectionChanged(const QStringList& selection);
    /**
     * An entity changed (an undo, the inspector, or this tool's own edit): the pick stays only
     * while its route has as many waypoints as before (the same ones, moved perhaps). Else it is
     * dropped, so Del never deletes a waypoint nobody picked, nor is swallowed by a pick that no
     * longer exists; this tool's own adds and deletes pick again after their edit.
     */
    void entityChanged(const QString& name, std::size_t waypointsBefore);

private:
    /** The single selected entity when it is a patrol route. */
    const Entry* selectedRoute(QString* name = nullptr) const;
    /** True when a waypoint of the selected route is picked: Del is then the waypoint's. */
    bool waypointPicked() const;
    void addWaypoint(QPointF at);
    void moveWaypoint(QPointF at, Qt::KeyboardModifiers modifiers);
    void deleteWaypoint();

    struct Drag {
        int index = -1;
        std::vector<ai::Waypoint> start;
    };

    ToolContext m_context;
    WaypointPick m_picked;
    std::optional<Drag> m_drag;
    int m_dragCount = 0; // each drag's own merge key
};

} // namespace kage::studio::viewport
