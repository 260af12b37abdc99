#include "runtime/gameplay/InputSystem.h"

#include "runtime/core/Log.h"
#include "runtime/gameplay/Session.h"
#include "runtime/scene/Console.h"

#include <algorithm>
#include <cmath>

namespace kage::gameplay {

namespace {

/** Down while the value's magnitude is at least a half (InputMap). */
bool isDown(float value) {
    return std::fabs(value) >= 0.5f;
}

} // namespace

void InputSystem::load(scene::WorldContext& world, core::Diagnostics& diagnostics) {
    clear();
    if (auto map = loadProjectInputMap(world.project, world.files, diagnostics))
        m_map = std::move(*map);
    for (const InputAction& action : m_map.actions)
        m_values[action.name] = 0.0f;
}

void InputSystem::clear() {
    m_map = {};
    m_script.reset();
    m_nextEvent = 0;
    m_values.clear();
    m_down.clear();
    releaseAll();
    m_yaw = m_pitch = 0;
}

void InputSystem::setScript(InputScript script) {
    m_script = std::move(script);
    m_nextEvent = 0;
}

void InputSystem::setKey(int keyCode, bool down) {
    if (down)
        m_keys.insert(keyCode);
    else
        m_keys.erase(keyCode);
}

void InputSystem::setMouseButton(int button, bool down) {
    if (down)
        m_buttons.insert(button);
    else
        m_buttons.erase(button);
}

void InputSystem::addMouseMotion(double dx, double dy) {
    m_mouseX += dx;
    m_mouseY += dy;
}

void InputSystem::releaseAll() {
    m_keys.clear();
    m_buttons.clear();
    m_mouseX = m_mouseY = 0;
}

void InputSystem::setLook(float yaw, float pitch) {
    m_yaw = std::fmod(yaw, 360.0f);
    if (m_yaw < 0) m_yaw += 360.0f;
    if (m_yaw >= 360.0f) m_yaw = 0.0f; // fmod of a tiny negative can round up to 360
    m_pitch = std::clamp(pitch, -89.0f, 89.0f);
}

void InputSystem::applyScript(long long tick) {
    for (; m_nextEvent < m_script->events.size(); ++m_nextEvent) {
        const InputEvent& event = m_script->events[m_nextEvent];
        if (event.tick > tick) break;
        if (event.kind == InputEvent::Kind::Action)
            m_values[event.action] = std::clamp(event.value, -1.0f, 1.0f);
        else
            setLook(event.yaw.value_or(m_yaw), event.pitch.value_or(m_pitch));
    }
}

void InputSystem::applyLive() {
    auto held = [this](const InputBinding& binding) {
        const std::set<int>& pressed =
            binding.device == InputBinding::Device::Key ? m_keys : m_buttons;
        return pressed.count(binding.code) > 0;
    };
    for (const InputAction& action : m_map.actions)
        m_values[action.name] = InputMap::value(action, held);
    if (m_map.look.enabled) {
        float s = m_map.look.sensitivity;
        float pitchSign = m_map.look.invertY ? 1.0f : -1.0f; // moving the mouse up looks up
        setLook(m_yaw + float(m_mouseX) * s, m_pitch + pitchSign * float(m_mouseY) * s);
    }
    m_mouseX = m_mouseY = 0;
}

void InputSystem::runPressedCommands(scene::WorldContext& world) {
    std::set<std::string, std::less<>> down;
    for (const auto& [name, value] : m_values)
        if (isDown(value)) down.insert(name);
    for (const InputAction& action : m_map.actions) {
        if (action.command.empty() || !down.count(action.name) || m_down.count(action.name))
            continue;
        scene::Console console(world.entities);
        scene::ConsoleResult result = console.execute(action.command);
        if (result.ok) continue;
        core::Diagnostic failure{core::Severity::Error, action.commandWhere,
                                 "input action `" + action.name + "`: command `" + action.command +
                                     "` failed at tick " + std::to_string(world.tick) + ": " +
                                     result.error};
        m_session.runtimeErrors.push_back(failure.toString());
        core::log(core::LogLevel::Warning, "input", failure.toString());
    }
    m_down = std::move(down);
}

void InputSystem::step(scene::WorldContext& world) {
    if (m_script)
        applyScript(world.tick);
    else
        applyLive();
    m_session.actions.clear();
    for (const auto& [name, value] : m_values)
        m_session.actions[name] = value;
    m_session.lookYaw = m_yaw;
    m_session.lookPitch = m_pitch;
    runPressedCommands(world);
}

} // namespace kage::gameplay
