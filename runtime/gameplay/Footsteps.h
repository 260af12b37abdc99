#pragma once

#include "runtime/gameplay/Session.h"

#include <cstdint>
#include <string_view>

#include <glm/vec3.hpp>

namespace kage::scene {
class Entity;
}

namespace kage::gameplay {

/**
 * The player's footsteps: every kStride metres the player's feet move horizontally (the
 * Transform's position, step to step; teleports of more than kTeleport metres in one step are
 * not walked), a NoiseEvent of kind "footstep" at the feet, from the player, goes to
 * Session::noises and noiseLog. Its loudness is the gait's times the surface's, at most 1:
 *
 * | gait   | loudness | | surface                 | factor |
 * |--------|----------| |-------------------------|--------|
 * | sneak  | 0.1      | | tatami                  | 0.5    |
 * | crouch | 0.15     | | grass                   | 0.6    |
 * | walk   | 0.3      | | none, stone             | 1      |
 * | run    | 0.6      | | wood                    | 1.2    |
 * |        |          | | water                   | 1.3    |
 * |        |          | | gravel                  | 1.4    |
 * |        |          | | floorboard              | 1.5    |
 *
 * The gait is the player controller's rule on the session's actions: Crouch before Sneak before
 * Run, else walking. The trigger system runs it after its events, so the surface is the one the
 * player stands on after this step. Nothing is heard after the mission ended.
 * \code
 * Footsteps footsteps(session);
 * footsteps.step(tick, player, triggers.surfaceOf(player)); // each step, after the triggers
 * \endcode
 */
class Footsteps {
public:
    static constexpr float kStride = 0.75f;  // metres between two footsteps
    static constexpr float kTeleport = 2.0f; // metres in one step that are a teleport, not a walk

    explicit Footsteps(Session& session) : m_session(session) {}

    void step(long long tick, const scene::Entity& player, std::string_view surface);
    void clear();

    /** Loudness at the source of a footstep of this gait ("walk") on this surface ("wood"). */
    static float loudness(std::string_view gait, std::string_view surface);
    /** The gait the player controller chooses from the session's actions. */
    static std::string_view gaitOf(const Session& session);

private:
    Session& m_session;
    std::uint64_t m_player = 0; // serial of the player followed
    glm::vec3 m_last{0.0f};
    float m_walked = 0.0f; // since the last footstep
};

} // namespace kage::gameplay
