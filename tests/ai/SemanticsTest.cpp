// Each rule of the think-tick semantics (docs/behaviour.md, "Semantics"), isolated by a table
// and a trace built for it.
#include "AiTestSupport.h"

#include "runtime/ai/StateMachine.h"

#include <gtest/gtest.h>

using namespace kage::ai;
using namespace kage::ai::test;

namespace {

std::string csv(const std::string& path, const std::string& trace,
                const std::string& defaultState = "") {
    RunResult result = runTable(path, trace, TraceFormat::Csv, defaultState);
    EXPECT_TRUE(result.ok) << result.diagnostics.toString();
    return result.output;
}

std::string jsonl(const std::string& path, const std::string& trace,
                  const std::string& defaultState = "") {
    RunResult result = runTable(path, trace, TraceFormat::Jsonl, defaultState);
    EXPECT_TRUE(result.ok) << result.diagnostics.toString();
    return result.output;
}

/** Records Enter/Execute/Exit calls as "enter StateX" lines. */
class Recorder : public StateHooks {
public:
    explicit Recorder(const TableSet& tables) : m_tables(tables) {}
    std::vector<std::string> calls;
    void enter(int state, int) override { calls.push_back("enter " + m_tables.stateName(state)); }
    void execute(int state) override { calls.push_back("execute " + m_tables.stateName(state)); }
    void exit(int state, int) override { calls.push_back("exit " + m_tables.stateName(state)); }

private:
    const TableSet& m_tables;
};

} // namespace

TEST(Semantics, FirstTruePairInFileOrderFiresAndEndsTheEntry) {
    TableFolder folder;
    std::string table =
        folder.write("t.ssmap", ssmap("defaults=\"StateIdle\"",
                                      "<state name=\"StateIdle\">"
                                      "<pair sense=\"SenseHearPlayer\" react=\"StateTimedAlert\"/>"
                                      "<pair sense=\"SenseSeePlayer\" react=\"StateAlert\"/>"
                                      "</state>"));
    // Both senses true: the first pair in file order wins.
    EXPECT_EQ(csv(table, "SenseSeePlayer,SenseHearPlayer\n1,1\n"),
              "tick,state\n1,StateTimedAlert\n");
    EXPECT_EQ(csv(table, "SenseSeePlayer,SenseHearPlayer\n1,0\n"), "tick,state\n1,StateAlert\n");
    EXPECT_EQ(csv(table, "SenseSeePlayer,SenseHearPlayer\n0,0\n"), "tick,state\n1,StateIdle\n");
}

TEST(Semantics, NoCascadeAnEnteredStateWaitsForTheNextTick) {
    TableFolder folder;
    std::string body =
        "<state name=\"StateIdle\"><pair sense=\"SenseSeePlayer\" react=\"StateAlert\"/></state>"
        "<state name=\"StateAlert\"><pair sense=\"SenseSeePlayer\" react=\"StateHunt\"/></state>"
        "<state name=\"StateHunt\"><pair sense=\"SenseSeePlayer\" react=\"StateFight\"/></state>";
    std::string table = folder.write("t.ssmap", ssmap("defaults=\"StateIdle\"", body));
    EXPECT_EQ(csv(table, "SenseSeePlayer\n1\n1\n1\n1\n"),
              "tick,state\n1,StateAlert\n2,StateHunt\n3,StateFight\n4,StateFight\n");
}

