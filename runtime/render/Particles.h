#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

namespace kage::scene {
class EntityManager;
}

namespace kage::render {

/** How a particle system emits and moves its particles (thesis 6.6). */
struct ParticleSettings {
    enum class Shape { Point, Box };
    Shape shape = Shape::Point;
    glm::vec3 extents{0, 0, 0};   // box: half size of the emitting volume
    float rate = 20;              // particles per second while emitting
    int burst = 0;                // particles emitted at once when the system starts
    float emitterDuration = -1;   // seconds the emitter runs; < 0: until stopped
    float lifetime = 2;           // seconds a particle lives
    float lifetimeJitter = 0.25f; // fraction of the lifetime varied at random
    glm::vec3 velocity{0, 1, 0};  // initial velocity, metres per second
    glm::vec3 velocityJitter{0.2f, 0.2f, 0.2f};
    glm::vec3 gravity{0, 0, 0}; // acceleration, m/s^2 (e.g. 0 -9.81 0)
    glm::vec3 force{0, 0, 0};   // constant extra acceleration: wind, buoyancy
    float drag = 0;             // per second, fraction of velocity lost
    glm::vec4 startColour{1, 1, 1, 1}, endColour{1, 1, 1, 0};
    float startSize = 0.2f, endSize = 0.2f; // billboard half size in metres, over life
    bool additive = true; // additive (fire, glow) or alpha (smoke, blood) blending
    int maxParticles = 2000;

    /** The material its billboards are drawn with. */
    std::string material() const {
        return additive ? "Base/materials/ParticleAdditive.kmaterial"
                        : "Base/materials/ParticleAlpha.kmaterial";
    }
};

/**
 * The presets of the thesis's effects: `waterfall` (droplets), `waterfallMist`, `clouds`,
 * `lakeMist`, `torch`, `blood`, `woodChips`, `sawdust`. Unknown names give nullopt.
 */
std::optional<ParticleSettings> particlePreset(std::string_view name);
const std::vector<std::string>& particlePresetNames();

struct Particle {
    glm::vec3 position;
    glm::vec3 velocity;
    float age = 0;
    float lifetime = 1;
    glm::vec4 colour;
    float size = 0.1f;
};

/**
 * One emitter and its live particles, simulated on the CPU in fixed steps. Stopping the
 * emitter (or its entity going away) only stops new particles: those alive finish their
 * lives, so blood does not vanish the moment its system is destroyed.
 */
class ParticleSystem {
public:
    ParticleSystem(const ParticleSettings& settings, glm::vec3 position, unsigned seed = 1);

    void setPosition(glm::vec3 position) { m_position = position; }
    glm::vec3 position() const { return m_position; }
    void stopEmitting() { m_emitting = false; }
    bool emitting() const { return m_emitting; }
    /** True when it no longer emits and every particle has died. */
    bool finished() const { return !m_emitting && m_particles.empty(); }

    void update(float dt);
    const std::vector<Particle>& particles() const { return m_particles; }
    const ParticleSettings& settings() const { return m_settings; }

private:
    void emit(int count);

    ParticleSettings m_settings;
    glm::vec3 m_position;
    std::vector<Particle> m_particles;
    std::mt19937 m_random;
    float m_carry = 0; // fractional particles owed by the rate
    float m_elapsed = 0;
    bool m_emitting = true;
    bool m_started = false;
};

/**
 * The particle systems of a scene, keyed by the entity that owns them. `sync` is told which
 * owners still exist; a system whose owner is gone stops emitting and is dropped once its
 * last particle dies.
 */
class ParticleWorld {
public:
    /** The system of `owner`, created from `settings` when it has none. */
    ParticleSystem& system(const std::string& owner, const ParticleSettings& settings,
                           glm::vec3 position);
    /** Stops the emitters of owners not in `alive`. */
    void retireAllBut(const std::vector<std::string>& alive);
    void update(float dt);
    std::size_t size() const { return m_systems.size() + m_orphans.size(); }
    std::size_t particleCount() const;
    template <class F> void forEach(F&& f) const {
        for (const auto& [name, s] : m_systems)
            f(*s);
        for (const auto& s : m_orphans)
            f(*s);
    }

private:
    std::map<std::string, std::unique_ptr<ParticleSystem>> m_systems;
    std::vector<std::unique_ptr<ParticleSystem>> m_orphans; // emitter gone, particles still alive
    unsigned m_nextSeed = 1;
};

/**
 * Keeps `world` in step with the scene's ParticleSystem components (one system per entity,
 * at its Transform's position); systems of entities that are gone stop emitting and finish
 * their particles. Call once per fixed step, before ParticleWorld::update.
 */
void syncParticles(scene::EntityManager& entities, ParticleWorld& world);

} // namespace kage::render
