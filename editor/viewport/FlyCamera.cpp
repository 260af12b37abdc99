#include "editor/viewport/FlyCamera.h"

#include "editor/viewport/ViewportCamera.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

#include <algorithm>

namespace kage::studio::viewport {

namespace {

bool isFlyKey(int key) {
    return key == Qt::Key_W || key == Qt::Key_A || key == Qt::Key_S || key == Qt::Key_D ||
           key == Qt::Key_Q || key == Qt::Key_E;
}

} // namespace

FlyCamera::FlyCamera(ViewportCamera& camera, ToolHost& host) : m_camera(camera), m_host(host) {
    m_timer.setInterval(16);
    QObject::connect(&m_timer, &QTimer::timeout, [this] { step(); });
}

ToolAnswer FlyCamera::mousePress(const QMouseEvent& event) {
    if (event.button() != Qt::RightButton || (event.modifiers() & Qt::AltModifier))
        return ToolAnswer::Pass;
    m_flying = true;
    m_last = event.pos();
    m_keys.clear();
    m_clock.start();
    m_timer.start();
    return ToolAnswer::Handled;
}

ToolAnswer FlyCamera::mouseMove(const QMouseEvent& event) {
    if (!m_flying) return ToolAnswer::Pass;
    look(event.pos());
    return ToolAnswer::Handled;
}

ToolAnswer FlyCamera::mouseRelease(const QMouseEvent& event) {
    if (event.button() != Qt::RightButton || !m_flying) return ToolAnswer::Pass;
    m_flying = false;
    m_keys.clear();
    m_timer.stop();
    return ToolAnswer::Handled;
}

bool FlyCamera::overridesShortcut(const QKeyEvent& event) const {
    return m_flying && isFlyKey(event.key());
}

bool FlyCamera::keyPress(const QKeyEvent& event) {
    if (!m_flying || !isFlyKey(event.key())) return false;
    m_keys.insert(event.key());
    return true;
}

void FlyCamera::keyRelease(const QKeyEvent& event) {
    if (!event.isAutoRepeat()) m_keys.erase(event.key());
}

bool FlyCamera::wheel(const QWheelEvent& event) {
    if (!m_flying) return false;
    m_speed = flySpeedAfterWheel(m_speed, event.angleDelta().y());
    return true;
}

void FlyCamera::step() {
    double dt = std::min(0.1, m_clock.restart() / 1000.0);
    if (!m_flying || m_keys.empty()) return;
    FlyKeys keys;
    keys.forward = m_keys.count(Qt::Key_W);
    keys.back = m_keys.count(Qt::Key_S);
    keys.right = m_keys.count(Qt::Key_D);
    keys.left = m_keys.count(Qt::Key_A);
    keys.up = m_keys.count(Qt::Key_E);
    keys.down = m_keys.count(Qt::Key_Q);
    glm::dvec3 move = flyDirection(m_camera.eye(), m_camera.focalPoint(), keys);
    move *= m_speed * dt;
    m_camera.moveBy(move);
    m_host.requestRender();
}

void FlyCamera::look(QPoint at) {
    QPoint delta = at - m_last;
    m_last = at;
    m_camera.yaw(-delta.x() * 0.25);
    m_camera.pitchLevelled(
        clampedPitchTurn(m_camera.eye(), m_camera.focalPoint(), -delta.y() * 0.25));
    m_host.requestRender();
}

} // namespace kage::studio::viewport
