#pragma once

#include "runtime/gameplay/Footsteps.h"
#include "runtime/gameplay/Session.h"
#include "runtime/gameplay/TriggerRules.h"
#include "runtime/scene/System.h"

#include <cstdint>
#include <string>

namespace kage::gameplay {

class PhysicsSystem;

/**
 * The triggers stage of the engine's step, after physics: hands each enter and leave event of
 * the step (physics::PhysicsWorld::triggerEvents(), sorted by sub-step, then trigger and body
 * id) whose trigger is a TriggerVolume's volume and whose body is an entity's to TriggerRules,
 * which applies the filter and `once`, logs, runs the commands and makes floorboards creak. An
 * entity already inside a volume at the start enters on the first tick (the physics world
 * reports it so). After the mission ended nothing is logged or run any more. Then the player's
 * footsteps (Footsteps) are heard, on the surface the player now stands on.
 * \code
 * auto& physics = systems.emplace_back(std::make_unique<PhysicsSystem>());
 * systems.push_back(std::make_unique<TriggerSystem>(session, *physics));
 * triggers.surfaceOf(player); // "floorboard" while the player stands on the porch
 * \endcode
 */
class TriggerSystem : public scene::System {
public:
    TriggerSystem(Session& session, const PhysicsSystem& physics)
        : m_physics(physics), m_rules(session), m_footsteps(session) {}

    std::string_view name() const override { return "triggers"; }
    void step(scene::WorldContext& world) override;
    void clear() override;

    /** The footstep surface under an entity ("none" outside every surface volume): the one of
     *  the volume it entered last among those it is inside (TriggerRules). */
    std::string surfaceOf(const scene::Entity& entity) const { return m_rules.surfaceOf(entity); }

private:
    const PhysicsSystem& m_physics;
    TriggerRules m_rules;
    Footsteps m_footsteps;
    const scene::Entity* m_player = nullptr; // found when the entities change
    std::uint64_t m_generation = ~std::uint64_t(0);
};

} // namespace kage::gameplay