TEST(Semantics, OrderOfEntriesInTheFileNeverChangesBehaviour) {
    TableFolder folder;
    std::string idle =
        "<state name=\"StateIdle\"><pair sense=\"SenseSeePlayer\" react=\"StateAlert\"/></state>";
    std::string alert =
        "<state name=\"StateAlert\"><pair sense=\"SenseSeePlayer\" react=\"StateHunt\"/>"
        "<pair sense=\"Default\" react=\"StateIdle\"/></state>";
    std::string global = "<state name=\"StateGlobal\"><pair sense=\"SenseAgentZeroHealth\" "
                         "react=\"StateDead\"/></state>";
    std::string forward =
        folder.write("a.ssmap", ssmap("defaults=\"StateIdle\"", idle + alert + global));
    std::string backward =
        folder.write("b.ssmap", ssmap("defaults=\"StateIdle\"", global + alert + idle));
    std::string trace = "SenseSeePlayer,SenseAgentZeroHealth\n1,0\n1,0\n0,0\n1,0\n0,0\n1,1\n";
    EXPECT_EQ(csv(forward, trace), csv(backward, trace));
    EXPECT_EQ(csv(forward, trace),
              "tick,state\n1,StateAlert\n2,StateHunt\n3,StateHunt\n4,StateHunt\n5,StateHunt\n"
              "6,StateDead\n");
}

TEST(Semantics, GlobalEntryIsWalkedAfterTheCurrentOneAndBothCanFire) {
    TableFolder folder;
    std::string table = folder.write(
        "t.ssmap",
        ssmap(
            "defaults=\"StatePatrol\"",
            "<state name=\"StatePatrol\"><pair sense=\"SenseSeePlayer\" "
            "react=\"StateAlert\"/></state>"
            "<state name=\"StateGlobal\"><pair sense=\"SenseAgentZeroHealth\" react=\"StateDead\"/>"
            "</state>"));
    EXPECT_EQ(jsonl(table, "SenseSeePlayer,SenseAgentZeroHealth\n1,1\n"),
              "{\"tick\":1,\"from\":\"StatePatrol\",\"to\":\"StateAlert\",\"table\":\"t\","
              "\"entry\":\"StatePatrol\","
              "\"sense\":\"SenseSeePlayer\"}\n"
              "{\"tick\":1,\"from\":\"StateAlert\",\"to\":\"StateDead\",\"table\":\"t\",\"entry\":"
              "\"StateGlobal\","
              "\"sense\":\"SenseAgentZeroHealth\"}\n");
}

TEST(Semantics, GlobalEntryRunsInEveryStateEvenWithoutAnEntry) {
    TableFolder folder;
    std::string table = folder.write(
        "t.ssmap", ssmap("defaults=\"StateIdle\"",
                         "<state name=\"StateGlobal\">"
                         "<pair sense=\"SenseSecAttacked\" react=\"StateFaint\"/></state>"));
    EXPECT_EQ(csv(table, "SenseSecAttacked\n0\n1\n"), "tick,state\n1,StateIdle\n2,StateFaint\n");
}

TEST(Semantics, ReactionToTheCurrentStateDoesNothing) {
    TableFolder folder;
    std::string table = folder.write(
        "t.ssmap",
        ssmap(
            "defaults=\"StateIdle\"",
            "<state name=\"StateIdle\"><pair sense=\"SenseSeePlayer\" "
            "react=\"StateAlert\"/></state>"
            "<state name=\"StateAlert\"><pair sense=\"SenseSeePlayer\" react=\"StateAlert\"/>"
            "<pair sense=\"SenseSeePlayer\" react=\"StateHunt\"/></state>"
            "<state name=\"StateGlobal\"><pair sense=\"SenseHearPlayer\" react=\"StatePrevious\"/>"
            "</state>"));
    // Tick 2: Alert → Alert fires (ends the entry, no transition, so the Hunt pair is not reached).
    std::string out = jsonl(table, "SenseSeePlayer\n1\n1\n");
    EXPECT_EQ(out, "{\"tick\":1,\"from\":\"StateIdle\",\"to\":\"StateAlert\",\"table\":\"t\","
                   "\"entry\":\"StateIdle\","
                   "\"sense\":\"SenseSeePlayer\"}\n");
    // Enter/Exit are not called for a reaction to the current state.
    kage::core::Diagnostics diagnostics;
    TableCatalog catalog;
    auto tables = TableSet::compile(table, catalog, Library::builtin(), diagnostics);
    ASSERT_TRUE(tables);
    StateMachine machine(*tables, 0, tables->table(0).startState,
                         Library::builtin().stateIndex("StateGlobal"));
    Recorder recorder(*tables);
    machine.start(&recorder);
    auto all = [](int) { return true; };
    const int see = tables->senseSlot("SenseSeePlayer");
    machine.think([&](int slot) { return slot == see; }, &recorder); // Idle → Alert
    recorder.calls.clear();
    machine.think(all, &recorder); // Alert → Alert: nothing; then global StatePrevious → Idle
    EXPECT_EQ(recorder.calls, (std::vector<std::string>{"execute StateAlert", "execute StateGlobal",
                                                        "exit StateAlert", "enter StateIdle"}));
}

