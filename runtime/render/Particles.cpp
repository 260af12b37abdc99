#include "runtime/render/Particles.h"

#include "runtime/render/Components.h"
#include "runtime/scene/CoreTypes.h"
#include "runtime/scene/Entity.h"
#include "runtime/scene/EntityManager.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>

namespace kage::render {

std::optional<ParticleSettings> particlePreset(std::string_view name) {
    ParticleSettings s;
    if (name == "waterfall") { // droplets falling from the lip
        s.shape = ParticleSettings::Shape::Box;
        s.extents = {1.5f, 0.05f, 0.1f};
        s.rate = 220;
        s.lifetime = 1.4f;
        s.velocity = {0, -1, 0.6f};
        s.velocityJitter = {0.15f, 0.3f, 0.15f};
        s.gravity = {0, -9.81f, 0};
        s.startColour = {0.75f, 0.85f, 1, 0.8f};
        s.endColour = {0.8f, 0.9f, 1, 0};
        s.startSize = 0.06f;
        s.endSize = 0.1f;
        s.additive = false;
    } else if (name == "waterfallMist") { // spray rising where the water lands
        s.shape = ParticleSettings::Shape::Box;
        s.extents = {1.8f, 0.1f, 0.6f};
        s.rate = 40;
        s.lifetime = 3;
        s.velocity = {0, 0.5f, 0.3f};
        s.velocityJitter = {0.4f, 0.2f, 0.4f};
        s.drag = 0.3f;
        s.startColour = {0.8f, 0.85f, 0.9f, 0.35f};
        s.endColour = {0.8f, 0.85f, 0.9f, 0};
        s.startSize = 0.4f;
        s.endSize = 1.4f;
        s.additive = false;
    } else if (name == "clouds" || name == "lakeMist") { // slow drifting sheets
        bool mist = name == "lakeMist";
        s.shape = ParticleSettings::Shape::Box;
        s.extents = mist ? glm::vec3(8, 0.2f, 8) : glm::vec3(40, 2, 40);
        s.rate = mist ? 6 : 3;
        s.burst = mist ? 30 : 20;
        s.lifetime = mist ? 12 : 30;
        s.velocity = {0.25f, 0, 0.05f};
        s.velocityJitter = {0.1f, 0.02f, 0.1f};
        s.startColour =
            mist ? glm::vec4(0.7f, 0.75f, 0.8f, 0.25f) : glm::vec4(0.35f, 0.38f, 0.45f, 0.5f);
        s.endColour = glm::vec4(glm::vec3(s.startColour), 0);
        s.startSize = mist ? 1.5f : 6;
        s.endSize = mist ? 2.5f : 8;
        s.additive = false;
    } else if (name == "torch") { // flames rising and fading from yellow to red
        s.rate = 60;
        s.lifetime = 0.6f;
        s.velocity = {0, 1.2f, 0};
        s.velocityJitter = {0.15f, 0.3f, 0.15f};
        s.force = {0, 1.5f, 0};
        s.startColour = {1, 0.8f, 0.3f, 1};
        s.endColour = {0.8f, 0.15f, 0.02f, 0};
        s.startSize = 0.12f;
        s.endSize = 0.04f;
        s.additive = true;
    } else if (name == "blood") { // one spurt, falling
        s.rate = 0;
        s.burst = 80;
        s.emitterDuration = 0.05f;
        s.lifetime = 1.2f;
        s.velocity = {0, 2.2f, 0};
        s.velocityJitter = {1.4f, 1, 1.4f};
        s.gravity = {0, -9.81f, 0};
        s.startColour = {0.75f, 0.03f, 0.02f, 1};
        s.endColour = {0.45f, 0, 0, 0.7f};
        s.startSize = 0.07f;
        s.endSize = 0.05f;
        s.additive = false;
    } else if (name == "woodChips" || name == "sawdust") { // a cut through wood
        bool dust = name == "sawdust";
        s.rate = dust ? 0 : 0;
        s.burst = dust ? 120 : 30;
        s.emitterDuration = 0.05f;
        s.lifetime = dust ? 2.5f : 1.5f;
        s.velocity = {0, dust ? 0.6f : 2.5f, 0};
        s.velocityJitter = dust ? glm::vec3(0.6f, 0.3f, 0.6f) : glm::vec3(1.5f, 1, 1.5f);
        s.gravity = dust ? glm::vec3(0, -0.8f, 0) : glm::vec3(0, -9.81f, 0);
        s.drag = dust ? 1.2f : 0.1f;
        s.startColour =
            dust ? glm::vec4(0.8f, 0.68f, 0.45f, 0.6f) : glm::vec4(0.6f, 0.42f, 0.22f, 1);
        s.endColour = glm::vec4(glm::vec3(s.startColour), 0);
        s.startSize = dust ? 0.03f : 0.05f;
        s.endSize = dust ? 0.08f : 0.05f;
        s.additive = false;
    } else {
        return std::nullopt;
    }
    return s;
}

const std::vector<std::string>& particlePresetNames() {
    static const std::vector<std::string> names{"waterfall", "waterfallMist", "clouds",
                                                "lakeMist",  "torch",         "blood",
                                                "woodChips", "sawdust"};
    return names;
}

ParticleSystem::ParticleSystem(const ParticleSettings& settings, glm::vec3 position, unsigned seed)
    : m_settings(settings), m_position(position), m_random(seed) {}

void ParticleSystem::emit(int count) {
    std::uniform_real_distribution<float> unit(-1, 1);
    for (int i = 0; i < count && int(m_particles.size()) < m_settings.maxParticles; ++i) {
        Particle p;
        p.position = m_position;
        if (m_settings.shape == ParticleSettings::Shape::Box)
            p.position +=
                glm::vec3(unit(m_random), unit(m_random), unit(m_random)) * m_settings.extents;
        p.velocity =
            m_settings.velocity +
            glm::vec3(unit(m_random), unit(m_random), unit(m_random)) * m_settings.velocityJitter;
        p.lifetime =
            std::max(0.01f, m_settings.lifetime * (1 + m_settings.lifetimeJitter * unit(m_random)));
        p.colour = m_settings.startColour;
        p.size = m_settings.startSize;
        m_particles.push_back(p);
    }
}

void ParticleSystem::update(float dt) {
    if (!m_started) {
        m_started = true;
        if (m_emitting) emit(m_settings.burst);
    }
    if (m_emitting) {
        m_carry += m_settings.rate * dt;
        int count = int(m_carry);
        m_carry -= float(count);
        emit(count);
        m_elapsed += dt;
        if (m_settings.emitterDuration >= 0 && m_elapsed >= m_settings.emitterDuration)
            m_emitting = false;
    }
    glm::vec3 acceleration = m_settings.gravity + m_settings.force;
    float keep = std::max(0.0f, 1 - m_settings.drag * dt);
    for (Particle& p : m_particles) {
        p.age += dt;
        p.velocity = (p.velocity + acceleration * dt) * keep;
        p.position += p.velocity * dt;
        float t = std::clamp(p.age / p.lifetime, 0.0f, 1.0f);
        p.colour = glm::mix(m_settings.startColour, m_settings.endColour, t);
        p.size = m_settings.startSize + (m_settings.endSize - m_settings.startSize) * t;
    }
    m_particles.erase(std::remove_if(m_particles.begin(), m_particles.end(),
                                     [](const Particle& p) { return p.age >= p.lifetime; }),
                      m_particles.end());
}

ParticleSystem& ParticleWorld::system(const std::string& owner, const ParticleSettings& settings,
                                      glm::vec3 position) {
    auto& slot = m_systems[owner];
    if (!slot) slot = std::make_unique<ParticleSystem>(settings, position, m_nextSeed++);
    slot->setPosition(position);
    return *slot;
}

void ParticleWorld::retireAllBut(const std::vector<std::string>& alive) {
    for (auto it = m_systems.begin(); it != m_systems.end();) {
        if (std::find(alive.begin(), alive.end(), it->first) == alive.end()) {
            it->second->stopEmitting();
            m_orphans.push_back(std::move(it->second));
            it = m_systems.erase(it);
        } else {
            ++it;
        }
    }
}

void ParticleWorld::update(float dt) {
    for (auto& [name, s] : m_systems)
        s->update(dt);
    for (auto& s : m_orphans)
        s->update(dt);
    m_orphans.erase(std::remove_if(m_orphans.begin(), m_orphans.end(),
                                   [](const auto& s) { return s->finished(); }),
                    m_orphans.end());
}

std::size_t ParticleWorld::particleCount() const {
    std::size_t n = 0;
    forEach([&](const ParticleSystem& s) { n += s.particles().size(); });
    return n;
}

void syncParticles(scene::EntityManager& entities, ParticleWorld& world) {
    std::vector<std::string> alive;
    for (scene::Entity* e : entities.entities()) {
        const auto* c = e->find<ParticleSystemComponent>();
        if (!c || e->isPendingDestroy()) continue;
        auto settings = particlePreset(c->preset);
        if (!settings) continue;
        if (c->rate >= 0) {
            // A rate of its own keeps the emitter running, one-shot presets (blood, wood
            // chips, sawdust) included: their burst, then this rate until the entity goes.
            settings->rate = c->rate;
            settings->emitterDuration = -1;
        }
        world.system(e->name(), *settings, scene::positionOf(*e));
        alive.push_back(e->name());
    }
    world.retireAllBut(alive);
}

} // namespace kage::render
