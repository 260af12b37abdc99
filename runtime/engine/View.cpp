#include "runtime/engine/View.h"

#include "runtime/engine/Engine.h"
#include "runtime/gameplay/FollowCamera.h"
#include "runtime/render/Components.h"
#include "runtime/render/Particles.h"
#include "runtime/scene/CoreTypes.h"
#include "runtime/scene/Entity.h"

#include <algorithm>
#include <vector>

namespace kage::engine {

bool followCamera(Engine& engine, render::Camera& camera) {
    if (!engine.physics()) return false;
    const scene::Entity* active = nullptr;
    for (const scene::Entity* e : engine.entities().entities())
        if (const auto* c = e->find<render::CameraComponent>(); c && c->active) {
            active = e;
            break;
        }
    scene::Entity* subject = gameplay::FollowCamera::subject(engine.entities(), active);
    if (!subject) return false;
    const gameplay::Session& session = engine.session();
    gameplay::CameraPose pose = gameplay::FollowCamera().pose(*engine.physics(), *subject,
                                                              session.lookYaw, session.lookPitch);
    render::Camera placed = render::Camera::lookAt(pose.eye, pose.target);
    placed.fieldOfView = camera.fieldOfView;
    placed.nearPlane = camera.nearPlane;
    placed.farPlane = camera.farPlane;
    camera = placed;
    return true;
}

namespace {

/** Transform and SoundSource are plain components of the Core and Audio modules (no classes of
 *  their own yet): still read by name. */
const double* number(const scene::Component& c, const char* name) {
    int index = c.type().propertyIndex(name);
    return index < 0 ? nullptr : std::get_if<double>(&c.get(index));
}

/** The player's loudness now: its SoundSource noises and its recent noise events, fading. */
float playerLoudness(Engine& engine, const scene::Entity& player) {
    float loudest = 0;
    for (const auto& c : player.components())
        if (c->type().name == "SoundSource")
            if (const double* noise = number(*c, "noise"))
                loudest = std::max(loudest, float(*noise));
    const auto& log = engine.session().noiseLog;
    const double window = kHudNoiseSeconds / engine.fixedStep(); // in ticks
    for (auto it = log.rbegin(); it != log.rend(); ++it) {
        double age = double(engine.ticks() - it->tick);
        if (age >= window) break; // the log is in tick order: older ones are out of the window
        if (it->source == player.name())
            loudest = std::max(loudest, it->loudness * float(1 - std::max(0.0, age) / window));
    }
    return std::clamp(loudest, 0.0f, 1.0f);
}

} // namespace

render::HudValues playerHudValues(Engine& engine, glm::vec3 ambient) {
    render::HudValues values;
    const PlayerState state = engine.playerState();
    scene::Entity* player = state.present ? engine.entities().find(state.name) : nullptr;
    glm::vec3 at(0);
    if (player) {
        at = state.position;
        if (state.maxHealth > 0)
            values.health = std::clamp(state.health / state.maxHealth, 0.0f, 1.0f);
        values.sound = playerLoudness(engine, *player);
    } else {
        for (const scene::Entity* e : engine.entities().entities())
            if (!e->isPendingDestroy() && e->componentOfType("PlayerStart")) {
                at = scene::positionOf(*e);
                break;
            }
    }
    values.light =
        lighting::lightLevelAt(engine.entities(), at, engine.simulatedSeconds(), ambient);
    return values;
}

render::EndSummary endSummary(const gameplay::Session& session) {
    render::EndSummary summary;
    const std::string reason = session.ended.value_or("");
    summary.title = reason == "caught"           ? "You were caught"
                    : reason == "target reached" ? "Mission complete"
                                                 : reason;
    const gameplay::ScoreState& score = session.score;
    summary.lines = {
        "Points " + std::to_string(score.points), "Pickups " + std::to_string(score.pickups),
        "Detections " + std::to_string(score.detections), "Alerts " + std::to_string(score.alerts),
        "Kills " + std::to_string(score.kills)};
    for (const std::string& award : score.awards)
        summary.lines.push_back("Award: " + award);
    return summary;
}

View::View(Engine& engine)
    : m_engine(engine), m_renderer(std::make_unique<render::Renderer>(engine.files())),
      m_notificationsShown(engine.session().notifications.size()) {}

View::~View() = default;

bool View::initialize(core::Diagnostics& diagnostics) {
    m_renderer->setGlow(true); // the lanterns bloom
    return m_renderer->initialize(diagnostics);
}

void View::update() {
    if (m_hudFromGame) updateHud();
}

void View::updateHud() {
    m_hud.setValues(playerHudValues(m_engine, m_renderer->ambient()));
    const gameplay::Session& session = m_engine.session();
    // A new play starts its list afresh: only what appears from then on is new.
    if (session.notifications.size() < m_notificationsShown) m_notificationsShown = 0;
    for (; m_notificationsShown < session.notifications.size(); ++m_notificationsShown)
        m_hud.notify(session.notifications[m_notificationsShown]);
    if (session.ended)
        m_hud.showEnd(endSummary(session));
    else if (m_hud.screen() == render::HudScreen::End)
        m_hud.showScreen(render::HudScreen::Playing);
}

void View::render(const render::Camera& camera, int width, int height, double hudClock,
                  core::Diagnostics& diagnostics) {
    if (width <= 0 || height <= 0) return; // a minimised window: nothing to draw into
    m_renderer->resize(width, height);
    m_renderer->beginFrame();
    m_renderer->submitScene(m_engine.entities(), camera, m_engine.simulatedSeconds(), diagnostics);
    if (const render::ParticleWorld* particles = m_engine.particles())
        particles->forEach([&](const render::ParticleSystem& s) { m_renderer->submit(s); });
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