TEST(Semantics, ExecuteCurrentThenGlobalThenExitAndEnterOnTransition) {
    TableFolder folder;
    std::string table =
        folder.write("t.ssmap", ssmap("defaults=\"StatePatrol\"",
                                      "<state name=\"StatePatrol\"><pair sense=\"SenseSeePlayer\" "
                                      "react=\"StateAlert\"/></state>"));
    kage::core::Diagnostics diagnostics;
    TableCatalog catalog;
    auto tables = TableSet::compile(table, catalog, Library::builtin(), diagnostics);
    ASSERT_TRUE(tables) << diagnostics.toString();
    StateMachine machine(*tables, 0, tables->table(0).startState,
                         Library::builtin().stateIndex("StateGlobal"));
    Recorder recorder(*tables);
    machine.start(&recorder);
    EXPECT_EQ(recorder.calls,
              (std::vector<std::string>{"enter StatePatrol"})); // rule f: Enter once
    const int see = tables->senseSlot("SenseSeePlayer");
    machine.think([&](int slot) { return slot == see; }, &recorder);
    EXPECT_EQ(recorder.calls, (std::vector<std::string>{"enter StatePatrol", "execute StatePatrol",
                                                        "execute StateGlobal", "exit StatePatrol",
                                                        "enter StateAlert"}));
    EXPECT_EQ(tables->stateName(machine.previousState()), "StatePatrol");
    EXPECT_EQ(tables->stateName(machine.currentState()), "StateAlert");
}

TEST(Semantics, StatePreviousGoesBackAndDoesNothingWithoutHistory) {
    TableFolder folder;
    std::string table = folder.write(
        "t.ssmap",
        ssmap("defaults=\"StateIdle\"",
              "<state name=\"StateIdle\"><pair sense=\"SenseHearPlayer\" react=\"StatePrevious\"/>"
              "<pair sense=\"SenseSeePlayer\" react=\"StateAlert\"/></state>"
              "<state name=\"StateAlert\"><pair sense=\"SenseHearPlayer\" "
              "react=\"StatePrevious\"/></state>"));
    // Tick 1: no previous state: nothing happens, and the entry ends (SenseSeePlayer not reached).
    // Tick 2: Idle → Alert. Tick 3: back to Idle. Tick 4: previous is Alert now.
    EXPECT_EQ(csv(table, "SenseHearPlayer,SenseSeePlayer\n1,1\n0,1\n1,0\n1,0\n"),
              "tick,state\n1,StateIdle\n2,StateAlert\n3,StateIdle\n4,StateAlert\n");
    EXPECT_EQ(jsonl(table, "SenseHearPlayer,SenseSeePlayer\n0,1\n1,0\n"),
              "{\"tick\":1,\"from\":\"StateIdle\",\"to\":\"StateAlert\",\"table\":\"t\",\"entry\":"
              "\"StateIdle\","
              "\"sense\":\"SenseSeePlayer\"}\n"
              "{\"tick\":2,\"from\":\"StateAlert\",\"to\":\"StateIdle\",\"table\":\"t\",\"entry\":"
              "\"StateAlert\","
              "\"sense\":\"SenseHearPlayer\"}\n");
}

