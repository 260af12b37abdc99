#include "runtime/engine/View.h"

#include "runtime/engine/Engine.h"
#include "runtime/scene/Entity.h"

#include <algorithm>
#include <vector>

namespace kage::engine {

namespace {

template <class T> const T* property(const scene::Component& c, const char* name) {
    int index = c.type().propertyIndex(name);
    return index < 0 ? nullptr : std::get_if<T>(&c.get(index));
}

glm::vec3 positionOf(const scene::Entity& e) {
    if (const scene::Component* t = e.componentOfType("Transform"))
        if (const glm::vec3* p = property<glm::vec3>(*t, "position")) return *p;
    return glm::vec3(0);
}

} // namespace

render::HudValues playerHudValues(Engine& engine, glm::vec3 ambient) {
    render::HudValues values;
    scene::Entity* player = engine.entities().find("Player");
    if (player && player->isPendingDestroy()) player = nullptr;
    glm::vec3 at(0);
    bool placed = false;
    std::vector<render::Light> lights;
    const double time = engine.simulatedSeconds();
    for (scene::Entity* e : engine.entities().entities()) {
        if (e->isPendingDestroy()) continue;
        if (render::Light light; render::entityLight(*e, positionOf(*e), time, light))
            lights.push_back(light);
        if (!player && !placed && e->componentOfType("PlayerStart")) {
            at = positionOf(*e);
            placed = true;
        }
    }
    if (player) {
        at = positionOf(*player);
        if (const scene::Component* h = player->componentOfType("Health")) {
            const double* health = property<double>(*h, "health");
            const double* maxHealth = property<double>(*h, "maxHealth");
            if (health && maxHealth && *maxHealth > 0)
                values.health = float(std::clamp(*health / *maxHealth, 0.0, 1.0));
        }
        float loudest = 0;
        for (const auto& c : player->components())
            if (c->type().name == "SoundSource")
                if (const double* noise = property<double>(*c, "noise"))
                    loudest = std::max(loudest, float(*noise));
        values.sound = std::clamp(loudest, 0.0f, 1.0f);
    }
    values.light = render::lightLevelAt(lights, at, ambient);
    return values;
}

View::View(Engine& engine)
    : m_engine(engine), m_renderer(std::make_unique<render::Renderer>(engine.files())),
      m_particleTicks(engine.ticks()) {}

View::~View() = default;

bool View::initialize(core::Diagnostics& diagnostics) {
    m_renderer->setGlow(true); // the lanterns bloom
    return m_renderer->initialize(diagnostics);
}

void View::update() {
    render::syncParticles(m_engine.entities(), m_particles);
    long long ticks = m_engine.ticks();
    // Particles advance by every step since the view was made (the first one included).
    if (ticks < m_particleTicks) m_particleTicks = ticks; // a new play
    for (; m_particleTicks < ticks; ++m_particleTicks)
        m_particles.update(float(m_engine.fixedStep()));
    if (m_hudFromGame) m_hud.setValues(playerHudValues(m_engine, m_renderer->ambient()));
}

void View::render(const render::Camera& camera, int width, int height, double hudClock,
                  core::Diagnostics& diagnostics) {
    if (width <= 0 || height <= 0) return; // a minimised window: nothing to draw into
    m_renderer->resize(width, height);
    m_renderer->beginFrame();
    m_renderer->submitScene(m_engine.entities(), camera, m_engine.simulatedSeconds(), diagnostics);
    m_particles.forEach([&](const render::ParticleSystem& s) { m_renderer->submit(s); });
    if (m_renderer->submittedLights() == 0) {
        render::Light moon;
        moon.type = render::LightType::Directional;
        moon.direction = {-0.3f, -1, -0.4f};
        moon.colour = {0.55f, 0.6f, 0.8f};
        moon.intensity = 0.6f;
        m_renderer->submit(moon);
    }
    m_hud.submit(*m_renderer, hudClock);
    m_renderer->render(camera, m_engine.simulatedSeconds(), diagnostics);
}

} // namespace kage::engine
