#pragma once

#include "runtime/gameplay/InputMap.h"
#include "runtime/gameplay/InputScript.h"
#include "runtime/scene/System.h"

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace kage::gameplay {

struct Session;

/**
 * The first stage of the engine's step: this tick's actions and look direction into the
 * Session (Session::actions, lookYaw, lookPitch), from one of two sources —
 *
 * * a scripted input (setScript, `kage play --input`): the events whose tick has come apply,
 *   in file order, and every value holds until changed; live input is ignored;
 * * live input that the host sets between steps (the game window): keys and mouse buttons
 *   held (setKey, setMouseButton) go through the input map to the actions' values, and the
 *   mouse motion since the last step (addMouseMotion) turns the view by the map's sensitivity.
 *
 * Then, in the map's action order, each action that went from up to down this tick (see
 * InputMap) runs its command line through scene::Console; a command that fails is logged in
 * Session::runtimeErrors with the map's `file:line:col` of the command, never fatal.
 *
 * load() reads the project's input map (loadProjectInputMap); a broken map refuses the engine's
 * load. Yaw is kept in [0, 360) and pitch in [−89, 89] degrees. Nothing here reads a clock: the
 * same script gives the same actions on the same ticks.
 * \code
 * engine.loadProject(project, "", diagnostics);
 * gameplay::InputSystem& input = *engine.input();
 * if (auto script = gameplay::loadInputScript("walk.kinput", &input.map(),
 *                                             engine.project().fixedStepRate, diagnostics))
 *     input.setScript(std::move(*script));
 * \endcode
 */
class InputSystem : public scene::System {
public:
    explicit InputSystem(Session& session) : m_session(session) {}

    std::string_view name() const override { return "input"; }
    void load(scene::WorldContext& world, core::Diagnostics& diagnostics) override;
    void step(scene::WorldContext& world) override;
    void clear() override;

    /** The project's input map (empty until load). */
    const InputMap& map() const { return m_map; }
    /** Plays `script` from the next step on (its ticks count from the run's first step). */
    void setScript(InputScript script);
    bool scripted() const { return m_script.has_value(); }

    // ---- live input, set by the host between steps (codes are GLFW's, see Keys.h) ----
    void setKey(int keyCode, bool down);
    void setMouseButton(int button, bool down);
    /** Mouse motion in pixels since the last call (right and down positive). */
    void addMouseMotion(double dx, double dy);
    /** Releases every key and button (the window lost focus). */
    void releaseAll();

private:
    void applyScript(long long tick);
    void applyLive();
    void runPressedCommands(scene::WorldContext& world);
    void setLook(float yaw, float pitch);

    Session& m_session;
    InputMap m_map;
    std::optional<InputScript> m_script;
    std::size_t m_nextEvent = 0;
    std::map<std::string, float, std::less<>> m_values; // every map action's value now
    std::set<std::string, std::less<>> m_down;          // actions down after the last step
    std::set<int> m_keys;                               // live: keys held
    std::set<int> m_buttons;                            // live: mouse buttons held
    double m_mouseX = 0, m_mouseY = 0;                  // live: motion not yet applied
    float m_yaw = 0, m_pitch = 0;
};

} // namespace kage::gameplay
