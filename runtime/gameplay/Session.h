#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace kage::gameplay {

/** One line of the trigger event log (`kage play --report json`'s `triggers`, the studio's live
 *  log): at `tick`, `entity` entered or left the volume of entity `trigger`. */
struct TriggerRecord {
    long long tick = 0;
    std::string trigger;
    std::string event; // "enter" or "leave"
    std::string entity;
};

/** A sound the world made that guards may hear (floorboards, footsteps, fights, landing pieces):
 *  where, how loud at its source (0..1), what made it, and when. */
struct NoiseEvent {
    long long tick = 0;
    glm::vec3 position{0.0f};
    float loudness = 0.0f;
    std::string source; // the entity that made it ("Player"), or the floorboard's volume
    std::string kind;   // "footstep", "floorboard", "fight", …
};

/** What the score keeper counts in one session, and the awards earned at its end. */
struct ScoreState {
    int points = 0;
    int pickups = 0;
    int detections = 0;
    int alerts = 0;
    int kills = 0;
    std::vector<std::string> awards; // filled when the mission ends
};

/**
 * The state of one play session that the gameplay systems share and the engine reports: the
 * player's actions this tick, the event log, noises, pickups, score and how the run ended. The
 * engine owns one and hands it to the systems that need it at construction; hosts read it through
 * the engine's debug queries. Everything here is a pure function of the scene, the input and the
 * seed (nothing reads a clock), so two runs of the same input agree.
 */
struct Session {
    // ---- input (the input system writes, the player controller reads) ----
    /** Each action of the input map ("MoveForward", "Sneak", …) → its value this tick (buttons
     *  0 or 1, axes −1..1); an action not listed is 0. */
    std::map<std::string, float, std::less<>> actions;
    /** The player's look direction in degrees: yaw about +Y (0 faces −Z, 90 faces +X) and pitch
     *  (positive looks up). */
    float lookYaw = 0.0f;
    float lookPitch = 0.0f;

    float action(std::string_view name) const {
        auto it = actions.find(name);
        return it == actions.end() ? 0.0f : it->second;
    }

    // ---- what happened ----
    std::vector<TriggerRecord> triggerLog;  // every enter/leave, in order
    std::vector<NoiseEvent> noises;         // this tick's (cleared at the start of each step)
    std::vector<NoiseEvent> noiseLog;       // every noise of the session
    std::vector<std::string> pickups;       // names of the collected pickups, in order
    std::vector<std::string> notifications; // HUD notifications raised, in order
    std::vector<std::string>
        runtimeErrors; // commands that failed while playing (logged, not fatal)
    ScoreState score;

    /** Null while playing; the end reason once the mission ended ("caught", "target reached"). */
    std::optional<std::string> ended;
    long long endedTick = -1;
    /** The end screen's title once ended: "You were caught", "Mission complete". */
    std::string endTitle;

    // ---- kept by the rules (gameplay::RulesSystem) ----
    /** Steps run so far (the statistics' `ticks`). */
    long long ticks = 0;
    /** What weapon amplifiers added to the player's damage (the weapon work reads it). */
    float damageBonus = 0.0f;
};

} // namespace kage::gameplay
