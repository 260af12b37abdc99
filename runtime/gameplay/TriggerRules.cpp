#include "runtime/gameplay/TriggerRules.h"

#include "runtime/ai/Agent.h"
#include "runtime/core/Log.h"
#include "runtime/core/Text.h"
#include "runtime/gameplay/Events.h"
#include "runtime/gameplay/PlayerSystem.h"
#include "runtime/physics/Components.h"
#include "runtime/scene/Console.h"
#include "runtime/scene/CoreTypes.h"
#include "runtime/scene/EntityManager.h"
#include "runtime/scene/Scene.h"
#include "runtime/scene/System.h"

#include <algorithm>

namespace kage::gameplay {

namespace {

constexpr float kDefaultCreak = 0.6f; // TriggerVolume.noise's default

/** TriggerVolume.noise: an unbound property (read only on a floorboard's entry). */
float creakLoudness(const physics::TriggerVolume& trigger) {
    int index = trigger.type().propertyIndex("noise");
    const auto* value = index < 0 ? nullptr : std::get_if<double>(&trigger.get(index));
    return value ? float(*value) : kDefaultCreak;
}

bool matchesFilter(const physics::TriggerVolume& trigger, const scene::Entity& entity) {
    switch (trigger.filter) {
    case physics::TriggerFilter::Player:
        return isPlayer(entity);
    case physics::TriggerFilter::Guards:
        return isGuard(entity);
    case physics::TriggerFilter::Any:
        return true;
    case physics::TriggerFilter::Tag:
        return hasTag(entity, trigger.tag);
    }
    return false;
}

/** Where a property of a volume was written: its override in the scene, else the template that
 *  set it, else the entity's element; entities made while playing have only the scene file. */
core::SourceLocation propertyLocation(const scene::WorldContext& world, const scene::Entity& volume,
                                      const scene::Component& trigger, std::string_view property) {
    const scene::SceneEntity* description = world.scene.find(volume.name());
    if (!description) return {world.scene.path, 0, 0};
    scene::ValueOrigin origin =
        scene::valueOrigin(*description, trigger.name(), property, world.entities.templates());
    if (origin.kind != scene::ValueOrigin::Kind::TypeDefault && !origin.where.file.empty())
        return origin.where;
    return description->where;
}

} // namespace

bool isGuard(const scene::Entity& entity) {
    return entity.find<ai::Agent>() != nullptr && !isPlayer(entity);
}

bool hasTag(const scene::Entity& entity, std::string_view tag) {
    const scene::Component* tags = entity.componentOfType("Tags");
    if (!tags || tag.empty()) return false;
    for (std::string_view label : core::splitTokens(tags->value<std::string>("tags")))
        if (label == tag) return true;
    return false;
}

void TriggerRules::enter(scene::WorldContext& world, scene::Entity& volume, scene::Entity& entity) {
    const auto* trigger = volume.find<physics::TriggerVolume>();
    if (!trigger || !matchesFilter(*trigger, entity)) return;
    const std::string& surface = trigger->footstepSurface;
    if (surface != "none") m_surfaces[entity.serial()].push_back({volume.serial(), surface});
    if (m_session.ended) return;
    if (fires(*trigger, volume.serial(), entity, true)) {
        record(world, volume, entity, true);
        runCommands(world, volume, *trigger, "onEnter", trigger->onEnter);
        if (m_session.ended) return; // a command ended the mission (it killed the player)
    }
    if (surface == "floorboard") creak(world, *trigger, entity);
    world.entities.events().emit(VolumeEntered{&volume, &entity});
}

void TriggerRules::leave(scene::WorldContext& world, scene::Entity& volume, scene::Entity& entity) {
    const auto* trigger = volume.find<physics::TriggerVolume>();
    if (!trigger || !matchesFilter(*trigger, entity)) return;
    auto stays = m_surfaces.find(entity.serial());
    if (stays != m_surfaces.end()) {
        std::erase_if(stays->second, [&](const Stay& s) { return s.volume == volume.serial(); });
        if (stays->second.empty()) m_surfaces.erase(stays);
    }
    if (m_session.ended) return;
    if (fires(*trigger, volume.serial(), entity, false)) {
        record(world, volume, entity, false);
        runCommands(world, volume, *trigger, "onLeave", trigger->onLeave);
    }
}

bool TriggerRules::fires(const physics::TriggerVolume& trigger, std::uint64_t volume,
                         const scene::Entity& entity, bool entering) {
    if (!trigger.once) return true;
    VolumeState& state = m_volumes[volume];
    if (entering) {
        if (state.fired) return false;
        state.fired = true;
        state.firedBy = entity.serial();
        return true;
    }
    if (!state.fired || state.closed || state.firedBy != entity.serial()) return false;
    state.closed = true;
    return true;
}

void TriggerRules::record(scene::WorldContext& world, const scene::Entity& volume,
                          const scene::Entity& entity, bool entering) {
    m_session.triggerLog.push_back(
        {world.tick, volume.name(), entering ? "enter" : "leave", entity.name()});
}

void TriggerRules::runCommands(scene::WorldContext& world, const scene::Entity& volume,
                               const physics::TriggerVolume& trigger, std::string_view property,
                               const std::string& script) {
    scene::Console console(world.entities);
    std::size_t start = 0;
    for (int line = 1; start <= script.size(); ++line) {
        std::size_t end = std::min(script.find('\n', start), script.size());
        std::string_view text = core::trim(std::string_view(script).substr(start, end - start));
        start = end + 1;
        if (text.empty()) continue;
        scene::ConsoleResult result = console.execute(text);
        if (result.ok) continue;
        std::string message =
            "trigger `" + volume.name() + "`: " + std::string(property) + " line " +
            std::to_string(line) +
            (result.column > 0 ? ", column " + std::to_string(result.column) : std::string()) +
            ": " + result.error;
        core::Diagnostic diagnostic{core::Severity::Error,
                                    propertyLocation(world, volume, trigger, property), message};
        m_session.runtimeErrors.push_back(diagnostic.toString());
        core::log(core::LogLevel::Error, "gameplay", diagnostic.toString());
    }
}

void TriggerRules::creak(scene::WorldContext& world, const physics::TriggerVolume& trigger,
                         const scene::Entity& entity) {
    NoiseEvent noise{world.tick, scene::positionOf(entity), creakLoudness(trigger), entity.name(),
                     "floorboard"};
    m_session.noises.push_back(noise);
    m_session.noiseLog.push_back(std::move(noise));
}

std::string TriggerRules::surfaceOf(const scene::Entity& entity) const {
    auto it = m_surfaces.find(entity.serial());
    return it == m_surfaces.end() || it->second.empty() ? "none" : it->second.back().surface;
}

void TriggerRules::keepOnly(const std::vector<std::uint64_t>& alive) {
    auto isAlive = [&](std::uint64_t serial) {
        return std::binary_search(alive.begin(), alive.end(), serial);
    };
    std::erase_if(m_volumes, [&](const auto& v) { return !isAlive(v.first); });
    std::erase_if(m_surfaces, [&](const auto& s) { return !isAlive(s.first); });
    for (auto& [serial, stays] : m_surfaces)
        std::erase_if(stays, [&](const Stay& s) { return !isAlive(s.volume); });
}

void TriggerRules::clear() {
    m_volumes.clear();
    m_surfaces.clear();
}

} // namespace kage::gameplay
