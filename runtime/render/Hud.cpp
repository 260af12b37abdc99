#include "runtime/render/Hud.h"

#include <algorithm>
#include <cmath>

namespace kage::render {

void Hud::notifyPickup() {
    m_notifications.push_back({});
}

std::vector<OverlayQuad> Hud::build(double time, int width, int height) {
    std::vector<OverlayQuad> quads;
    auto w = float(width), h = float(height);
    if (m_screen != HudScreen::Playing) {
        OverlayQuad screen;
        screen.size = {w, h};
        screen.material = m_screen == HudScreen::Loading ? "Base/materials/LoadingScreen.kmaterial"
                                                         : "Base/materials/EndScreen.kmaterial";
        quads.push_back(screen);
        return quads;
    }
    // The bars: bottom left, on a panel with soft 8-bit alpha edges.
    float unit = std::max(4.0f, h / 60.0f);
    float barWidth = unit * 16, barHeight = unit, gap = unit * 0.6f;
    glm::vec2 origin(unit * 1.5f, h - unit * 1.5f - 3 * barHeight - 2 * gap);
    OverlayQuad panel;
    panel.position = origin - glm::vec2(unit * 0.8f);
    panel.size = {barWidth + unit * 1.6f, 3 * barHeight + 2 * gap + unit * 1.6f};
    panel.material = "Base/materials/HudPanel.kmaterial";
    quads.push_back(panel);
    const glm::vec4 colours[3] = {
        {0.85f, 0.12f, 0.1f, 1}, {0.95f, 0.85f, 0.35f, 1}, {0.35f, 0.65f, 1.0f, 1}};
    const float values[3] = {m_values.health, m_values.light, m_values.sound};
    for (int i = 0; i < 3; ++i) {
        float v = std::clamp(values[i], 0.0f, 1.0f);
        glm::vec2 at = origin + glm::vec2(0, float(i) * (barHeight + gap));
        OverlayQuad back;
        back.position = at;
        back.size = {barWidth, barHeight};
        back.material = "Base/materials/Unlit.kmaterial";
        back.colour = colours[i] * glm::vec4(0.25f, 0.25f, 0.25f, 1);
        quads.push_back(back);
        if (v <= 0) continue;
        OverlayQuad fill = back;
        fill.size.x = barWidth * v;
        fill.colour = colours[i];
        quads.push_back(fill);
    }
    // Notifications: the oldest one shows; its clock starts now if this is its first frame.
    while (!m_notifications.empty() && m_notifications.front().start &&
           time - *m_notifications.front().start > kNotificationSeconds)
        m_notifications.erase(m_notifications.begin());
    if (!m_notifications.empty()) {
        Notification& n = m_notifications.front();
        if (!n.start) n.start = time;
        int frame = std::min(kNotificationFrames - 1,
                             int(std::floor((time - *n.start) * kNotificationFps)));
        OverlayQuad notice;
        notice.size = {unit * 16, unit * 4};
        notice.position = {(w - notice.size.x) / 2, unit * 2};
        notice.material = "Base/materials/PickupNotice.kmaterial";
        // Frames stacked top to bottom in the image; v runs bottom to top.
        float f = 1.0f / float(kNotificationFrames);
        notice.uv = {0, 1 - f * float(frame + 1), 1, 1 - f * float(frame)};
        quads.push_back(notice);
    }
    return quads;
}

void Hud::submit(Renderer& renderer, double time) {
    for (const OverlayQuad& q : build(time, renderer.width(), renderer.height()))
        renderer.submit(q);
}

} // namespace kage::render
