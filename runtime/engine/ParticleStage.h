#pragma once

#include "runtime/render/Particles.h"
#include "runtime/scene/System.h"

namespace kage::engine {

/**
 * The particles stage, last in the engine's step: keeps a render::ParticleWorld in step with the
 * scene's ParticleSystem components (render::syncParticles) and advances it by the fixed step.
 * The simulation needs no OpenGL context, so it runs headless too (each system has its own fixed
 * seed: the same run makes the same particles); engine::View draws what it holds.
 */
class ParticleStage : public scene::System {
public:
    std::string_view name() const override { return "particles"; }
    void load(scene::WorldContext& world, core::Diagnostics& diagnostics) override;
    void step(scene::WorldContext& world) override;
    void clear() override;

    const render::ParticleWorld& particles() const { return m_particles; }

private:
    render::ParticleWorld m_particles;
};

} // namespace kage::engine
