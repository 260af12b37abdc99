#include "runtime/render/Hud.h"

#include "runtime/render/HudText.h"

#include <algorithm>
#include <cmath>

namespace kage::render {

namespace {

/** The HUD's unit of size: a sixtieth of the window's height, at least 4 pixels. */
float unitOf(float height) {
    return std::max(4.0f, height / 60.0f);
}

/** Text centred on `centreX` from `top`. */
void addCentredText(std::vector<OverlayQuad>& quads, std::string_view text, float centreX,
                    float top, float pixel, glm::vec4 colour) {
    auto glyphs = textQuads(text, {centreX - textWidth(text, pixel) / 2, top}, pixel, colour);
    quads.insert(quads.end(), glyphs.begin(), glyphs.end());
}

} // namespace

void Hud::notify(std::string caption) {
    m_notifications.push_back({std::move(caption), std::nullopt});
}

void Hud::showEnd(EndSummary summary) {
    m_end = std::move(summary);
    m_screen = HudScreen::End;
}

std::vector<OverlayQuad> Hud::build(double time, int width, int height) {
    std::vector<OverlayQuad> quads;
    auto w = float(width), h = float(height);
    if (m_screen == HudScreen::Loading) {
        OverlayQuad screen;
        screen.size = {w, h};
        screen.material = "Base/materials/LoadingScreen.kmaterial";
        quads.push_back(screen);
        return quads;
    }
    if (m_screen == HudScreen::End) {
        addEndScreen(quads, w, h);
        return quads;
    }
    addBars(quads, w, h);
    addNotification(quads, time, w, h);
    return quads;
}

void Hud::addBars(std::vector<OverlayQuad>& quads, float, float h) const {
    // The bars: bottom left, on a panel with soft 8-bit alpha edges.
    float unit = unitOf(h);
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
}

void Hud::addNotification(std::vector<OverlayQuad>& quads, double time, float w, float h) {
    // The oldest notification shows; its clock starts now if this is its first frame.
    while (!m_notifications.empty() && m_notifications.front().start &&
           time - *m_notifications.front().start > kNotificationSeconds)
        m_notifications.erase(m_notifications.begin());
    if (m_notifications.empty()) return;
    Notification& n = m_notifications.front();
    if (!n.start) n.start = time;
    float unit = unitOf(h);
    int frame =
        std::min(kNotificationFrames - 1, int(std::floor((time - *n.start) * kNotificationFps)));
    OverlayQuad notice;
    notice.size = {unit * 16, unit * 4};
    notice.position = {(w - notice.size.x) / 2, unit * 2};
    notice.material = "Base/materials/PickupNotice.kmaterial";
    // Frames stacked top to bottom in the image; v runs bottom to top.
    float f = 1.0f / float(kNotificationFrames);
    notice.uv = {0, 1 - f * float(frame + 1), 1, 1 - f * float(frame)};
    // The caption first, so the animation stays the last quad of the frame.
    if (!n.caption.empty())
        addCentredText(quads, n.caption, w / 2, notice.position.y + notice.size.y + unit * 0.5f,
                       std::max(1.0f, std::floor(unit / 4)), {1, 0.95f, 0.8f, 1});
    quads.push_back(notice);
}

void Hud::addEndScreen(std::vector<OverlayQuad>& quads, float w, float h) const {
    // The game's last frame stays visible, dimmed, under the summary.
    OverlayQuad dim;
    dim.size = {w, h};
    dim.material = "Base/materials/UnlitAlpha.kmaterial";
    dim.colour = {0, 0, 0, 0.7f};
    quads.push_back(dim);
    // Letters as large as the height allows, smaller where a line would not fit the width.
    auto fit = [w](std::string_view text, float pixel) {
        float widest = std::floor(w * 0.9f / std::max(1.0f, textWidth(text, 1)));
        return std::max(1.0f, std::min(pixel, widest));
    };
    float title = fit(m_end.title, std::max(2.0f, std::floor(h / 45)));
    float line = std::max(1.0f, std::floor(title / 2));
    for (const std::string& text : m_end.lines)
        line = fit(text, line);
    float y = h * 0.3f;
    addCentredText(quads, m_end.title, w / 2, y, title, {1, 0.9f, 0.6f, 1});
    y += float(kGlyphRows + 5) * title;
    for (const std::string& text : m_end.lines) {
        addCentredText(quads, text, w / 2, y, line, {0.9f, 0.9f, 0.9f, 1});
        y += float(kGlyphRows + 4) * line;
    }
}

void Hud::submit(Renderer& renderer, double time) {
    for (const OverlayQuad& q : build(time, renderer.width(), renderer.height()))
        renderer.submit(q);
}

} // namespace kage::render
