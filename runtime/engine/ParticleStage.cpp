#include "runtime/engine/ParticleStage.h"

#include "runtime/scene/EntityManager.h"

namespace kage::engine {

void ParticleStage::load(scene::WorldContext& /*world*/, core::Diagnostics& /*diagnostics*/) {
    clear();
}

void ParticleStage::step(scene::WorldContext& world) {
    render::syncParticles(world.entities, m_particles);
    m_particles.update(float(world.fixedStep));
}

void ParticleStage::clear() {
    m_particles = render::ParticleWorld();
}

} // namespace kage::engine
