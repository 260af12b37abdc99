#pragma once

#include <string>

namespace kage::scene {
class Entity;
}

namespace kage::gameplay {

/**
 * The gameplay events, sent on the entity manager's global bus (scene::EventBus): the score
 * keeper and the mission's end listen to them, the AI and the HUD emit or show them.
 * \code
 * auto s = entities.events().subscribe<Died>([](const Died& d) { ... });
 * entities.events().emit(AgentAlerted{"Guard1"}); // what the AI work sends
 * \endcode
 */

/** A character's Health reached 0 (sent once per character; it stays dead). `entity` is valid
 *  while the handler runs. */
struct Died {
    scene::Entity* entity = nullptr;
    std::string name;
    bool player = false; // the entity with the PlayerController
};

/** A guard became alerted (the thesis's alert: it searches or hunts). The AI emits it; the
 *  score keeper counts it and takes Score.alertPenalty off the points. */
struct AgentAlerted {
    std::string agent; // the guard's entity name
};

/** A guard saw or heard the player (its first detection matters for the awards). The AI emits
 *  it; the score keeper counts it. */
struct PlayerDetected {
    std::string agent; // the guard's entity name
};

/** A matching entity entered a trigger volume (sent by the trigger system for every enter that
 *  passes the volume's filter, `once` or not, while the mission runs). */
struct VolumeEntered {
    scene::Entity* volume = nullptr;
    scene::Entity* entity = nullptr;
};

/** The player collected a pickup (sent before the pickup's entity is destroyed). */
struct PickupCollected {
    std::string pickup; // the pickup's entity name
    std::string kind;   // "health", "amplifier", "artefact", "scroll"
    int amount = 0;
    int points = 0;
};

/** The mission ended (once per session): `reason` is "target reached" or "caught". */
struct MissionEnded {
    std::string reason;
    long long tick = 0;
};

} // namespace kage::gameplay
