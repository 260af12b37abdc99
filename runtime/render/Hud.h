#pragma once

#include "runtime/render/Renderer.h"

#include <optional>
#include <string>
#include <vector>

namespace kage::render {

/** The values the HUD shows, each 0..1: the player's health, how lit and how loud the player is. */
struct HudValues {
    float health = 1;
    float light = 0;
    float sound = 0;
};

enum class HudScreen { Playing, Loading, End };

/**
 * The game's 2D layer (thesis 6.4): health, light and sound bars on a translucent panel,
 * pickup notifications, and the loading and end screens, as overlay quads for the renderer.
 *
 * A pickup notification is an animated texture (frames stacked vertically). The thesis's
 * notification started mid-animation because its texture's clock ran from load time; here a
 * notification's clock starts on the first frame it is drawn, so the player always sees
 * frame 0 first.
 * \code
 * Hud hud;
 * hud.setValues({.health = 0.8f, .light = 0.3f});
 * hud.notifyPickup();
 * hud.submit(renderer, now); // each frame, after the scene
 * \endcode
 */
class Hud {
public:
    void setValues(const HudValues& values) { m_values = values; }
    const HudValues& values() const { return m_values; }
    void showScreen(HudScreen screen) { m_screen = screen; }
    HudScreen screen() const { return m_screen; }
    /** Queues a pickup notification; it starts when next drawn. */
    void notifyPickup();
    int pendingNotifications() const { return int(m_notifications.size()); }

    /** The quads of this frame for a `width` x `height` window; starts and retires notifications.
     */
    std::vector<OverlayQuad> build(double time, int width, int height);
    void submit(Renderer& renderer, double time);

    static constexpr int kNotificationFrames = 4;
    static constexpr double kNotificationFps = 8;
    static constexpr double kNotificationSeconds = 2;

private:
    struct Notification {
        std::optional<double> start; // set on the first frame drawn
    };
    HudValues m_values;
    HudScreen m_screen = HudScreen::Playing;
    std::vector<Notification> m_notifications;
};

} // namespace kage::render
