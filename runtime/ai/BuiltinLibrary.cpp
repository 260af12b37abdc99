#include "runtime/ai/Library.h"
#include "runtime/ai/World.h"

#include <glm/geometric.hpp>

#include <array>
#include <cmath>

// The senses and states of the thesis's guard behaviour (chapter 5, table 5.2). Each is one
// registration: name, doc string, what it reads, and its code. docs/behaviour.md shows how to
// add one.

namespace kage::ai {

namespace {

constexpr float kDegrees = 3.14159265358979f / 180.0f;
constexpr float kPlayerFacingHalfAngle = 45.0f; // how squarely the player must face the agent
constexpr float kObstacleLookAhead = 1.5f;      // metres ahead of a fleeing agent

float distanceToPlayer(const AgentContext& c) {
    return glm::distance(c.body->position(), c.player->position());
}

/** Whether `direction` is within `halfAngleDegrees` of `forward` (both in the ground plane). */
bool withinAngle(glm::vec3 forward, glm::vec3 direction, float halfAngleDegrees) {
    forward.y = 0.0f;
    direction.y = 0.0f;
    float lf = glm::length(forward), ld = glm::length(direction);
    if (lf <= 0.0f || ld <= 0.0f) return true; // on top of each other: counts as in view
    float cosine = glm::dot(forward, direction) / (lf * ld);
    return cosine >= std::cos(halfAngleDegrees * kDegrees);
}

bool haveBodyAndPlayer(const AgentContext& c) {
    return c.body && c.player && c.properties;
}

void speakLine(AgentContext& c, std::string_view category) {
    if (!c.services) return;
    VocalLine line = c.services->chooseVocal(category);
    c.services->speak(line);
    if (!line.subtitle.empty()) c.services->showSubtitle(line.subtitle);
}

void addSenses(Library& library) {
    library.addSense({"SensePlayerDead",
                      "True when the player character is dead.",
                      {"player: dead"},
                      [](AgentContext& c) { return c.player && c.player->dead(); }});
    library.addSense(
        {"SenseSeePlayer",
         "True when the living player is inside the agent's sight: within sightRadius "
         "(loseSightRadius once "
         "seen the tick before), inside peripheralHalfAngle of where the agent faces, standing "
         "where the light "
         "is at least lightThreshold, with a clear line of sight.",
         {"sightRadius", "loseSightRadius", "peripheralHalfAngle", "lightThreshold",
          "player: position", "perception: light, line of sight"},
         [](AgentContext& c) {
             if (!haveBodyAndPlayer(c) || c.player->dead()) return false;
             const AgentProperties& p = *c.properties;
             float radius =
                 c.seenPlayerLastTick ? std::max(p.loseSightRadius, p.sightRadius) : p.sightRadius;
             glm::vec3 toPlayer = c.player->position() - c.body->position();
             if (glm::length(toPlayer) > radius) return false;
             if (!withinAngle(c.body->forward(), toPlayer, p.peripheralHalfAngle)) return false;
             if (!c.perception) return true;
             return c.perception->lightLevel(c.player->position()) >= p.lightThreshold &&
                    c.perception->lineOfSight(c.body->position(), c.player->position());
         }});
    library.addSense(
        {"SenseHearPlayer",
         "True when a noise the player made this tick (footsteps, floorboards) is at least "
         "hearingThreshold loud where the agent stands.",
         {"hearingThreshold", "perception: player noise"},
         [](AgentContext& c) {
             return c.body && c.perception && c.properties &&
                    c.perception->playerNoiseAt(c.body->position()) >=
                        c.properties->hearingThreshold &&
                    c.perception->playerNoiseAt(c.body->position()) > 0.0f;
         }});
    library.addSense({"SenseFellowAgents",
                      "True when another agent within fellowRadius is alarmed or down: in "
                      "StateAlert, StateTimedAlert, StateHunt, "
                      "StateFight, StateFlee, StateFaint or StateDead (the thesis's listing 6, "
                      "asking the AIManager).",
                      {"fellowRadius", "AIManager: agents and their states"},
                      [](AgentContext& c) {
                          if (!c.fellows || !c.body || !c.properties) return false;
                          static const std::array<std::string_view, 7> tense{
                              "StateAlert", "StateTimedAlert", "StateHunt", "StateFight",
                              "StateFlee",  "StateFaint",      "StateDead"};
                          bool found = false;
                          glm::vec3 here = c.body->position();
                          float radius = c.properties->fellowRadius;
                          c.fellows->forEachAgent([&](const FellowInfo& fellow) {
                              if (found || fellow.isPlayer || fellow.identity == c.identity) return;
                              bool alarmed = false;
                              for (std::string_view state : tense)
                                  alarmed = alarmed || fellow.state == state;
                              if (alarmed && glm::distance(here, fellow.position) <= radius)
                                  found = true;
                          });
                          return found;
                      }});
    library.addSense({"SensePlayerNear",
                      "True when the player is within nearDistance.",
                      {"nearDistance", "player: position"},
                      [](AgentContext& c) {
                          return haveBodyAndPlayer(c) &&
                                 distanceToPlayer(c) <= c.properties->nearDistance;
                      }});
    library.addSense({"SensePlayerFar",
                      "True when the player is farther than farDistance.",
                      {"farDistance", "player: position"},
                      [](AgentContext& c) {
                          return haveBodyAndPlayer(c) &&
                                 distanceToPlayer(c) > c.properties->farDistance;
                      }});
    library.addSense({"SenseTimedAlertTooLong",
                      "True when the agent has been in its current state (StateTimedAlert) for "
                      "timedAlertDuration.",
                      {"timedAlertDuration", "time in state"},
                      [](AgentContext& c) {
                          return c.properties &&
                                 c.timeInState >= double(c.properties->timedAlertDuration);
                      }});
    library.addSense({"SenseAgentAstray",
                      "True when the agent is farther than astrayThreshold from where it started "
                      "(guards give up "
                      "a chase rather than run into walls).",
                      {"astrayThreshold", "agent: position, home"},
                      [](AgentContext& c) {
                          return c.body && c.properties &&
                                 glm::distance(c.body->position(), c.body->homePosition()) >
                                     c.properties->astrayThreshold;
                      }});
    library.addSense({"SenseAgentLowHealth",
                      "True when the agent's health is at or below lowHealthLevel.",
                      {"lowHealthLevel", "agent: health"},
                      [](AgentContext& c) {
                          return c.body && c.properties &&
                                 c.body->health() <= c.properties->lowHealthLevel;
                      }});
    library.addSense({"SenseAgentZeroHealth",
                      "True when the agent's health is zero or less.",
                      {"agent: health"},
                      [](AgentContext& c) { return c.body && c.body->health() <= 0.0f; }});
    library.addSense({"SensePlayerIdle",
                      "True when the player neither moves nor attacks.",
                      {"player: idle"},
                      [](AgentContext& c) { return c.player && c.player->idle(); }});
    library.addSense({"SenseInPlayerRange",
                      "True when the agent is within the reach of the player's weapon.",
                      {"player: position, attack range"},
                      [](AgentContext& c) {
                          return haveBodyAndPlayer(c) &&
                                 distanceToPlayer(c) <= c.player->attackRange();
                      }});
    library.addSense({"SensePlayerFacingAgent",
                      "True when the player faces the agent (within 45° of the direction to it).",
                      {"player: position, facing"},
                      [](AgentContext& c) {
                          return haveBodyAndPlayer(c) &&
                                 withinAngle(c.player->forward(),
                                             c.body->position() - c.player->position(),
                                             kPlayerFacingHalfAngle);
                      }});
    library.addSense({"SensePriAttacked",
                      "True when the player's primary (cutting) attack can hit the agent: the "
                      "player is attacking, "
                      "SensePlayerFacingAgent and SenseInPlayerRange.",
                      {"player: primary attack", "SensePlayerFacingAgent", "SenseInPlayerRange"},
                      [](AgentContext& c) {
                          return c.player && c.player->primaryAttacking() && c.sense &&
                                 c.sense("SensePlayerFacingAgent") && c.sense("SenseInPlayerRange");
                      }});
    library.addSense({"SenseSecAttacked",
                      "True when the player's secondary (stunning) attack reaches the agent: the "
                      "player is in it "
                      "and SenseInPlayerRange.",
                      {"player: secondary attack", "SenseInPlayerRange"},
                      [](AgentContext& c) {
                          return c.player && c.player->secondaryAttacking() && c.sense &&
                                 c.sense("SenseInPlayerRange");
                      }});
    library.addSense({"SenseAgentThreatened",
                      "True when something hurt the agent since the last tick, or the player's "
                      "primary attack is "
                      "about to reach it (SensePriAttacked): the moment to block.",
                      {"agent: threatened", "SensePriAttacked"},
                      [](AgentContext& c) {
                          return (c.body && c.body->threatened()) ||
                                 (c.sense && c.sense("SensePriAttacked"));
                      }});
    library.addSense({"SenseObstacle",
                      "True when an obstacle is just ahead of where the agent faces (1.5 m).",
                      {"agent: position, facing", "navigation: obstacles"},
                      [](AgentContext& c) {
                          return c.body && c.navigation &&
                                 c.navigation->obstacleAhead(c.body->position(), c.body->forward(),
                                                             kObstacleLookAhead);
                      }});
    library.addSense({"SenseAttackDone",
                      "True when the agent's attack (StateAttack) has finished.",
                      {"agent: attack animation"},
                      [](AgentContext& c) { return c.body && c.body->attackDone(); }});
    library.addSense({"SensePounced",
                      "True when the player pounces on the agent (the sneak kill).",
                      {"player: pounce"},
                      [](AgentContext& c) {
                          return c.body && c.player && c.player->pouncing(c.body->position());
                      }});
    library.addSense(
        {"SenseFaintTooLong",
         "True when the agent has been in its current state (StateFaint) for faintDuration.",
         {"faintDuration", "time in state"},
         [](AgentContext& c) {
             return c.properties && c.timeInState >= double(c.properties->faintDuration);
         }});
}

void addStates(Library& library) {
    library.addState(
        {"StateGlobal",
         "Executed alongside the current state every tick; its entry is walked after the current "
         "state's. No effects of its own.",
         {},
         nullptr,
         nullptr,
         nullptr});
    library.addState({"StateIdle",
                      "Stands still where it is (a guard on watch).",
                      {},
                      [](AgentContext& c) {
                          if (c.body) {
                              c.body->stopAnimations();
                              c.body->stop();
                          }
                      },
                      nullptr,
                      nullptr});
    library.addState({"StatePatrol",
                      "Walks its patrol route (PatrolRoute component).",
                      {"PatrolRoute"},
                      [](AgentContext& c) {
                          if (c.body) c.body->stopAnimations();
                      },
                      [](AgentContext& c) {
                          if (c.body) c.body->followPatrolRoute();
                      },
                      [](AgentContext& c) {
                          if (c.body) c.body->stop();
                      }});
    library.addState(
        {"StateTimedAlert",
         "Suspicious: stops, says so, and looks towards the player for timedAlertDuration "
         "(SenseTimedAlertTooLong ends it).",
         {"timedAlertDuration", "player: position"},
         [](AgentContext& c) {
             if (c.body) {
                 c.body->stopAnimations();
                 c.body->stop();
             }
             speakLine(c, "suspicious");
             if (c.services) c.services->requestMusicLayer("suspense", true);
         },
         [](AgentContext& c) {
             if (c.body && c.player) c.body->turnTowards(c.player->position());
         },
         [](AgentContext& c) {
             if (c.services) c.services->requestMusicLayer("suspense", false);
         }});
    library.addState(
        {"StateAlert",
         "Alerted (listings 8-10): on entering stops every animation, raises the fight stance, "
         "speaks "
         "a vocal line with its subtitle, asks the music for the tension layer and counts an "
         "alerted "
         "guard for the score; each tick turns in place to face the player; on leaving lowers the "
         "stance and releases the tension layer.",
         {"player: position"},
         [](AgentContext& c) {
             if (c.body) {
                 c.body->stopAnimations();
                 c.body->setFightStance(true);
             }
             speakLine(c, "alert");
             if (c.services) {
                 c.services->requestMusicLayer("tension", true);
                 c.services->countAlertedAgent();
             }
         },
         [](AgentContext& c) {
             if (c.body && c.player) c.body->turnTowards(c.player->position());
         },
         [](AgentContext& c) {
             if (c.body) c.body->setFightStance(false);
             if (c.services) c.services->requestMusicLayer("tension", false);
         }});
    library.addState({"StateHunt",
                      "Runs after the player.",
                      {"player: position"},
                      [](AgentContext& c) { speakLine(c, "hunt"); },
                      [](AgentContext& c) {
                          if (c.body && c.player) c.body->moveTowards(c.player->position(), true);
                      },
                      [](AgentContext& c) {
                          if (c.body) c.body->stop();
                      }});
    library.addState({"StateFight",
                      "Faces the player in the fight stance, closing to nearDistance.",
                      {"nearDistance", "player: position"},
                      [](AgentContext& c) {
                          if (c.body) c.body->setFightStance(true);
                      },
                      [](AgentContext& c) {
                          if (!c.body || !c.player || !c.properties) return;
                          c.body->turnTowards(c.player->position());
                          if (glm::distance(c.body->position(), c.player->position()) >
                              c.properties->nearDistance)
                              c.body->moveTowards(c.player->position(), false);
                          else
                              c.body->stop();
                      },
                      [](AgentContext& c) {
                          if (c.body) c.body->setFightStance(false);
                      }});
    library.addState({"StateFlee",
                      "Runs away from the player, crying out.",
                      {"player: position"},
                      [](AgentContext& c) {
                          if (c.body) c.body->stopAnimations();
                          speakLine(c, "flee");
                      },
                      [](AgentContext& c) {
                          if (c.body && c.player) c.body->moveAwayFrom(c.player->position());
                      },
                      [](AgentContext& c) {
                          if (c.body) c.body->stop();
                      }});
    library.addState({"StateAttack",
                      "Swings at the player once (SenseAttackDone ends it).",
                      {"player: position"},
                      [](AgentContext& c) {
                          if (c.body) {
                              if (c.player) c.body->turnTowards(c.player->position());
                              c.body->startAttack();
                          }
                      },
                      nullptr,
                      nullptr});
    library.addState({"StateBlock",
                      "Holds its weapon up against the player's attack.",
                      {},
                      [](AgentContext& c) {
                          if (c.body) c.body->setBlocking(true);
                      },
                      nullptr,
                      [](AgentContext& c) {
                          if (c.body) c.body->setBlocking(false);
                      }});
    library.addState({"StateRecoil",
                      "Staggers back from a hit.",
                      {},
                      [](AgentContext& c) {
                          if (c.body) {
                              c.body->stopAnimations();
                              c.body->playAnimation("recoil");
                          }
                      },
                      nullptr,
                      nullptr});
    library.addState({"StateFaint",
                      "Knocked out by the secondary attack for faintDuration, then gets up.",
                      {"faintDuration"},
                      [](AgentContext& c) {
                          if (c.body) {
                              c.body->stopAnimations();
                              c.body->playAnimation("faint");
                          }
                          if (c.services) c.services->countKnockedOutAgent();
                      },
                      nullptr,
                      [](AgentContext& c) {
                          if (c.body) c.body->playAnimation("getup");
                      }});
    library.addState({"StateDead",
                      "Plays the dying animation and turns the agent's components off.",
                      {},
                      [](AgentContext& c) {
                          if (c.body) {
                              c.body->stopAnimations();
                              c.body->playAnimation("die");
                              c.body->disable();
                          }
                          if (c.services) c.services->countKilledAgent();
                      },
                      nullptr,
                      nullptr});
    library.addState(
        {"StateGotCut",
         "Cut by the player's sword: stops everything; the cutting work splits the mesh.",
         {},
         [](AgentContext& c) {
             if (c.body) {
                 c.body->stopAnimations();
                 c.body->playAnimation("cut");
                 c.body->disable();
             }
             if (c.services) c.services->countKilledAgent();
         },
         nullptr,
         nullptr});
}

} // namespace

void registerBuiltinLibrary(Library& library) {
    addSenses(library);
    addStates(library);
}

} // namespace kage::ai