TEST(Semantics, StateDefaultGoesToTheAgentsDefaultState) {
    TableFolder folder;
    std::string table =
        folder.write("t.ssmap", ssmap("defaults=\"StatePatrol StateIdle\"",
                                      "<state name=\"StatePatrol\"><pair sense=\"SenseSeePlayer\" "
                                      "react=\"StateAlert\"/></state>"
                                      "<state name=\"StateIdle\"><pair sense=\"SenseSeePlayer\" "
                                      "react=\"StateAlert\"/></state>"
                                      "<state name=\"StateAlert\"><pair sense=\"SensePlayerDead\" "
                                      "react=\"StateDefault\"/></state>"));
    std::string trace = "SenseSeePlayer,SensePlayerDead\n1,0\n0,1\n";
    EXPECT_EQ(csv(table, trace), "tick,state\n1,StateAlert\n2,StatePatrol\n");
    EXPECT_EQ(csv(table, trace, "StateIdle"), "tick,state\n1,StateAlert\n2,StateIdle\n");
    // jsonl resolves StateDefault to the state reached.
    EXPECT_NE(jsonl(table, trace, "StateIdle").find("\"to\":\"StateIdle\""), std::string::npos);
}

TEST(Semantics, DoNothingEndsTheEntryWithoutAChange) {
    TableFolder folder;
    std::string table = folder.write(
        "t.ssmap",
        ssmap("defaults=\"StatePatrol\"",
              "<state name=\"StatePatrol\"><pair sense=\"SensePlayerDead\" react=\"DoNothing\"/>"
              "<pair sense=\"SenseSeePlayer\" react=\"StateAlert\"/></state>"));
    EXPECT_EQ(csv(table, "SensePlayerDead,SenseSeePlayer\n1,1\n0,1\n"),
              "tick,state\n1,StatePatrol\n2,StateAlert\n");
    EXPECT_EQ(jsonl(table, "SensePlayerDead,SenseSeePlayer\n1,1\n"), "");
}

TEST(Semantics, NegationAndDefault) {
    TableFolder folder;
    std::string table =
        folder.write("t.ssmap", ssmap("defaults=\"StateAlert\"",
                                      "<state name=\"StateAlert\"><pair "
                                      "sense=\"not_SenseSeePlayer\" react=\"StateTimedAlert\"/>"
                                      "</state>"
                                      "<state name=\"StateTimedAlert\"><pair sense=\"Default\" "
                                      "react=\"StateFight\"/></state>"));
    EXPECT_EQ(csv(table, "SenseSeePlayer\n1\n0\n1\n"),
              "tick,state\n1,StateAlert\n2,StateTimedAlert\n3,StateFight\n");
    // A sense absent from the trace is false, so its negation is true.
    EXPECT_EQ(csv(table, "SenseHearPlayer\n0\n"), "tick,state\n1,StateTimedAlert\n");
    EXPECT_NE(jsonl(table, "SenseSeePlayer\n0\n").find("\"sense\":\"not_SenseSeePlayer\""),
              std::string::npos);
}

