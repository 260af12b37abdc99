#include "runtime/gameplay/TriggerSystem.h"

#include "runtime/gameplay/PhysicsSystem.h"
#include "runtime/gameplay/PlayerSystem.h"
#include "runtime/scene/EntityManager.h"

#include <algorithm>
#include <vector>

namespace kage::gameplay {

void TriggerSystem::step(scene::WorldContext& world) {
    if (m_generation != world.entities.generation()) {
        // Volumes or visitors that went away hold no surface or `once` stay any more.
        std::vector<std::uint64_t> alive;
        m_player = nullptr;
        for (const scene::Entity* entity : world.entities.entities()) {
            alive.push_back(entity->serial());
            if (!m_player && isPlayer(*entity)) m_player = entity;
        }
        std::sort(alive.begin(), alive.end());
        m_rules.keepOnly(alive);
        m_generation = world.entities.generation();
    }
    for (const physics::TriggerEvent& event : m_physics.world().triggerEvents()) {
        scene::Entity* volume = m_physics.entityOfTrigger(event.trigger);
        scene::Entity* entity = m_physics.entityOf(event.body);
        if (!volume || !entity || volume->isPendingDestroy()) continue;
        if (event.kind == physics::TriggerEventKind::Enter)
            m_rules.enter(world, *volume, *entity);
        else
            m_rules.leave(world, *volume, *entity);
    }
    if (m_player) m_footsteps.step(world.tick, *m_player, m_rules.surfaceOf(*m_player));
}

void TriggerSystem::clear() {
    m_rules.clear();
    m_footsteps.clear();
    m_player = nullptr;
    m_generation = ~std::uint64_t(0);
}

} // namespace kage::gameplay
