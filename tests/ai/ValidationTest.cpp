// Static validation findings on purpose-built bad tables, and the shipped tables clean.
#include "AiTestSupport.h"

#include <gtest/gtest.h>

using namespace kage::ai;
using namespace kage::ai::test;
using kage::core::Diagnostic;
using kage::core::Diagnostics;
using kage::core::Severity;

namespace {

Diagnostics check(const TableFolder& folder, const std::string& name, const std::string& text) {
    Diagnostics diagnostics;
    checkTableFile(folder.write(name, text), diagnostics);
    return diagnostics;
}

/** The first finding whose message contains `needle`, or null. */
const Diagnostic* finding(const Diagnostics& diagnostics, const std::string& needle) {
    for (const Diagnostic& d : diagnostics.items())
        if (d.message.find(needle) != std::string::npos) return &d;
    return nullptr;
}

} // namespace

TEST(Validation, ShippedTablesHaveNoErrorsOrWarnings) {
    for (const char* name : {"Guard", "GuardDesperate", "Player"}) {
        Diagnostics diagnostics;
        checkTableFile(sourceDir() + "/packages/Base/behaviours/" + name + ".ssmap", diagnostics);
        EXPECT_EQ(diagnostics.errorCount(), 0) << name << "\n" << diagnostics.toString();
        EXPECT_EQ(diagnostics.warningCount(), 0) << name << "\n" << diagnostics.toString();
    }
}

TEST(Validation, UnknownSenseIsALocatedErrorWithDidYouMean) {
    TableFolder folder;
    Diagnostics d = check(folder, "t.ssmap",
                          ssmap("defaults=\"StateIdle\"",
                                "<state name=\"StateIdle\">\n"
                                "    <pair sense=\"SenseSeePlayr\" react=\"StateAlert\"/>\n"
                                "    <pair sense=\"not_SenseHearPlayr\" react=\"StateAlert\"/>\n"
                                "</state>\n"));
    const Diagnostic* unknown = finding(d, "unknown sense `SenseSeePlayr`");
    ASSERT_TRUE(unknown) << d.toString();
    EXPECT_EQ(unknown->severity, Severity::Error);
    EXPECT_NE(unknown->message.find("did you mean `SenseSeePlayer`"), std::string::npos);
    EXPECT_EQ(unknown->location.line, 4);
    EXPECT_EQ(unknown->location.column, 11);
    const Diagnostic* negated = finding(d, "unknown sense `not_SenseHearPlayr`");
    ASSERT_TRUE(negated) << d.toString();
    EXPECT_NE(negated->message.find("did you mean `not_SenseHearPlayer`"), std::string::npos);
}

TEST(Validation, UnknownStatesInEntriesReactionsAndDefaults) {
    TableFolder folder;
    Diagnostics d = check(
        folder, "t.ssmap",
        ssmap(
            "defaults=\"StatePatroll\"",
            "<state name=\"StateIdel\"><pair sense=\"Default\" react=\"StateAlret\"/></state>\n"));
    EXPECT_TRUE(finding(d, "unknown state `StateIdel` — did you mean `StateIdle`?"))
        << d.toString();
    EXPECT_TRUE(finding(d, "unknown state `StateAlret` — did you mean `StateAlert`?"))
        << d.toString();
    EXPECT_TRUE(finding(d, "unknown default state `StatePatroll` — did you mean `StatePatrol`?"))
        << d.toString();
    EXPECT_EQ(d.errorCount(), 3);
}

TEST(Validation, PairAfterDefaultCanNeverFire) {
    TableFolder folder;
    Diagnostics d = check(folder, "t.ssmap",
                          ssmap("defaults=\"StateRecoil\"",
                                "<state name=\"StateRecoil\">\n"
                                "<pair sense=\"Default\" react=\"StateFight\"/>\n"
                                "<pair sense=\"SenseSecAttacked\" react=\"StateFaint\"/>\n"
                                "</state>\n<state name=\"StateFight\"/>\n"));
    const Diagnostic* dead = finding(d, "can never fire");
    ASSERT_TRUE(dead) << d.toString();
    EXPECT_EQ(dead->severity, Severity::Warning);
    EXPECT_EQ(dead->location.line, 5);
    EXPECT_EQ(d.errorCount(), 0);
}

TEST(Validation, UnreachableStatesAreWarnedOrNotedWithoutDefaults) {
    TableFolder folder;
    std::string body =
        "<state name=\"StateIdle\"><pair sense=\"SenseSeePlayer\" react=\"StateAlert\"/></state>\n"
        "<state name=\"StateAlert\"/>\n"
        "<state name=\"StateFlee\"><pair sense=\"SensePlayerFar\" react=\"StateIdle\"/></state>\n";
    Diagnostics withDefaults = check(folder, "a.ssmap", ssmap("defaults=\"StateIdle\"", body));
    const Diagnostic* unreachable = finding(withDefaults, "`StateFlee` is unreachable");
    ASSERT_TRUE(unreachable) << withDefaults.toString();
    EXPECT_EQ(unreachable->severity, Severity::Warning);
    EXPECT_EQ(unreachable->location.line, 5);
    EXPECT_FALSE(finding(withDefaults, "`StateAlert` is unreachable"));
    Diagnostics without = check(folder, "b.ssmap", ssmap("", body));
    EXPECT_EQ(without.warningCount(), 0) << without.toString();
    const Diagnostic* note = finding(without, "declares no `defaults`");
    ASSERT_TRUE(note);
    EXPECT_EQ(note->severity, Severity::Note);
}

