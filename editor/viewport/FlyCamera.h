#pragma once

#include "editor/viewport/ViewportTool.h"

#include <QElapsedTimer>
#include <QPoint>
#include <QTimer>

#include <set>

namespace kage::studio::viewport {

class ViewportCamera;

/**
 * Fly mode: while the right button is held (without Alt) the mouse looks around and W/A/S/D/Q/E
 * move the camera (forward, left, back, right, down, up) at a speed the wheel sets (metres per
 * second, 1.25x a notch). The first tool asked: while flying, the movement keys are not the tool
 * shortcuts.
 */
class FlyCamera : public ViewportTool {
public:
    FlyCamera(ViewportCamera& camera, ToolHost& host);

    ToolAnswer mousePress(const QMouseEvent& event) override;
    ToolAnswer mouseMove(const QMouseEvent& event) override;
    ToolAnswer mouseRelease(const QMouseEvent& event) override;
    bool overridesShortcut(const QKeyEvent& event) const override;
    bool keyPress(const QKeyEvent& event) override;
    void keyRelease(const QKeyEvent& event) override;
    bool wheel(const QWheelEvent& event) override;

    bool flying() const { return m_flying; }
    double speed() const { return m_speed; }
    void stop() { m_timer.stop(); }

private:
    void step();
    void look(QPoint at);

    ViewportCamera& m_camera;
    ToolHost& m_host;
    bool m_flying = false;
    QPoint m_last;
    std::set<int> m_keys;
    double m_speed = 5.0; // metres per second
    QTimer m_timer;
    QElapsedTimer m_clock;
};

} // namespace kage::studio::viewport
