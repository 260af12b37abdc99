#include "runtime/gameplay/Module.h"

#include "runtime/core/Text.h"
#include "runtime/gameplay/Components.h"
#include "runtime/gameplay/Events.h"
#include "runtime/gameplay/PlayerSystem.h"
#include "runtime/scene/Entity.h"
#include "runtime/scene/EntityManager.h"
#include "runtime/scene/Module.h"
#include "runtime/scene/Registry.h"

#include <algorithm>

namespace kage::gameplay {

void Health::onCreate() {
    m_dead = health <= 0.0f;
}

void Health::onPropertyChanged(int /*index*/) {
    if (m_dead || health > 0.0f) return;
    m_dead = true;
    scene::Entity& self = entity();
    Died died{&self, self.name(), self.find<PlayerController>() != nullptr};
    self.events().emit(died);
    self.manager().events().emit(died);
}

const char* pickupKindName(PickupKind kind) {
    switch (kind) {
    case PickupKind::Health:
        return "health";
    case PickupKind::Amplifier:
        return "amplifier";
    case PickupKind::Artefact:
        return "artefact";
    case PickupKind::Scroll:
        return "scroll";
    }
    return "scroll";
}

namespace {

scene::CommandResult takeDamage(scene::Component& component,
                                const std::vector<core::PropertyValue>& args) {
    auto& health = static_cast<Health&>(component);
    double amount = std::get<double>(args.at(0));
    double left = std::max(0.0, double(health.health) - amount);
    health.set("health", left);
    return scene::CommandResult::success(core::formatNumber(left));
}

scene::CommandResult heal(scene::Component& component,
                          const std::vector<core::PropertyValue>& args) {
    auto& health = static_cast<Health&>(component);
    if (health.dead())
        return scene::CommandResult::failure("`" + health.entity().name() + "` is dead");
    double amount = std::get<double>(args.at(0));
    double left = std::min(double(health.maxHealth), double(health.health) + amount);
    health.set("health", left);
    return scene::CommandResult::success(core::formatNumber(left));
}

void registerHealth(scene::Registries& r) {
    r.component("Health",
                "Hit points of the player or a guard: TakeDamage and Heal change them, and the "
                "HUD's health bar shows the player's. Reaching 0 kills the character (a Died "
                "event): a dead player ends the mission (\"caught\"), a dead guard stops; the "
                "dead stay dead.")
        .instances<Health>()
        .property("maxHealth", "float", "100", "Hit points when full.")
        .range(0, 100000)
        .bind(&Health::maxHealth)
        .property("health", "float", "100", "Current hit points.")
        .range(0, 100000)
        .bind(&Health::health)
        .command("TakeDamage", {{"amount", "float"}},
                 "Removes hit points (not below 0); prints what is left. At 0 the character dies.",
                 takeDamage)
        .command("Heal", {{"amount", "float"}},
                 "Adds hit points (not above maxHealth); prints what is left. Fails when dead.",
                 heal)
        .done();
}

void registerPickup(scene::Registries& r) {
    r.component("Pickup",
                "An item the player collects by walking into it (within `radius` of its "
                "position): a health pack heals `amount`, a weapon amplifier strengthens the "
                "weapon by `amount`, artefacts and scrolls are collectibles. Collecting removes "
                "it, adds `score` points and shows a HUD notification.")
        .instances<Pickup>()
        .property("kind", "enum", "scroll", "What the item is.")
        .values({"health", "amplifier", "artefact", "scroll"})
        .bind(&Pickup::kind)
        .property("amount", "int", "1", "Hit points a health pack heals, or how many.")
        .range(0, 1000)
        .bind(&Pickup::amount)
        .property("score", "int", "100", "Points for collecting it.")
        .range(-100000, 100000)
        .bind(&Pickup::score)
        .property("radius", "float", "0.5",
                  "Metres between the item and the player's capsule at which it is collected.")
        .range(0, 100)
        .bind(&Pickup::radius)
        .done();
}

void registerScore(scene::Registries& r) {
    r.component("Score",
                "Primary entity: the scoring rules of the session and the mission's target. "
                "Counts pickups, detections, alerts and kills; reaching `target` ends the mission "
                "and earns the awards (docs/gameplay.md).")
        .instances<Score>()
        .property("alertPenalty", "int", "50", "Points lost each time a guard is alerted.")
        .range(0, 100000)
        .bind(&Score::alertPenalty)
        .property("detectionPenalty", "int", "25",
                  "Points lost each time a guard detects the player.")
        .range(0, 100000)
        .bind(&Score::detectionPenalty)
        .property("killPoints", "int", "0", "Points for each guard killed.")
        .range(-100000, 100000)
        .bind(&Score::killPoints)
        .property("targetPoints", "int", "500", "Points for reaching the target.")
        .range(-100000, 100000)
        .bind(&Score::targetPoints)
        .property("target", "string", "",
                  "Name of the entity the player must reach to finish the level: a trigger "
                  "volume the player enters, or any entity the player comes within "
                  "`targetRadius` of.")
        .bind(&Score::target)
        .property("targetRadius", "float", "1.5",
                  "For a target without a TriggerVolume: how near its position the player's "
                  "feet must come, metres.")
        .range(0, 10000)
        .bind(&Score::targetRadius)
        .done();
}

} // namespace

void registerModule(scene::Registries& registries) {
    scene::registerModule(registries, "Gameplay", [](scene::Registries& r) {
        registerPlayerTypes(r);
        r.component("PlayerStart", "Where the player appears when the level starts.")
            .property("facing", "vec3", "0 0 1", "Direction the player looks at the start.")
            .done();
        registerHealth(r);
        registerPickup(r);
        registerScore(r);
    });
}

} // namespace kage::gameplay
