#include "editor/viewport/ToolController.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>
#include <QWidget>

#include <algorithm>

namespace kage::studio::viewport {

namespace {

/** Offers an event down a chain: true when a tool took it, false when it is VTK's. */
template <class Event, class Call>
bool offer(const std::vector<ViewportTool*>& chain, const Event& event, Call call) {
    for (ViewportTool* tool : chain)
        switch ((tool->*call)(event)) {
        case ToolAnswer::Handled:
            return true;
        case ToolAnswer::ToVtk:
            return false;
        case ToolAnswer::Pass:
            break;
        }
    return false;
}

} // namespace

ToolController::ToolController(QWidget& view, ViewportTool& camera,
                               std::vector<ViewportTool*> pressChain,
                               std::vector<ViewportTool*> dragChain)
    : m_view(view), m_camera(camera), m_pressChain(std::move(pressChain)),
      m_dragChain(std::move(dragChain)) {
    m_all.push_back(&m_camera);
    for (const auto* chain : {&m_pressChain, &m_dragChain})
        for (ViewportTool* tool : *chain)
            if (std::find(m_all.begin(), m_all.end(), tool) == m_all.end()) m_all.push_back(tool);
}

bool ToolController::handle(QEvent& event) {
    switch (event.type()) {
    case QEvent::ShortcutOverride:
        return shortcutOverride(static_cast<QKeyEvent&>(event));
    case QEvent::KeyPress:
        return keyPress(static_cast<QKeyEvent&>(event));
    case QEvent::KeyRelease:
        return keyRelease(static_cast<QKeyEvent&>(event));
    case QEvent::Wheel:
        return wheel(static_cast<QWheelEvent&>(event));
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonDblClick:
        return mousePress(static_cast<QMouseEvent&>(event));
    case QEvent::MouseMove:
        return mouseMove(static_cast<QMouseEvent&>(event));
    case QEvent::MouseButtonRelease:
        return mouseRelease(static_cast<QMouseEvent&>(event));
    default:
        return false;
    }
}

bool ToolController::mousePress(const QMouseEvent& event) {
    m_view.setFocus(Qt::MouseFocusReason);
    if (m_camera.mousePress(event) == ToolAnswer::Handled) return true;
    if (event.button() != Qt::LeftButton || (event.modifiers() & Qt::AltModifier))
        return false; // Alt+left orbits, the middle button is VTK's
    return offer(m_pressChain, event, &ViewportTool::mousePress);
}

bool ToolController::mouseMove(const QMouseEvent& event) {
    if (m_camera.mouseMove(event) == ToolAnswer::Handled) return true;
    return offer(m_dragChain, event, &ViewportTool::mouseMove);
}

bool ToolController::mouseRelease(const QMouseEvent& event) {
    if (m_camera.mouseRelease(event) == ToolAnswer::Handled) return true;
    if (event.button() != Qt::LeftButton) return false;
    return offer(m_dragChain, event, &ViewportTool::mouseRelease);
}

bool ToolController::shortcutOverride(QKeyEvent& event) {
    for (const ViewportTool* tool : m_all)
        if (tool->overridesShortcut(event)) {
            event.accept();
            return true;
        }
    return false;
}

bool ToolController::keyPress(const QKeyEvent& event) {
    for (ViewportTool* tool : m_all)
        if (tool->keyPress(event)) return true;
    return true; // VTK's own keys (w wireframe, e exit, ...) stay off
}

bool ToolController::keyRelease(const QKeyEvent& event) {
    for (ViewportTool* tool : m_all)
        tool->keyRelease(event);
    return true;
}

bool ToolController::wheel(const QWheelEvent& event) {
    for (ViewportTool* tool : m_all)
        if (tool->wheel(event)) return true;
    return false;
}

} // namespace kage::studio::viewport
