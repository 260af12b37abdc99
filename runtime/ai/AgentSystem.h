#pragma once

#include "runtime/scene/System.h"

#include <cstdint>
#include <vector>

namespace kage::ai {

class Agent;

/**
 * The AI stage of the engine's step: gives every Agent its compiled behaviour table at load
 * (each .ssmap compiled once and shared; a table that does not compile refuses the load, as
 * `kage validate` refuses it) and runs the agents' think ticks each step, in entity order.
 */
class AgentSystem : public scene::System {
public:
    std::string_view name() const override { return "ai"; }
    void load(scene::WorldContext& world, core::Diagnostics& diagnostics) override;
    void step(scene::WorldContext& world) override;
    void clear() override;

    /** The live entities' Agent components in entity order, rebuilt only when the set of
     *  entities changed (not a scan of every component each step). */
    const std::vector<Agent*>& agents(scene::EntityManager& entities);

private:
    std::vector<Agent*> m_agents;
    std::uint64_t m_generation = ~std::uint64_t(0);
};

} // namespace kage::ai
