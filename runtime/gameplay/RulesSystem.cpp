#include "runtime/gameplay/RulesSystem.h"

#include "runtime/ai/Agent.h"
#include "runtime/core/Log.h"
#include "runtime/gameplay/Components.h"
#include "runtime/gameplay/Events.h"
#include "runtime/gameplay/PlayerSystem.h"
#include "runtime/gameplay/Statistics.h"
#include "runtime/gameplay/TriggerRules.h"
#include "runtime/physics/Components.h"
#include "runtime/scene/CoreTypes.h"
#include "runtime/scene/EntityManager.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace kage::gameplay {

namespace {

/** The player's capsule: its Character's, or the default character's without one. */
physics::CharacterDesc capsuleOf(const scene::Entity& entity) {
    const auto* character = entity.find<physics::Character>();
    return character ? character->desc : physics::CharacterDesc{};
}

/** Distance from a point to the player's upright capsule standing with its feet at `feet`. */
float distanceToCapsule(const glm::vec3& point, const glm::vec3& feet, float radius, float height) {
    float low = feet.y + radius;
    float high = std::max(low, feet.y + height - radius);
    glm::vec3 axis(feet.x, std::clamp(point.y, low, high), feet.z);
    return std::max(0.0f, glm::length(point - axis) - radius);
}

std::string notification(const Pickup& pickup) {
    switch (pickup.kind) {
    case PickupKind::Health:
        return "Health pack +" + std::to_string(pickup.amount);
    case PickupKind::Amplifier:
        return "Weapon amplifier +" + std::to_string(pickup.amount);
    case PickupKind::Artefact:
        return "Artefact +" + std::to_string(pickup.score);
    case PickupKind::Scroll:
        return "Scroll +" + std::to_string(pickup.score);
    }
    return {};
}

} // namespace

void RulesSystem::load(scene::WorldContext& world, core::Diagnostics& /*diagnostics*/) {
    clear();
    scene::EntityManager& entities = world.entities;
    refresh(entities);
    m_tick = world.tick;
    for (const scene::Entity* entity : entities.entities())
        if (isGuard(*entity)) m_guards.insert(entity->name());
    m_pickupsAtStart = int(m_pickups.size());
    scene::EventBus& bus = entities.events();
    m_subscriptions.push_back(bus.subscribe<Died>([this](const Died& d) { onDied(d); }));
    m_subscriptions.push_back(bus.subscribe<AgentAlerted>([this](const AgentAlerted&) {
        if (m_session.ended) return;
        ++m_session.score.alerts;
        updatePoints();
    }));
    m_subscriptions.push_back(bus.subscribe<PlayerDetected>([this](const PlayerDetected& d) {
        if (m_session.ended) return;
        ++m_session.score.detections;
        m_detectedBy.insert(d.agent);
        updatePoints();
    }));
    m_subscriptions.push_back(bus.subscribe<VolumeEntered>([this](const VolumeEntered& e) {
        if (m_score && !m_score->target.empty() && e.volume->name() == m_score->target &&
            isPlayer(*e.entity))
            endMission("target reached");
    }));
    // A character placed with no health is dead from the start.
    if (m_player)
        if (const Health* health = m_player->find<Health>(); health && health->dead())
            onDied({m_player, m_player->name(), true});
}

void RulesSystem::clear() {
    m_subscriptions.clear();
    m_generation = ~std::uint64_t(0);
    m_player = nullptr;
    m_score = nullptr;
    m_pickups.clear();
    m_guards.clear();
    m_pickupsAtStart = 0;
    m_detectedBy.clear();
    m_killedUnseen.clear();
    m_killedAfterSeen.clear();
    m_pickupPoints = 0;
    m_targetReached = false;
    m_tick = 0;
}

void RulesSystem::refresh(scene::EntityManager& entities) {
    if (m_generation == entities.generation()) return;
    m_player = nullptr;
    m_score = nullptr;
    m_pickups.clear();
    for (scene::Entity* entity : entities.entities()) {
        if (!m_player && isPlayer(*entity)) m_player = entity;
        if (!m_score) m_score = entity->find<Score>();
        if (auto* pickup = entity->find<Pickup>(); pickup && entity->componentOfType("Transform"))
            m_pickups.push_back(pickup);
    }
    m_generation = entities.generation();
}

void RulesSystem::step(scene::WorldContext& world) {
    m_tick = world.tick;
    m_session.ticks = world.tick + 1;
    if (m_session.ended) return;
    refresh(world.entities);
    if (!m_player) return;
    const Health* health = m_player->find<Health>();
    if (!health || !health->dead())
        for (Pickup* pickup : m_pickups)
            if (!m_session.ended) collect(world.entities, *m_player, *pickup);
    if (!m_session.ended) checkTarget(*m_player);
}

