#pragma once

#include "runtime/gameplay/Session.h"
#include "runtime/scene/Event.h"
#include "runtime/scene/System.h"

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace kage::scene {
class Entity;
}

namespace kage::gameplay {

class Pickup;
class Score;
struct Died;

/**
 * The rules of a mission, in the gameplay stage of the step (before physics): death, pickups,
 * the score keeper and the mission's end. It keeps Session's score, pickups, notifications and
 * end up to date.
 *
 * Each step, in this order (nothing after the mission ended but Session::ticks):
 * 1. pickups, in entity order: one whose position is within its `radius` of the player's
 *    capsule (Transform position = the feet; the Character component's radius and height, 0.3 m
 *    and 1.8 m without one) is collected — health packs heal the player, amplifiers add to
 *    Session::damageBonus — its name goes to Session::pickups, a notification ("Health pack +25")
 *    to Session::notifications, its `score` to the points, PickupCollected to the manager's bus,
 *    and the entity is destroyed (at the end of the tick). A dead player collects nothing;
 * 2. a target (Score.target) without a TriggerVolume is reached when the player's feet come
 *    within `targetRadius` of its position.
 *
 * Between and during steps it listens on the manager's bus: Died (a dead player ends the mission
 * "caught"; a dead guard counts as a kill and its agent's body is disabled), AgentAlerted and
 * PlayerDetected (counted), VolumeEntered (the player entering the target volume ends it
 * "target reached"). The mission ends once: Session::ended, endedTick (the step begun last),
 * endTitle, the awards and the target's points are set, MissionEnded is sent and the statistics
 * file, when there is one, is written (writeStatistics). From then on the rules, and the trigger
 * system, change nothing; other stages (physics, AI) go on.
 *
 * Points = the collected pickups' `score` + killPoints × kills − alertPenalty × alerts −
 * detectionPenalty × detections (+ targetPoints once the target is reached). Awards, at the end
 * (thesis 3.2.4): "Ghost" (target reached, no detection and no alert), "Assassin" (every guard
 * killed, none having detected the player first), "Warrior" (every guard killed, each having
 * detected the player first), "Collector" (every pickup of the level collected).
 */
class RulesSystem : public scene::System {
public:
    /** `statisticsFile` (empty for none) is read when the mission ends: the engine's setting. */
    RulesSystem(Session& session, const std::string& statisticsFile)
        : m_session(session), m_statisticsFile(statisticsFile) {}

    std::string_view name() const override { return "rules"; }
    void load(scene::WorldContext& world, core::Diagnostics& diagnostics) override;
    void step(scene::WorldContext& world) override;
    void clear() override;

    /** Ends the mission now (once; later calls do nothing). */
    void endMission(const std::string& reason);

private:
    void refresh(scene::EntityManager& entities);
    void collect(scene::EntityManager& entities, scene::Entity& player, Pickup& pickup);
    void checkTarget(scene::Entity& player);
    void onDied(const Died& died);
    void updatePoints();
    std::vector<std::string> awards() const;

    Session& m_session;
    const std::string& m_statisticsFile;
    long long m_tick = 0;

    // Rebuilt when the entities change (EntityManager::generation).
    std::uint64_t m_generation = ~std::uint64_t(0);
    scene::Entity* m_player = nullptr;
    Score* m_score = nullptr;
    std::vector<Pickup*> m_pickups;

    // Counted for the awards.
    std::set<std::string> m_guards; // guards at the start
    int m_pickupsAtStart = 0;
    std::set<std::string> m_detectedBy;   // guards that detected the player
    std::set<std::string> m_killedUnseen; // killed before detecting the player
    std::set<std::string> m_killedAfterSeen;
    int m_pickupPoints = 0;
    bool m_targetReached = false;

    std::vector<scene::EventBus::Subscription> m_subscriptions;
};

} // namespace kage::gameplay
