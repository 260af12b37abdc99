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

/** What the end screen says: a title ("Mission complete", "You were caught") and the lines under
 *  it (the score). */
struct EndSummary {
    std::string title;
    std::vector<std::string> lines;
};

/**
 * The game's 2D layer (thesis 6.4): health, light and sound bars on a translucent panel,
 * pickup notifications, and the loading and end screens, as overlay quads for the renderer.
 * Text (notification captions, the end screen) is drawn with HudText.h's built-in pixel font.
 * The end screen dims the game's frame and writes its summary over it; the loading screen covers
 * the window with its image.
 *
 * A pickup notification is an animated texture (frames stacked vertically). The thesis's
 * notification started mid-animation because its texture's clock ran from load time; here a
 * notification's clock starts on the first frame it is drawn, so the player always sees
 * frame 0 first.
 * \code
 * Hud hud;
 * hud.setValues({.health = 0.8f, .light = 0.3f});
 * hud.notify("Health pack");
 * hud.submit(renderer, now); // each frame, after the scene
 * hud.showEnd({"Mission complete", {"Pickups 3"}});
 * \endcode
 */
class Hud {
public:
    void setValues(const HudValues& values) { m_values = values; }
    const HudValues& values() const { return m_values; }
    void showScreen(HudScreen screen) { m_screen = screen; }
    HudScreen screen() const { return m_screen; }
    /** Shows the end screen with `summary`. */
    void showEnd(EndSummary summary);
    const EndSummary& endSummary() const { return m_end; }
    /** Queues a pickup notification with a caption under its animation ("" for none); it starts
     *  when next drawn. */
    void notify(std::string caption);
    void notifyPickup() { notify({}); }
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
        std::string caption;
        std::optional<double> start; // set on the first frame drawn
    };
    void addBars(std::vector<OverlayQuad>& quads, float width, float height) const;
    void addNotification(std::vector<OverlayQuad>& quads, double time, float width, float height);
    void addEndScreen(std::vector<OverlayQuad>& quads, float width, float height) const;

    HudValues m_values;
    HudScreen m_screen = HudScreen::Playing;
    EndSummary m_end;
    std::vector<Notification> m_notifications;
};

} // namespace kage::render