void RulesSystem::collect(scene::EntityManager& entities, scene::Entity& player, Pickup& pickup) {
    scene::Entity& item = pickup.entity();
    if (item.isPendingDestroy()) return;
    physics::CharacterDesc capsule = capsuleOf(player);
    if (distanceToCapsule(scene::positionOf(item), scene::positionOf(player), capsule.radius,
                          capsule.height) > pickup.radius)
        return;
    if (pickup.kind == PickupKind::Health)
        if (Health* health = player.find<Health>())
            health->set("health",
                        double(std::min(health->maxHealth, health->health + float(pickup.amount))));
    if (pickup.kind == PickupKind::Amplifier) m_session.damageBonus += float(pickup.amount);
    m_session.pickups.push_back(item.name());
    m_session.notifications.push_back(notification(pickup));
    ++m_session.score.pickups;
    m_pickupPoints += pickup.score;
    updatePoints();
    entities.events().emit(
        PickupCollected{item.name(), pickupKindName(pickup.kind), pickup.amount, pickup.score});
    entities.destroy(item.name());
}

void RulesSystem::checkTarget(scene::Entity& player) {
    if (!m_score || m_score->target.empty()) return;
    const scene::Entity* target = player.manager().find(m_score->target);
    if (!target || target->find<physics::TriggerVolume>() || !target->componentOfType("Transform"))
        return; // a volume's target is reached when the player enters it (VolumeEntered)
    if (glm::length(scene::positionOf(*target) - scene::positionOf(player)) <=
        m_score->targetRadius)
        endMission("target reached");
}

void RulesSystem::onDied(const Died& died) {
    if (m_session.ended) return;
    if (died.player) {
        endMission("caught");
        return;
    }
    if (!died.entity || !isGuard(*died.entity)) return;
    ++m_session.score.kills;
    if (m_detectedBy.count(died.name))
        m_killedAfterSeen.insert(died.name);
    else
        m_killedUnseen.insert(died.name);
    updatePoints();
    // The dead guard stops: its states' body is switched off (the AI stage still calls the
    // agent; a body that is disabled does nothing).
    if (auto* agent = died.entity->find<ai::Agent>(); agent && agent->brain())
        if (ai::AgentBody* body = agent->brain()->context().body) body->disable();
}

void RulesSystem::updatePoints() {
    const ScoreState& s = m_session.score;
    int killPoints = m_score ? m_score->killPoints : 0;
    int alertPenalty = m_score ? m_score->alertPenalty : 0;
    int detectionPenalty = m_score ? m_score->detectionPenalty : 0;
    int targetPoints = m_targetReached && m_score ? m_score->targetPoints : 0;
    m_session.score.points = m_pickupPoints + killPoints * s.kills - alertPenalty * s.alerts -
                             detectionPenalty * s.detections + targetPoints;
}

std::vector<std::string> RulesSystem::awards() const {
    const ScoreState& s = m_session.score;
    std::vector<std::string> awards;
    if (m_targetReached && s.detections == 0 && s.alerts == 0) awards.push_back("Ghost");
    bool allKilled = !m_guards.empty() &&
                     std::all_of(m_guards.begin(), m_guards.end(), [&](const std::string& guard) {
                         return m_killedUnseen.count(guard) || m_killedAfterSeen.count(guard);
                     });
    if (allKilled && m_killedAfterSeen.empty()) awards.push_back("Assassin");
    if (allKilled && m_killedUnseen.empty()) awards.push_back("Warrior");
    if (m_pickupsAtStart > 0 && s.pickups >= m_pickupsAtStart) awards.push_back("Collector");
    return awards;
}

void RulesSystem::endMission(const std::string& reason) {
    if (m_session.ended) return;
    m_targetReached = reason == "target reached";
    m_session.ended = reason;
    m_session.endedTick = m_tick;
    m_session.endTitle = m_targetReached ? "Mission complete" : "You were caught";
    updatePoints();
    m_session.score.awards = awards();
    core::log(core::LogLevel::Info, "gameplay",
              "mission ended at tick " + std::to_string(m_tick) + ": " + reason);
    if (m_player) m_player->manager().events().emit(MissionEnded{reason, m_tick});
    if (m_statisticsFile.empty()) return;
    std::string error;
    if (!writeStatistics(m_session, m_statisticsFile, &error)) {
        std::string message = m_statisticsFile + ": error: cannot write the statistics: " + error;
        m_session.runtimeErrors.push_back(message);
        core::log(core::LogLevel::Error, "gameplay", message);
    }
}

} // namespace kage::gameplay
