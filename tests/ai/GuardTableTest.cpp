// The shipped guard table (thesis table 5.2) against scenario traces.
#include "AiTestSupport.h"

#include <gtest/gtest.h>

using namespace kage::ai;
using namespace kage::ai::test;

namespace {

std::string guardPath() {
    return sourceDir() + "/packages/Base/behaviours/Guard.ssmap";
}

std::string states(const std::string& trace, const std::string& defaultState = "") {
    RunResult result = runTable(guardPath(), trace, TraceFormat::Csv, defaultState);
    EXPECT_TRUE(result.ok) << result.diagnostics.toString();
    return result.output;
}

} // namespace

TEST(GuardTable, HearsAFootstepThenTimesOutBackToDefault) {
    std::string trace = "SenseHearPlayer,SenseTimedAlertTooLong\n0,0\n1,0\n0,0\n0,0\n0,1\n0,0\n";
    EXPECT_EQ(states(trace),
              "tick,state\n1,StatePatrol\n2,StateTimedAlert\n3,StateTimedAlert\n4,StateTimedAlert\n"
              "5,StatePatrol\n6,StatePatrol\n");
    // An idle guard goes back to standing watch.
    EXPECT_EQ(states(trace, "StateIdle"),
              "tick,state\n1,StateIdle\n2,StateTimedAlert\n3,StateTimedAlert\n"
              "4,StateTimedAlert\n5,StateIdle\n6,StateIdle\n");
}

TEST(GuardTable, SeesThePlayerAlertHuntFight) {
    std::string trace = "SenseSeePlayer,SensePlayerNear\n1,0\n1,0\n1,0\n1,1\n1,1\n";
    EXPECT_EQ(states(trace),
              "tick,state\n1,StateAlert\n2,StateHunt\n3,StateHunt\n4,StateFight\n5,StateFight\n");
}

TEST(GuardTable, LowHealthFleesThenObstacleSwitchesToTheDesperateTable) {
    std::string header =
        "SenseSeePlayer,SensePlayerNear,SenseAgentLowHealth,SenseObstacle,SensePlayerFacingAgent\n";
    std::string trace = header + "1,0,0,0,1\n"  // Patrol → Alert
                                 "1,0,0,0,1\n"  // Alert → Hunt
                                 "1,1,0,0,1\n"  // Hunt → Fight
                                 "1,1,1,0,1\n"  // Fight → Flee
                                 "0,0,1,1,1\n"  // Flee → desperate table: StateAlert
                                 "0,1,1,1,1\n"  // faced: stays on guard
                                 "0,1,1,0,0\n"  // the player turns away: fights
                                 "0,1,1,0,0\n"; // near: attacks
    EXPECT_EQ(states(trace),
              "tick,state\n1,StateAlert\n2,StateHunt\n3,StateFight\n4,StateFlee\n5,StateAlert\n"
              "6,StateAlert\n7,StateFight\n8,StateAttack\n");
    RunResult json = runTable(guardPath(), trace, TraceFormat::Jsonl);
    ASSERT_TRUE(json.ok);
    EXPECT_NE(
        json.output.find(
            "{\"tick\":5,\"from\":\"StateFlee\",\"to\":\"StateAlert\",\"table\":\"GuardDesperate\","
            "\"entry\":\"StateFlee\",\"sense\":\"SenseObstacle\"}"),
        std::string::npos)
        << json.output;
}

TEST(GuardTable, GlobalEntryWinsOverNothingInDeadStates) {
    // Pounced while patrolling: cut; nothing leaves StateGotCut.
    EXPECT_EQ(states("SensePounced,SenseSeePlayer\n1,0\n0,1\n"),
              "tick,state\n1,StateGotCut\n2,StateGotCut\n");
    // Primary attack: recoil, then (Default) fight.
    EXPECT_EQ(states("SensePriAttacked\n1\n0\n"), "tick,state\n1,StateRecoil\n2,StateFight\n");
}

TEST(GuardTable, PlayerDeadWhilePatrollingStopsTheRestOfTheEntry) {
    EXPECT_EQ(states("SensePlayerDead,SenseSeePlayer\n1,1\n"), "tick,state\n1,StatePatrol\n");
}