TEST(Semantics, TableSwitchStartsTheOtherTableAndStateDefaultComesBack) {
    TableFolder folder;
    std::string guard =
        folder.write("Main.ssmap", ssmap("name=\"Main\" defaults=\"StatePatrol\"",
                                         "<state name=\"StatePatrol\"><pair "
                                         "sense=\"SenseSeePlayer\" react=\"StateFlee\"/></state>"
                                         "<state name=\"StateFlee\"><pair sense=\"SenseObstacle\" "
                                         "react=\"StateTrappedSM\"/></state>"
                                         "<state name=\"StateTrappedSM\" table=\"Trapped\"/>"));
    folder.write(
        "Trapped.ssmap",
        ssmap("name=\"Trapped\" defaults=\"StateAlert\"",
              "<state name=\"StateAlert\"><pair sense=\"SensePlayerDead\" react=\"StateDefault\"/>"
              "<pair sense=\"SenseHearPlayer\" react=\"StatePrevious\"/>"
              "<pair sense=\"not_SensePlayerFacingAgent\" react=\"StateFight\"/></state>"
              "<state name=\"StateFight\"><pair sense=\"SensePlayerFacingAgent\" "
              "react=\"StateAlert\"/></state>"));
    std::string header =
        "SenseSeePlayer,SenseObstacle,SensePlayerDead,SensePlayerFacingAgent,SenseHearPlayer\n";
    std::string trace =
        header + "1,0,0,1,0\n0,1,0,1,0\n0,0,0,1,0\n0,0,0,0,0\n0,0,0,1,0\n0,0,1,1,0\n";
    EXPECT_EQ(csv(guard, trace),
              "tick,state\n1,StateFlee\n2,StateAlert\n3,StateAlert\n4,StateFight\n5,StateAlert\n"
              "6,StatePatrol\n");
    std::string out = jsonl(guard, trace);
    EXPECT_NE(out.find("{\"tick\":2,\"from\":\"StateFlee\",\"to\":\"StateAlert\",\"table\":"
                       "\"Trapped\",\"entry\":"
                       "\"StateFlee\",\"sense\":\"SenseObstacle\"}"),
              std::string::npos)
        << out;
    EXPECT_NE(
        out.find("{\"tick\":6,\"from\":\"StateAlert\",\"to\":\"StatePatrol\",\"table\":\"Main\""),
        std::string::npos)
        << out;
    // Previous remembers its table: StatePrevious right after the switch goes back to StateFlee in
    // Main.
    std::string back = header + "1,0,0,1,0\n0,1,0,1,0\n0,0,0,1,1\n0,1,0,1,0\n";
    EXPECT_EQ(csv(guard, back),
              "tick,state\n1,StateFlee\n2,StateAlert\n3,StateFlee\n4,StateAlert\n");
    EXPECT_NE(
        jsonl(guard, back)
            .find("{\"tick\":3,\"from\":\"StateAlert\",\"to\":\"StateFlee\",\"table\":\"Main\""),
        std::string::npos);
}

TEST(Semantics, TableSwitchFilesCanBeGivenExplicitly) {
    TableFolder folder;
    std::string main =
        folder.write("Main.ssmap", ssmap("defaults=\"StateIdle\"",
                                         "<state name=\"StateIdle\"><pair sense=\"Default\" "
                                         "react=\"StateOtherSM\"/></state>"
                                         "<state name=\"StateOtherSM\" table=\"Elsewhere\"/>"));
    std::filesystem::create_directories(folder.path() + "/sub");
    std::string other =
        folder.write("sub/x.ssmap", ssmap("name=\"Elsewhere\" defaults=\"StateHunt\"", ""));
    RunResult missing = runTable(main, "SenseSeePlayer\n0\n", TraceFormat::Csv);
    EXPECT_FALSE(missing.ok);
    EXPECT_NE(missing.diagnostics.toString().find("Elsewhere"), std::string::npos);
    RunResult found =
        runTable(main, "SenseSeePlayer\n0\n", TraceFormat::Csv, "", {{"Elsewhere", other}});
    ASSERT_TRUE(found.ok) << found.diagnostics.toString();
    EXPECT_EQ(found.output, "tick,state\n1,StateHunt\n");
}

TEST(Semantics, WorkedExampleOfTable52PatrolSeesPlayerAlertThenHunt) {
    std::string guard = sourceDir() + "/packages/Base/behaviours/Guard.ssmap";
    EXPECT_EQ(csv(guard, "SenseSeePlayer\n1\n1\n"), "tick,state\n1,StateAlert\n2,StateHunt\n");
}
