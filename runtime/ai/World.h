#pragma once

#include <glm/vec3.hpp>

#include <functional>
#include <string>
#include <string_view>

namespace kage::ai {

class Library;

/**
 * The designer-tunable properties of one agent (the thesis's personalisation: agents sharing a
 * table still differ). The Agent component exposes each field as the property of the same name,
 * bound to it (ai/Module.cpp, where each one's range and description are written): the defaults
 * here are the properties' defaults. Distances are metres, times seconds, angles degrees.
 */
struct AgentProperties {
    float sightRadius = 15.0f;
    float loseSightRadius = 20.0f;
    float peripheralHalfAngle = 60.0f;
    float lightThreshold = 0.25f;
    float hearingThreshold = 0.2f;
    float nearDistance = 2.0f;
    float farDistance = 12.0f;
    float astrayThreshold = 25.0f;
    float timedAlertDuration = 6.0f;
    float health = 100.0f;
    float lowHealthLevel = 25.0f;
    float faintDuration = 8.0f;
    float fellowRadius = 10.0f;
};

/**
 * The agent's own body: what its senses read about itself and what its states make it do.
 * The gameplay layer implements it over the character and animation controllers and the
 * soldier component; the tester needs none.
 */
class AgentBody {
public:
    virtual ~AgentBody() = default;
    virtual glm::vec3 position() const = 0;
    virtual glm::vec3 forward() const = 0;
    /** Where the agent started, for SenseAgentAstray. */
    virtual glm::vec3 homePosition() const = 0;
    virtual float health() const = 0;
    /** The attack started by StateAttack has finished playing. */
    virtual bool attackDone() const { return true; }
    /** Something hurt the agent since the last tick (SenseAgentThreatened). */
    virtual bool threatened() const { return false; }

    virtual void stopAnimations() {}            // walk, run, strafe, attack… all off
    virtual void setFightStance(bool /*on*/) {} // the soldier's fight stance
    virtual void moveTowards(const glm::vec3& /*target*/, bool /*run*/) {}
    virtual void moveAwayFrom(const glm::vec3& /*threat*/) {}
    virtual void turnTowards(const glm::vec3& /*target*/) {}
    virtual void stop() {}
    virtual void followPatrolRoute() {}
    virtual void startAttack() {}
    virtual void setBlocking(bool /*on*/) {}
    virtual void playAnimation(std::string_view /*name*/) {}
    /** Dead or cut: the agent's other components stop (the thesis's StateDead). */
    virtual void disable() {}
};

/** The player as agents perceive it. */
class PlayerView {
public:
    virtual ~PlayerView() = default;
    virtual glm::vec3 position() const = 0;
    virtual glm::vec3 forward() const = 0;
    virtual bool dead() const = 0;
    /** Not moving and not attacking (SensePlayerIdle). */
    virtual bool idle() const = 0;
    /** In the primary (cutting) attack animation. */
    virtual bool primaryAttacking() const = 0;
    /** In the secondary (stunning) attack, aimed at `agent`'s position. */
    virtual bool secondaryAttacking() const = 0;
    /** Pouncing (the sneak kill) on the agent at this position. */
    virtual bool pouncing(const glm::vec3& agentPosition) const = 0;
    /** Reach of the player's weapon, metres. */
    virtual float attackRange() const { return 2.0f; }
};

/** Light, sight lines and sound: what the perception work fills in over physics and audio. */
class Perception {
public:
    virtual ~Perception() = default;
    /** Light level 0..1 at a point. */
    virtual float lightLevel(const glm::vec3& point) const = 0;
    /** Nothing opaque between the two points. */
    virtual bool lineOfSight(const glm::vec3& from, const glm::vec3& to) const = 0;
    /** Loudness 0..1, at `listener`, of the loudest noise the player made this tick. */
    virtual float playerNoiseAt(const glm::vec3& listener) const = 0;
};

/** Path queries (Detour in the navigation layer). */
class Navigation {
public:
    virtual ~Navigation() = default;
    /** An obstacle within `distance` along `direction` from `from`. */
    virtual bool obstacleAhead(const glm::vec3& from, const glm::vec3& direction,
                               float distance) const = 0;
};

/** What an agent knows about another agent (from the AIManager). */
struct FellowInfo {
    const void* identity = nullptr; // tells the asking agent apart
    glm::vec3 position{0.0f};
    std::string_view state; // its current state's name
    bool isPlayer = false;
};

/** The agents an agent can ask about: the AIManager's registered agents. */
class FellowAgents {
public:
    virtual ~FellowAgents() = default;
    virtual void forEachAgent(const std::function<void(const FellowInfo&)>& visit) const = 0;
};

/** A vocal line a soldier speaks, with its subtitle. */
struct VocalLine {
    std::string sound;    // a sound event, "Base/sounds/guard_alert_2"
    std::string subtitle; // the text shown while it plays
};

/** The game around the agent: voices and subtitles, the ambient music, the score (listing 8). */
class GameServices {
public:
    virtual ~GameServices() = default;
    /** Picks a line of a category ("alert", "hunt", "flee") for the agent to speak. */
    virtual VocalLine chooseVocal(std::string_view /*category*/) { return {}; }
    virtual void speak(const VocalLine& /*line*/) {}
    virtual void showSubtitle(std::string_view /*text*/) {}
    /** Asks the music manager for a layer ("tension", "calm"), or to drop it. */
    virtual void requestMusicLayer(std::string_view /*layer*/, bool /*on*/) {}
    virtual void countAlertedAgent() {}
    virtual void countKnockedOutAgent() {}
    virtual void countKilledAgent() {}
};

/**
 * Everything a sense or state sees of one agent during one think tick. Any interface may be
 * null (a world without a player, the tester); senses then answer false and states skip that
 * effect. `sense()` gives composite senses the per-tick value of another sense.
 */
struct AgentContext {
    const AgentProperties* properties = nullptr;
    AgentBody* body = nullptr;
    const PlayerView* player = nullptr;
    const Perception* perception = nullptr;
    const Navigation* navigation = nullptr;
    const FellowAgents* fellows = nullptr;
    GameServices* services = nullptr;
    const void* identity = nullptr;  // this agent, as FellowInfo::identity
    double timeInState = 0.0;        // seconds since the current state was entered
    bool seenPlayerLastTick = false; // for the lose-sight radius
    /** The value of another sense this tick (sampled once); false when it is unknown. */
    std::function<bool(std::string_view senseName)> sense;
};

} // namespace kage::ai
