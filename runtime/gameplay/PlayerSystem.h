#pragma once

#include "runtime/scene/Entity.h"
#include "runtime/scene/System.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <string_view>

namespace kage::scene {
class Registries;
}

namespace kage::gameplay {

class PhysicsSystem;
struct Session;

/**
 * PlayerController: makes its entity the player (thesis 1.3.4, 6.1). "The player is the entity
 * with the PlayerController": the engine's player state, the follow camera and the player's
 * collision group all look for it. It needs a Character (the capsule the player system drives)
 * and a Transform.
 *
 * Default speeds, m/s: walk 1.5, sneak 0.8, run 4, crouch 1. The gait is chosen from the held
 * buttons: Crouch before Sneak before Run before walking.
 */
class PlayerController : public scene::Component {
public:
    float walkSpeed = 1.5f;
    float sneakSpeed = 0.8f;
    float runSpeed = 4.0f;
    float crouchSpeed = 1.0f;
    bool canJump = true;
};

/** Whether the entity is the player: it has a PlayerController. */
bool isPlayer(const scene::Entity& entity);
/** The player: the first entity (in entity order) with a PlayerController; null without one. */
scene::Entity* findPlayer(const scene::EntityManager& entities);

/** Registers PlayerController (called by the Gameplay module's registration). */
void registerPlayerTypes(scene::Registries& registries);

/** How the player moves this tick: what the HUD shows and guards' perception will weigh. */
enum class Gait : std::uint8_t { Idle, Walk, Run, Sneak, Crouch };

/** "idle", "walk", "run", "sneak", "crouch". */
std::string_view gaitName(Gait gait);

/** The player's motion as the player system last commanded it. */
struct PlayerMotion {
    bool present = false; // a player with a character exists
    Gait gait = Gait::Idle;
    float speed = 0.0f;    // commanded horizontal speed, m/s
    bool grounded = false; // standing on walkable ground at the end of the last physics step
    bool jumped = false;   // a jump was asked for this tick
};

/**
 * The player controller, at the gameplay stage of the step (before physics): reads the session's
 * actions and look yaw and drives the player's character through the PhysicsSystem.
 *
 * Each step:
 * 1. the wish direction: (MoveForward − MoveBack) along the look yaw's forward
 *    (sin yaw, 0, −cos yaw) plus (MoveRight − MoveLeft) along its right (cos yaw, 0, sin yaw),
 *    clamped to length 1 (a half-pressed stick walks at half speed);
 * 2. the gait from the buttons (Crouch, Sneak, Run; none: walk; no wish: idle) and its speed
 *    from the PlayerController;
 * 3. PhysicsWorld::moveCharacter with that velocity, and a jump when Jump went from 0 to
 *    non-zero this tick (held, it does not jump again) and the controller can jump;
 * 4. the Transform's rotation turns to face the yaw (about +Y; the entity's −Z forward).
 *
 * Once the mission has ended (Session::ended: the end screen is up) the player stops and no
 * longer answers the input; the rest of the world keeps running.
 *
 * The input system (the stage before) writes the session; a headless run scripts it:
 * \code
 * <input>                                      <!-- kage play … --input run-east.kinput -->
 *     <look t="0" yaw="90"/>                   <!-- face +X -->
 *     <action t="0" name="MoveForward" value="1"/>
 *     <action t="0" name="Run" value="1"/>     <!-- the player runs at 4 m/s towards +X -->
 * </input>
 * \endcode
 */
class PlayerSystem : public scene::System {
public:
    PlayerSystem(Session& session, PhysicsSystem& physics);

    std::string_view name() const override { return "player"; }
    void load(scene::WorldContext& world, core::Diagnostics& diagnostics) override;
    void step(scene::WorldContext& world) override;
    void clear() override;

    /** The player entity (the first with a PlayerController), or null. */
    scene::Entity* player(scene::EntityManager& entities);
    const PlayerMotion& motion() const { return m_motion; }

private:
    Session& m_session;
    PhysicsSystem& m_physics;
    PlayerMotion m_motion;
    scene::Entity* m_player = nullptr;
    PlayerController* m_controller = nullptr;
    scene::Component* m_transform = nullptr;
    std::uint64_t m_generation = ~std::uint64_t(0);
    int m_rotationIndex = -1; // Transform's `rotation`
    bool m_jumpHeld = false;
};

} // namespace kage::gameplay
