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

    const AgentProperties d;
    auto number = [](float value) { return core::formatFloat(value); };
    registries
        .component(
            "Agent",
            "Runs a behaviour table (SSMap): senses are checked every think tick and their "
            "reactions change the agent's state (docs/behaviour.md). In play the senses that "
            "need the world (sight, hearing, light) are false: guards do not perceive yet.")
        .module("ai")
        .property("table", "asset", "",
                  "The behaviour table, an .ssmap file: Base/behaviours/Guard.ssmap.")
        .property("defaultState", "string", "",
                  "The state the agent starts in and StateDefault returns to; empty: the table's "
                  "first default.")
        .property("globalState", "string", "StateGlobal",
                  "The state executed alongside the current one each tick.")
        .property("thinkInterval", "float", "0.1", "Seconds between think ticks (0.01..10).")
        .range(0.01, 10)
        .property("aiManager", "string", "AIManager",
                  "Name of the entity whose AIManager the agent registers with.")
        .property("sightRadius", "float", number(d.sightRadius),
                  "Metres within which the player can be seen (0..200).")
        .range(0, 200)
        .property("loseSightRadius", "float", number(d.loseSightRadius),
                  "Metres within which a player already seen stays seen (0..300).")
        .range(0, 300)
        .property("peripheralHalfAngle", "float", number(d.peripheralHalfAngle),
                  "Half the field of view, degrees from where the agent faces (0..180).")
        .range(0, 180)
        .property("lightThreshold", "float", number(d.lightThreshold),
                  "The player is seen only where the light level is at least this (0..1).")
        .range(0, 1)
        .property("hearingThreshold", "float", number(d.hearingThreshold),
                  "Noises at least this loud where the agent stands are heard (0..1).")
        .range(0, 1)
        .property("nearDistance", "float", number(d.nearDistance),
                  "SensePlayerNear: metres (0..50).")
        .range(0, 50)
        .property("farDistance", "float", number(d.farDistance), "SensePlayerFar: metres (0..500).")
        .range(0, 500)
        .property(
            "astrayThreshold", "float", number(d.astrayThreshold),
            "SenseAgentAstray: metres from where the agent started; higher outdoors (0..1000).")
        .range(0, 1000)
        .property("timedAlertDuration", "float", number(d.timedAlertDuration),
                  "SenseTimedAlertTooLong: seconds of suspicion before giving up (0..600).")
        .range(0, 600)
        .property("health", "float", number(d.health), "Hit points at start (0..10000).")
        .range(0, 10000)
        .property("lowHealthLevel", "float", number(d.lowHealthLevel),
                  "SenseAgentLowHealth: health at or below this (0..10000).")
        .range(0, 10000)
        .property("faintDuration", "float", number(d.faintDuration),
                  "SenseFaintTooLong: seconds knocked out (0..600).")
        .range(0, 600)
        .property("fellowRadius", "float", number(d.fellowRadius),
                  "SenseFellowAgents: metres within which an alarmed fellow is noticed (0..200).")
        .range(0, 200)
        .template instances<Agent>()
        .done();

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
