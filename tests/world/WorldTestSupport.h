#pragma once

// Loads a Reference scene of the demo project into a real engine, for the world tests.

#include "runtime/engine/Engine.h"
#include "runtime/gameplay/InputScript.h"
#include "runtime/gameplay/InputSystem.h"
#include "runtime/gameplay/PhysicsSystem.h"
#include "runtime/scene/Entity.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace kage::test {

/** An engine playing `Reference/scenes/<name>.kscene` of projects/SilenceOfNight. */
class WorldScene {
public:
    explicit WorldScene(const std::string& name) {
        core::Diagnostics d;
        loaded = engine.loadProject(std::string(KAGE_SOURCE_DIR) + "/projects/SilenceOfNight",
                                    "Reference/scenes/" + name + ".kscene", d);
        diagnostics = d.toString();
    }

    gameplay::PhysicsSystem& physics() { return *engine.physics(); }
    scene::Entity& entity(const std::string& name) {
        scene::Entity* e = engine.entities().find(name);
        if (!e) throw std::runtime_error("no entity " + name);
        return *e;
    }
    glm::vec3 position(const std::string& name) {
        return entity(name).component("Transform")->value<glm::vec3>("position");
    }
    void setPosition(const std::string& name, const glm::vec3& p) {
        entity(name).component("Transform")->set("position", p);
    }
    void steps(int n) {
        for (int i = 0; i < n; ++i)
            engine.step();
    }
    /** From the next step on, `name` has `value` (through the engine's input system, which
     *  writes the session's actions each step: a script of every event so far, replayed). */
    void action(const std::string& name, float value) {
        gameplay::InputEvent event;
        event.action = name;
        event.value = value;
        push(std::move(event));
    }
    /** From the next step on, the look yaw is `yaw` degrees. */
    void look(float yaw) {
        gameplay::InputEvent event;
        event.kind = gameplay::InputEvent::Kind::Look;
        event.yaw = yaw;
        push(std::move(event));
    }

    engine::Engine engine;
    bool loaded = false;
    std::string diagnostics;

private:
    void push(gameplay::InputEvent event) {
        event.tick = engine.ticks();
        m_script.events.push_back(std::move(event));
        engine.input()->setScript(m_script);
    }
    gameplay::InputScript m_script;
};

} // namespace kage::test
