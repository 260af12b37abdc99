#pragma once

#include "runtime/scene/Entity.h"

#include <string>

namespace kage::gameplay {

/**
 * The Health component: hit points of the player or a guard. TakeDamage and Heal change them;
 * reaching 0 kills the character: it is dead from then on (Heal refuses, health stays 0) and a
 * Died event goes to the entity manager's bus, once. A dead player ends the mission ("caught",
 * RulesSystem); a dead guard stops (its agent's body is disabled).
 */
class Health : public scene::Component {
public:
    float maxHealth = 100.0f; // bound to `maxHealth`
    float health = 100.0f;    // bound to `health`

    bool dead() const { return m_dead; }

    void onCreate() override;
    void onPropertyChanged(int index) override;

private:
    bool m_dead = false;
};

/** What a Pickup is, in the order of the component's `kind` values. */
enum class PickupKind { Health, Amplifier, Artefact, Scroll };

/**
 * The Pickup component (the thesis's 3.2.4): an item the player collects by walking into it —
 * when the player's capsule comes within `radius` of the item's position. A health pack heals
 * `amount` hit points, a weapon amplifier adds `amount` to the player's damage bonus (kept for the
 * weapon work), artefacts and scrolls are collectibles. Collecting destroys the entity, adds its
 * `score` to the points and raises a HUD notification ("Health pack +25").
 */
class Pickup : public scene::Component {
public:
    PickupKind kind = PickupKind::Scroll; // bound to `kind`
    int amount = 1;                       // bound to `amount`
    int score = 100;                      // bound to `score`
    float radius = 0.5f;                  // bound to `radius`
};

/** The name designers see for a kind ("health", "amplifier", "artefact", "scroll"). */
const char* pickupKindName(PickupKind kind);

/**
 * The Score component of the primary score-keeper entity: the scoring rules of the session and
 * the mission's target. See docs/gameplay.md for how points and awards are computed.
 */
class Score : public scene::Component {
public:
    int alertPenalty = 50;     // points lost per alerted guard
    int detectionPenalty = 25; // points lost per detection of the player
    int killPoints = 0;        // points per guard killed
    int targetPoints = 500;    // points for reaching the target
    std::string target;        // the entity the player must reach
    float targetRadius = 1.5f; // reach distance for a target without a TriggerVolume
};

} // namespace kage::gameplay
