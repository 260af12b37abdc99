#include "runtime/gameplay/Footsteps.h"

#include "runtime/scene/CoreTypes.h"
#include "runtime/scene/Entity.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <string>

namespace kage::gameplay {

float Footsteps::loudness(std::string_view gait, std::string_view surface) {
    float base = gait == "sneak" ? 0.1f : gait == "crouch" ? 0.15f : gait == "run" ? 0.6f : 0.3f;
    float factor = 1.0f;
    if (surface == "tatami") factor = 0.5f;
    if (surface == "grass") factor = 0.6f;
    if (surface == "wood") factor = 1.2f;
    if (surface == "water") factor = 1.3f;
    if (surface == "gravel") factor = 1.4f;
    if (surface == "floorboard") factor = 1.5f;
    return std::min(1.0f, base * factor);
}

std::string_view Footsteps::gaitOf(const Session& session) {
    if (session.action("Crouch") != 0.0f) return "crouch";
    if (session.action("Sneak") != 0.0f) return "sneak";
    if (session.action("Run") != 0.0f) return "run";
    return "walk";
}

void Footsteps::step(long long tick, const scene::Entity& player, std::string_view surface) {
    const auto* transform = player.find<scene::Transform>();
    if (!transform) return;
    glm::vec3 feet = transform->position;
    if (m_player != player.serial()) {
        m_player = player.serial();
        m_last = feet;
        m_walked = 0.0f;
        return;
    }
    glm::vec3 moved = feet - m_last;
    m_last = feet;
    float distance = glm::length(glm::vec3(moved.x, 0.0f, moved.z));
    if (distance > kTeleport || m_session.ended) return;
    m_walked += distance;
    if (m_walked < kStride) return;
    m_walked -= kStride;
    NoiseEvent step{tick, feet, loudness(gaitOf(m_session), surface), player.name(), "footstep"};
    m_session.noises.push_back(step);
    m_session.noiseLog.push_back(std::move(step));
}

void Footsteps::clear() {
    m_player = 0;
    m_last = glm::vec3(0.0f);
    m_walked = 0.0f;
}

} // namespace kage::gameplay
