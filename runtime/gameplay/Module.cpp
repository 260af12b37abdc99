#include "runtime/gameplay/Module.h"

#include "runtime/core/Text.h"
#include "runtime/gameplay/PlayerSystem.h"
#include "runtime/scene/Entity.h"
#include "runtime/scene/Module.h"
#include "runtime/scene/Registry.h"

#include <algorithm>

namespace kage::gameplay {

namespace {

scene::CommandResult takeDamage(scene::Component& health,
                                const std::vector<core::PropertyValue>& args) {
    double amount = std::get<double>(args.at(0));
    double current = health.value<double>("health");
    double left = std::max(0.0, current - amount);
    health.set("health", left);
    return scene::CommandResult::success(core::formatNumber(left));
}

scene::CommandResult heal(scene::Component& health, const std::vector<core::PropertyValue>& args) {
    double amount = std::get<double>(args.at(0));
    double left =
        std::min(health.value<double>("maxHealth"), health.value<double>("health") + amount);
    health.set("health", left);
    return scene::CommandResult::success(core::formatNumber(left));
}

} // namespace

void registerModule(scene::Registries& registries) {
    scene::registerModule(registries, "Gameplay", [](scene::Registries& r) {
        registerPlayerTypes(r);
        r.component("PlayerStart", "Where the player appears when the level starts.")
            .property("facing", "vec3", "0 0 1", "Direction the player looks at the start.")
            .done();
        r.component(
             "Health",
             "Hit points of the player or a guard: TakeDamage and Heal change them, and the HUD's "
             "health bar shows the player's. Reaching 0 does not kill yet.")
            .property("maxHealth", "float", "100", "Hit points when full.")
            .range(0, 100000)
            .property("health", "float", "100", "Current hit points.")
            .range(0, 100000)
            .command("TakeDamage", {{"amount", "float"}},
                     "Removes hit points (not below 0); prints what is left.", takeDamage)
            .command("Heal", {{"amount", "float"}},
                     "Adds hit points (not above maxHealth); prints what is left.", heal)
            .done();
        r.component("Pickup", "An item the player collects (scroll, key, health). Placed and "
                              "edited; nothing collects it "
                              "in play yet.")
            .property("kind", "enum", "scroll", "What the item is.")
            .values({"scroll", "key", "health", "shuriken"})
            .property("amount", "int", "1", "How many, or how much health.")
            .range(0, 1000)
            .property("score", "int", "100", "Points for collecting it.")
            .range(-100000, 100000)
            .done();
        r.component(
             "Score",
             "Primary entity: the scoring rules of the session (points, alerted guards, pickups). "
             "Edited and validated; nothing counts in play yet.")
            .property("alertPenalty", "int", "50", "Points lost each time a guard is alerted.")
            .range(0, 100000)
            .property("target", "string", "",
                      "Name of the entity the player must reach to finish the level.")
            .done();
    });
}

} // namespace kage::gameplay
