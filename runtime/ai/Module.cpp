#include "runtime/ai/Module.h"

#include "runtime/ai/Agent.h"
#include "runtime/ai/Library.h"
#include "runtime/ai/PatrolRoute.h"
#include "runtime/core/Text.h"
#include "runtime/scene/Registry.h"

namespace kage::ai {

void registerModule(scene::Registries& registries) {
    Library& library = registries.extension<Library>();
    if (library.senses().empty()) registerBuiltinLibrary(library);

    // Defaults come from the members' initialisers (Agent.h, AgentProperties in World.h): each
    // property is declared here once, bound to the member it fills.
    const Agent defaults;
    const AgentProperties& d = defaults.m_tunables;
    auto number = [](float value) { return core::formatFloat(value); };
    auto tunable = [&](scene::ComponentTypeBuilder& agent, const char* name,
                       float AgentProperties::*field, double max,
                       const char* doc) -> scene::ComponentTypeBuilder& {
        return agent.property(name, "float", number(d.*field), doc)
            .range(0, max)
            .bind(&Agent::m_tunables, field);
    };
    scene::ComponentTypeBuilder agent = registries.component(
        "Agent", "Runs a behaviour table (SSMap): senses are checked every think tick and their "
                 "reactions change the agent's state (docs/behaviour.md). In play the senses that "
                 "need the world (sight, hearing, light) are false: guards do not perceive yet.");
    agent.module("ai")
        .template instances<Agent>()
        .property("table", "asset", defaults.m_table,
                  "The behaviour table, an .ssmap file: Base/behaviours/Guard.ssmap.")
        .bind(&Agent::m_table)
        .property("defaultState", "string", defaults.m_defaultState,
                  "The state the agent starts in and StateDefault returns to; empty: the table's "
                  "first default.")
        .bind(&Agent::m_defaultState)
        .property("globalState", "string", defaults.m_globalState,
                  "The state executed alongside the current one each tick.")
        .bind(&Agent::m_globalState)
        .property("thinkInterval", "float", number(defaults.m_thinkInterval),
                  "Seconds between think ticks (0.01..10).")
        .range(0.01, 10)
        .bind(&Agent::m_thinkInterval)
        .property("aiManager", "string", defaults.m_aiManager,
                  "Name of the entity whose AIManager the agent registers with.")
        .bind(&Agent::m_aiManager);
    tunable(agent, "sightRadius", &AgentProperties::sightRadius, 200,
            "Metres within which the player can be seen (0..200).");
    tunable(agent, "loseSightRadius", &AgentProperties::loseSightRadius, 300,
            "Metres within which a player already seen stays seen (0..300).");
    tunable(agent, "peripheralHalfAngle", &AgentProperties::peripheralHalfAngle, 180,
            "Half the field of view, degrees from where the agent faces (0..180).");
    tunable(agent, "lightThreshold", &AgentProperties::lightThreshold, 1,
            "The player is seen only where the light level is at least this (0..1).");
    tunable(agent, "hearingThreshold", &AgentProperties::hearingThreshold, 1,
            "Noises at least this loud where the agent stands are heard (0..1).");
    tunable(agent, "nearDistance", &AgentProperties::nearDistance, 50,
            "SensePlayerNear: metres (0..50).");
    tunable(agent, "farDistance", &AgentProperties::farDistance, 500,
            "SensePlayerFar: metres (0..500).");
    tunable(agent, "astrayThreshold", &AgentProperties::astrayThreshold, 1000,
            "SenseAgentAstray: metres from where the agent started; higher outdoors (0..1000).");
    tunable(agent, "timedAlertDuration", &AgentProperties::timedAlertDuration, 600,
            "SenseTimedAlertTooLong: seconds of suspicion before giving up (0..600).");
    tunable(agent, "health", &AgentProperties::health, 10000, "Hit points at start (0..10000).");
    tunable(agent, "lowHealthLevel", &AgentProperties::lowHealthLevel, 10000,
            "SenseAgentLowHealth: health at or below this (0..10000).");
    tunable(agent, "faintDuration", &AgentProperties::faintDuration, 600,
            "SenseFaintTooLong: seconds knocked out (0..600).");
    tunable(agent, "fellowRadius", &AgentProperties::fellowRadius, 200,
            "SenseFellowAgents: metres within which an alarmed fellow is noticed (0..200).");
    agent.done();

    registries
        .component("AIManager", "Knows the agents of the world: agents register with it at "
                                "creation and senses ask it about "
                                "fellow agents (SenseFellowAgents). One per scene.")
        .module("ai")
        .template instances<AIManager>()
        .done();

    registries
        .component(
            "PatrolRoute",
            "The waypoints StatePatrol walks, stored as <waypoint position=\"x y z\" wait=\"2\" "
            "facing=\"x y z\"/> children. Walking them along navmesh paths is the navigation and "
            "gameplay "
            "work's; the studio's viewport draws and edits them.")
        .module("ai")
        .property("routeType", "enum", "circular",
                  "static: stand at the first waypoint; circular: last goes on to first; "
                  "oscillating: back and forth.")
        .values({"static", "circular", "oscillating"})
        .template instances<PatrolRoute>()
        .serialization(&PatrolRoute::load, &PatrolRoute::save)
        .done();
}

} // namespace kage::ai
