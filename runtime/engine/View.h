#pragma once

#include "runtime/core/Error.h"
#include "runtime/gameplay/Session.h"
#include "runtime/lighting/LightComponents.h"
#include "runtime/render/Hud.h"
#include "runtime/render/Renderer.h"

#include <glm/vec3.hpp>

#include <memory>

namespace kage::engine {

class Engine;

/**
 * What the HUD shows for the player, each 0..1, read from the game:
 * * health: Engine::playerState()'s health / maxHealth (1 without a player or a Health);
 * * light: how lit the player stands, lighting::lightLevelAt (the scene's Light components, sound
 *   halos excluded, and `ambient`) at the player's position: the same function perception reads;
 * * sound: how loud the player is, the louder of (a) the loudest `noise` of the SoundSource
 *   components on the player entity and (b) the player's noise events in the session's log
 *   (footsteps, landings…), each fading linearly to 0 over kHudNoiseSeconds after its tick.
 * The player is the entity with a PlayerController (Engine::playerState); without one, health is
 * full and light is measured at the PlayerStart (nothing is heard there).
 */
render::HudValues playerHudValues(Engine& engine, glm::vec3 ambient = lighting::kDefaultAmbient);

/**
 * The game's camera while playing (not spectating): the third-person follow camera
 * (gameplay::FollowCamera) behind whom the scene's active Camera follows (`Camera.follow`), else
 * the player, turned by the session's look yaw and pitch and pulled in where the static world is
 * in the way (never by a trigger volume). `lens` gives the field of view and clip planes. Returns
 * false, leaving `camera` alone, when there is nobody to follow or no physics yet.
 */
bool followCamera(Engine& engine, render::Camera& camera);

/** Seconds a noise event of the player's keeps the HUD's sound bar up (fading linearly). */
inline constexpr double kHudNoiseSeconds = 0.5;

/** The end screen's text for a session that ended: "You were caught" (reason `caught`),
 *  "Mission complete" (`target reached`; any other reason is shown as it is), then the score's
 *  counters and awards. */
render::EndSummary endSummary(const gameplay::Session& session);

/**
 * The render façade hosts draw the engine's game through (`kage play`'s window, the studio's
 * play viewport): the renderer, the particle systems the engine's particles stage simulates
 * (Engine::particles) and the HUD, kept in step with the engine. It needs only a current OpenGL 3.3
 * core context (made by the host: GLFW, a QOpenGLWidget, EGL), and draws into the bound
 * framebuffer. \code engine::View view(engine); if (!view.initialize(diagnostics)) return;       //
 * with the host's context current for (;;) { engine.tick(dt); view.update(); // the HUD follows the
 * ticks view.render(camera, width, height, clock, diagnostics);
 * }
 * \endcode
 * The engine must outlive the view.
 */
class View {
public:
    explicit View(Engine& engine);
    ~View();

    /** Compiles the base programs; false (with reasons) when the context cannot run them. */
    bool initialize(core::Diagnostics& diagnostics);

    /** With the HUD from the game: reads its values, turns the session's new notifications into HUD
     * notifications (each once, in order) and shows the end screen once the session ended. */
    void update();

    /**
     * Draws the scene seen by `camera` into the bound framebuffer of `width` x `height`
     * pixels, then the HUD (its notifications run on `hudClock`, seconds). A scene without
     * lights is shown under a dim default moon rather than black. An empty size (a minimised
     * window) draws nothing. Problems go to `diagnostics`, each once.
     */
    void render(const render::Camera& camera, int width, int height, double hudClock,
                core::Diagnostics& diagnostics);

    render::Renderer& renderer() { return *m_renderer; }
    render::Hud& hud() { return m_hud; }
    /** Whether update() reads the HUD's values from the game (on) or leaves them to the host. */
    void setHudFromGame(bool on) { m_hudFromGame = on; }

private:
    Engine& m_engine;
    std::unique_ptr<render::Renderer> m_renderer;
    render::Hud m_hud;
    /** The HUD's part of update(): values, new notifications, the end screen. */
    void updateHud();

    std::size_t m_notificationsShown = 0; // session notifications already handed to the HUD
    bool m_hudFromGame = true;
};

} // namespace kage::engine
