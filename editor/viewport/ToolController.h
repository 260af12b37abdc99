#pragma once

#include "editor/viewport/ViewportTool.h"

#include <vector>

class QEvent;
class QWidget;

namespace kage::studio::viewport {

/**
 * Routes the render widget's mouse and key events to the viewport's tools (TrenchBroom's tool
 * controller). Each event is offered to the tools in turn until one takes it:
 * - a press first to the camera tool (fly mode, right button), then, for a left press without
 *   Alt, to the press chain: the smallest targets first (a waypoint handle before the box
 *   widget's handles before the gizmo's), the selection last;
 * - moves and releases to the camera tool, then to the drag chain: the tool whose drag is in
 *   progress answers (a release only for the left button);
 * - keys to every tool (fly keys, Del on a picked waypoint), and the view takes them all so
 *   VTK's own keys (w wireframe, e exit, ...) stay off;
 * - the wheel to the tools, else to VTK (zoom).
 * handle() returns true when the event is the tools', false when VTK's camera style gets it.
 */
class ToolController {
public:
    ToolController(QWidget& view, ViewportTool& camera, std::vector<ViewportTool*> pressChain,
                   std::vector<ViewportTool*> dragChain);

    bool handle(QEvent& event);

private:
    bool mousePress(const QMouseEvent& event);
    bool mouseMove(const QMouseEvent& event);
    bool mouseRelease(const QMouseEvent& event);
    bool shortcutOverride(QKeyEvent& event);
    bool keyPress(const QKeyEvent& event);
    bool keyRelease(const QKeyEvent& event);
    bool wheel(const QWheelEvent& event);

    QWidget& m_view;
    ViewportTool& m_camera;
    std::vector<ViewportTool*> m_pressChain, m_dragChain, m_all;
};

} // namespace kage::studio::viewport
