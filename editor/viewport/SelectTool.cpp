#include "editor/viewport/SelectTool.h"

#include "editor/model/Document.h"
#include "editor/model/Text.h"
#include "editor/viewport/PatrolRouteTool.h"
#include "editor/viewport/SceneActors.h"
#include "editor/viewport/ViewportCamera.h"

#include <QMouseEvent>
#include <QRect>
#include <QRubberBand>

namespace kage::studio::viewport {

SelectTool::SelectTool(ToolContext context, QWidget& view, PatrolRouteTool& routes)
    : m_context(context), m_routes(routes),
      m_rubberBand(new QRubberBand(QRubberBand::Rectangle, &view)) {}

ToolAnswer SelectTool::mousePress(const QMouseEvent& event) {
    m_pressAt = event.pos();
    return ToolAnswer::Handled;
}

ToolAnswer SelectTool::mouseMove(const QMouseEvent& event) {
    if (!m_pressAt || !(event.buttons() & Qt::LeftButton)) return ToolAnswer::Pass;
    if ((event.pos() - *m_pressAt).manhattanLength() > 4) {
        m_rubberBand->setGeometry(QRect(*m_pressAt, event.pos()).normalized());
        m_rubberBand->show();
    }
    return ToolAnswer::Handled;
}

QStringList SelectTool::boxSelection(QPoint press, QPoint release, QStringList selection) const {
    ScreenRect box = selectionRect({press.x(), press.y()}, {release.x(), release.y()});
    for (const std::string& name : m_context.document.scene().entityNames()) {
        QString n = toQt(name);
        const Entry* entry = m_context.scene.find(n);
        if (!entry || !entry->visible) continue;
        if (auto c = m_context.scene.centre(n))
            if (auto p = m_context.camera.project(glm::dvec3(*c));
                p && box.contains({p->x(), p->y()}) && !selection.contains(n))
                selection << n;
    }
    return selection;
}

ToolAnswer SelectTool::mouseRelease(const QMouseEvent& event) {
    if (!m_pressAt) return ToolAnswer::Pass;
    QPoint press = *m_pressAt;
    m_pressAt.reset();
    bool add = event.modifiers() & (Qt::ShiftModifier | Qt::ControlModifier);
    QStringList selection = add ? m_context.document.selection() : QStringList();
    if (m_rubberBand->isVisible()) { // box selection: every entity whose centre is inside
        m_rubberBand->hide();
        m_context.document.setSelection(boxSelection(press, event.pos(), selection));
        return ToolAnswer::Handled;
    }
    QString name = m_context.scene.pick(event.localPos());
    if (!name.isEmpty()) {
        if (add && selection.contains(name))
            selection.removeAll(name);
        else
            selection << name;
    }
    // A click on a route's waypoint picks that waypoint too.
    if (const Entry* entry = m_context.scene.find(name);
        !add && entry && !entry->waypoints.empty()) {
        m_context.document.setSelection(selection);
        if (int index = m_routes.waypointHit(event.localPos()); index >= 0)
            m_routes.selectWaypoint(name, index);
        return ToolAnswer::Handled;
    }
    m_context.document.setSelection(selection);
    return ToolAnswer::Handled;
}

} // namespace kage::studio::viewport
