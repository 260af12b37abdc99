#pragma once

#include "runtime/gameplay/Session.h"

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace kage::scene {
class Entity;
struct WorldContext;
} // namespace kage::scene

namespace kage::physics {
class TriggerVolume;
}

namespace kage::gameplay {

/**
 * What a TriggerVolume does when an entity enters or leaves it, whoever reports the crossing
 * (TriggerSystem does, from the physics world's sorted events). For each event:
 *
 * 1. the volume's `filter`: `player` (the entity with a PlayerController), `guards` (entities
 *    with an Agent that are not the player), `any`, or `tag` (the entity's Tags component lists
 *    the volume's `tag`); events of entities that do not match are ignored entirely;
 * 2. the footstep surface: while a matching entity is inside volumes whose `footstepSurface` is
 *    not `none`, surfaceOf() is the surface of the one it entered last (innermost wins when
 *    volumes nest, since the inner one is entered after the outer);
 * 3. after the mission ended (Session::ended) nothing else happens: no log, commands or noise;
 * 4. `once`: a volume with once fires for its first matching enter only, and for the leave that
 *    ends that same stay (so onEnter/onLeave pair up); every later enter and leave is ignored —
 *    not logged, no commands. Surfaces and floorboard noise are physical and do not wait for
 *    `once`;
 * 5. the record (tick, volume, "enter"/"leave", entity) is appended to Session::triggerLog, then
 *    the command lines of `onEnter` / `onLeave` run through the command language, one per line in
 *    order (blank lines skipped). A line that fails is appended to Session::runtimeErrors and the
 *    core log (channel "gameplay") as `file:line:col: error: trigger `Porch`: onEnter line 2:
 *    unknown entity …`, located at the property in the scene (or the template that set it), and
 *    the following lines still run: play goes on;
 * 6. on an enter: a `floorboard` volume creaks — a NoiseEvent (kind "floorboard", at the
 *    entity's Transform position, loudness the volume's `noise`, source the entity) goes to
 *    Session::noises and noiseLog — and VolumeEntered is sent on the manager's bus (the mission
 *    target listens to it).
 *
 * \code
 * TriggerRules rules(session);
 * rules.enter(world, *entities.find("Porch"), *entities.find("Player")); // logs, runs onEnter
 * rules.surfaceOf(*entities.find("Player"));                             // "floorboard"
 * \endcode
 */
class TriggerRules {
public:
    explicit TriggerRules(Session& session) : m_session(session) {}

    void enter(scene::WorldContext& world, scene::Entity& volume, scene::Entity& entity);
    void leave(scene::WorldContext& world, scene::Entity& volume, scene::Entity& entity);

    /** The footstep surface under an entity ("none" outside every surface volume). */
    std::string surfaceOf(const scene::Entity& entity) const;

    /** Forgets the state of entities (volumes or visitors) whose serials are not in `alive`
     *  (sorted): destroyed ones no longer hold a surface or a `once` stay. */
    void keepOnly(const std::vector<std::uint64_t>& alive);
    void clear();

private:
    struct VolumeState {
        bool fired = false;        // once: the first matching enter happened
        bool closed = false;       // once: its stay ended (the leave fired)
        std::uint64_t firedBy = 0; // once: the entity whose entry fired
    };
    struct Stay {
        std::uint64_t volume = 0;
        std::string surface;
    };

    bool fires(const physics::TriggerVolume& trigger, std::uint64_t volume,
               const scene::Entity& entity, bool entering);
    void record(scene::WorldContext& world, const scene::Entity& volume,
                const scene::Entity& entity, bool entering);
    void runCommands(scene::WorldContext& world, const scene::Entity& volume,
                     const physics::TriggerVolume& trigger, std::string_view property,
                     const std::string& script);
    void creak(scene::WorldContext& world, const physics::TriggerVolume& trigger,
               const scene::Entity& entity);

    Session& m_session;
    std::map<std::uint64_t, VolumeState> m_volumes;        // by the volume's serial
    std::map<std::uint64_t, std::vector<Stay>> m_surfaces; // by the visitor's serial, entry order
};

/** Whether the entity is a guard: it has an Agent and is not the player. */
bool isGuard(const scene::Entity& entity);
/** Whether the entity's Tags component lists `tag` (space-separated labels). */
bool hasTag(const scene::Entity& entity, std::string_view tag);

} // namespace kage::gameplay
