#include "runtime/gameplay/PlayerSystem.h"

#include "runtime/gameplay/PhysicsSystem.h"
#include "runtime/gameplay/Session.h"
#include "runtime/scene/EntityManager.h"
#include "runtime/scene/Registry.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/trigonometric.hpp>

namespace kage::gameplay {

void registerPlayerTypes(scene::Registries& r) {
    r.component("PlayerController",
                "Makes its entity the player: the player system drives its Character from the "
                "input's actions (MoveForward/Back/Left/Right, Run, Sneak, Crouch, Jump) and look "
                "yaw. Default speeds: walk 1.5, sneak 0.8, run 4, crouch 1 m/s.")
        .instances<PlayerController>()
        .property("walkSpeed", "float", "1.5", "Walking speed, m/s.")
        .range(0, 100)
        .bind(&PlayerController::walkSpeed)
        .property("sneakSpeed", "float", "0.8", "Sneaking speed (Sneak held), m/s.")
        .range(0, 100)
        .bind(&PlayerController::sneakSpeed)
        .property("runSpeed", "float", "4", "Running speed (Run held), m/s.")
        .range(0, 100)
        .bind(&PlayerController::runSpeed)
        .property("crouchSpeed", "float", "1", "Speed while crouching (Crouch held), m/s.")
        .range(0, 100)
        .bind(&PlayerController::crouchSpeed)
        .property("canJump", "bool", "true", "Whether Jump makes the player jump.")
        .bind(&PlayerController::canJump)
        .done();
}

std::string_view gaitName(Gait gait) {
    switch (gait) {
    case Gait::Walk:
        return "walk";
    case Gait::Run:
        return "run";
    case Gait::Sneak:
        return "sneak";
    case Gait::Crouch:
        return "crouch";
    case Gait::Idle:
        break;
    }
    return "idle";
}

namespace {

/** The wish direction of this tick's actions (see PlayerSystem): horizontal, length ≤ 1. */
glm::vec3 wishDirection(const Session& session) {
    const float forward = session.action("MoveForward") - session.action("MoveBack");
    const float right = session.action("MoveRight") - session.action("MoveLeft");
    const float yaw = glm::radians(session.lookYaw);
    const glm::vec3 ahead{std::sin(yaw), 0.0f, -std::cos(yaw)};
    const glm::vec3 side{std::cos(yaw), 0.0f, std::sin(yaw)};
    glm::vec3 wish = forward * ahead + right * side;
    const float length = glm::length(wish);
    return length > 1.0f ? wish / length : wish;
}

Gait gaitOf(const Session& session, bool moving) {
    if (session.action("Crouch") > 0.5f) return Gait::Crouch;
    if (!moving) return Gait::Idle;
    if (session.action("Sneak") > 0.5f) return Gait::Sneak;
    if (session.action("Run") > 0.5f) return Gait::Run;
    return Gait::Walk;
}

float speedOf(const PlayerController& controller, Gait gait) {
    switch (gait) {
    case Gait::Walk:
        return controller.walkSpeed;
    case Gait::Run:
        return controller.runSpeed;
    case Gait::Sneak:
        return controller.sneakSpeed;
    case Gait::Crouch:
        return controller.crouchSpeed;
    case Gait::Idle:
        break;
    }
    return 0.0f;
}

} // namespace

PlayerSystem::PlayerSystem(Session& session, PhysicsSystem& physics)
    : m_session(session), m_physics(physics) {}

void PlayerSystem::load(scene::WorldContext& world, core::Diagnostics& /*diagnostics*/) {
    clear();
    if (const scene::ComponentType* t =
            world.entities.registries().componentTypes.find("Transform"))
        m_rotationIndex = t->propertyIndex("rotation");
}

void PlayerSystem::clear() {
    m_motion = {};
    m_player = nullptr;
    m_controller = nullptr;
    m_transform = nullptr;
    m_generation = ~std::uint64_t(0);
    m_jumpHeld = false;
}

bool isPlayer(const scene::Entity& entity) {
    return entity.find<PlayerController>() != nullptr;
}

scene::Entity* findPlayer(const scene::EntityManager& entities) {
    for (scene::Entity* e : entities.entities())
        if (isPlayer(*e)) return e;
    return nullptr;
}

scene::Entity* PlayerSystem::player(scene::EntityManager& entities) {
    if (m_generation == entities.generation()) return m_player;
    m_player = findPlayer(entities);
    m_controller = m_player ? m_player->find<PlayerController>() : nullptr;
    m_transform = m_player ? m_player->componentOfType("Transform") : nullptr;
    m_generation = entities.generation();
    return m_player;
}

void PlayerSystem::step(scene::WorldContext& world) {
    scene::Entity* entity = player(world.entities);
    const physics::CharacterId character =
        entity ? m_physics.characterOf(*entity) : physics::CharacterId{};
    const bool jumpPressed = m_session.action("Jump") > 0.5f;
    const bool jumpEdge = jumpPressed && !m_jumpHeld;
    m_jumpHeld = jumpPressed;
    if (!character) {
        m_motion = {};
        return;
    }
    physics::PhysicsWorld& physics = m_physics.world();
    if (m_session.ended) {
        // The end screen is up: the player no longer answers the input (it stops where it is).
        physics.moveCharacter(character, glm::vec3(0.0f), false);
        m_motion = {true, Gait::Idle, 0.0f, physics.grounded(character), false};
        return;
    }
    const PlayerController& controller = *m_controller;
    const glm::vec3 wish = wishDirection(m_session);
    const float amount = glm::length(wish);
    const Gait gait = gaitOf(m_session, amount > 1e-4f);
    const float speed = speedOf(controller, gait) * amount;
    const bool jump = jumpEdge && controller.canJump;
    physics.moveCharacter(character, amount > 1e-4f ? speed / amount * wish : glm::vec3(0.0f),
                          jump);
    m_motion = {true, gait, speed, physics.grounded(character), jump};

    // Facing: yaw about +Y, the entity's forward being −Z (yaw 90 turns −Z to +X).
    scene::Component* transform = m_transform;
    if (!transform || m_rotationIndex < 0) return;
    const glm::quat facing =
        glm::angleAxis(-glm::radians(m_session.lookYaw), glm::vec3(0.0f, 1.0f, 0.0f));
    if (std::get<glm::quat>(transform->get(m_rotationIndex)) != facing)
        transform->set(m_rotationIndex, facing);
}

} // namespace kage::gameplay
