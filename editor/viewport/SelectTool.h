#pragma once

#include "editor/viewport/ViewportTool.h"

#include <QPoint>

#include <optional>

class QRubberBand;
class QWidget;

namespace kage::studio::viewport {

class PatrolRouteTool;

/**
 * Selection: a left click selects what is under the cursor (Shift or Ctrl adds or removes it), a
 * left drag draws a rubber band and selects every visible entity whose centre is inside. A
 * click on a route's waypoint picks that waypoint too (through the route tool). It is the last
 * tool asked: a left press no other tool took starts a click or a box.
 */
class SelectTool : public ViewportTool {
public:
    SelectTool(ToolContext context, QWidget& view, PatrolRouteTool& routes);

    ToolAnswer mousePress(const QMouseEvent& event) override;
    ToolAnswer mouseMove(const QMouseEvent& event) override;
    ToolAnswer mouseRelease(const QMouseEvent& event) override;

private:
    QStringList boxSelection(QPoint press, QPoint release, QStringList selection) const;

    ToolContext m_context;
    PatrolRouteTool& m_routes;
    QRubberBand* m_rubberBand; // a child of the view
    std::optional<QPoint> m_pressAt;
};

} // namespace kage::studio::viewport