TEST(Validation, GlobalTargetsAreReachable) {
    TableFolder folder;
    Diagnostics d = check(
        folder, "t.ssmap",
        ssmap(
            "defaults=\"StateIdle\"",
            "<state name=\"StateIdle\"/>\n<state name=\"StateDead\"/>\n"
            "<state name=\"StateGlobal\"><pair sense=\"SenseAgentZeroHealth\" react=\"StateDead\"/>"
            "</state>\n"));
    EXPECT_TRUE(d.empty()) << d.toString();
}

TEST(Validation, StatePreviousWhereNoHistoryCanExist) {
    TableFolder folder;
    Diagnostics d = check(
        folder, "t.ssmap",
        ssmap("defaults=\"StateIdle\"",
              "<state name=\"StateIdle\"><pair sense=\"SenseHearPlayer\" react=\"StatePrevious\"/>"
              "</state>\n"));
    const Diagnostic* previous = finding(d, "`StatePrevious` can never do anything here");
    ASSERT_TRUE(previous) << d.toString();
    EXPECT_EQ(previous->severity, Severity::Warning);
    // Once the state can be entered by a transition, there is history.
    Diagnostics ok = check(
        folder, "u.ssmap",
        ssmap("defaults=\"StateIdle\"",
              "<state name=\"StateIdle\"><pair sense=\"SenseSeePlayer\" "
              "react=\"StateAlert\"/></state>\n"
              "<state name=\"StateAlert\"><pair sense=\"SenseHearPlayer\" react=\"StatePrevious\"/>"
              "</state>\n"));
    EXPECT_FALSE(finding(ok, "StatePrevious")) << ok.toString();
}

TEST(Validation, MissingSwitchTargetAndTargetWithoutDefaultsAreErrors) {
    TableFolder folder;
    Diagnostics d = check(
        folder, "t.ssmap",
        ssmap("defaults=\"StateFlee\"",
              "<state name=\"StateFlee\"><pair sense=\"SenseObstacle\" react=\"StateDesperateSM\"/>"
              "</state>\n<state name=\"StateDesperateSM\" table=\"NoSuchTable\"/>\n"));
    const Diagnostic* missing = finding(d, "names table `NoSuchTable`, which cannot be found");
    ASSERT_TRUE(missing) << d.toString();
    EXPECT_EQ(missing->severity, Severity::Error);
    EXPECT_EQ(missing->location.line, 4);
    folder.write("Bare.ssmap", ssmap("", "<state name=\"StateAlert\"/>\n"));
    Diagnostics bare = check(
        folder, "u.ssmap",
        ssmap("defaults=\"StateFlee\"",
              "<state name=\"StateFlee\"><pair sense=\"SenseObstacle\" react=\"StateBareSM\"/>"
              "</state>\n<state name=\"StateBareSM\" table=\"Bare\"/>\n"));
    EXPECT_TRUE(finding(bare, "declares no `defaults`")) << bare.toString();
    EXPECT_TRUE(bare.hasErrors());
}

TEST(Validation, DuplicateEntriesAreErrors) {
    TableFolder folder;
    Diagnostics d = check(folder, "t.ssmap",
                          ssmap("defaults=\"StateIdle\"",
                                "<state name=\"StateIdle\"/>\n<state name=\"StateIdle\"/>\n"));
    const Diagnostic* duplicate = finding(d, "duplicate entry `StateIdle`");
    ASSERT_TRUE(duplicate) << d.toString();
    EXPECT_EQ(duplicate->severity, Severity::Error);
    EXPECT_EQ(duplicate->location.line, 4);
}

TEST(Validation, ReservedWordsAndStateGlobalAsReaction) {
    TableFolder folder;
    Diagnostics d = check(
        folder, "t.ssmap",
        ssmap("defaults=\"StateIdle\"",
              "<state name=\"StateIdle\"><pair sense=\"Default\" react=\"StateGlobal\"/></state>\n"
              "<state name=\"DoNothing\"/>\n"));
    EXPECT_TRUE(finding(d, "an agent cannot go to it")) << d.toString();
    EXPECT_TRUE(finding(d, "is a reaction, not a state")) << d.toString();
}

TEST(Validation, StructureErrorsAreLocatedWithDidYouMean) {
    TableFolder folder;
    Diagnostics d = check(
        folder, "t.ssmap",
        ssmap("defaults=\"StateIdle\"",
              "<state name=\"StateIdle\"><pair sens=\"Default\" react=\"StateAlert\"/></state>\n"
              "<stat name=\"StateAlert\"/>\n"));
    const Diagnostic* attribute = finding(d, "no attribute `sens` — did you mean `sense`?");
    ASSERT_TRUE(attribute) << d.toString();
    EXPECT_EQ(attribute->location.line, 3);
    EXPECT_GT(attribute->location.column, 1);
    EXPECT_TRUE(finding(d, "not <stat> — did you mean `state`?")) << d.toString();
    for (const Diagnostic& item : d.items())
        EXPECT_GT(item.location.line, 0) << item.toString();
}
