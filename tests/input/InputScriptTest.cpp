// gameplay::InputScript: the tick an event applies at (exact from the decimal written), the
// issue's example, and every error located with its line and column.

#include "InputTree.h"

#include "runtime/gameplay/InputMap.h"
#include "runtime/gameplay/InputScript.h"

#include <gtest/gtest.h>

using namespace kage;

namespace {

gameplay::InputMap testMap() {
    core::Diagnostics d;
    auto map = gameplay::loadInputMapText(test::testInputMap(), "test.kinputmap", d);
    EXPECT_TRUE(map) << d.toString();
    return map.value_or(gameplay::InputMap{});
}

std::optional<gameplay::InputScript> load(const std::string& body, core::Diagnostics& d,
                                          double rate = 60) {
    static const gameplay::InputMap map = testMap();
    return gameplay::loadInputScriptText(body, "walk.kinput", &map, rate, d);
}

std::string first(const core::Diagnostics& d) {
    return d.items().empty() ? "" : d.items().front().toString();
}

} // namespace

TEST(InputScript, AnEventAppliesAtTheFirstTickAtOrAfterItsTime) {
    using gameplay::firstTickAtOrAfter;
    EXPECT_EQ(firstTickAtOrAfter("0", 60), 0);
    EXPECT_EQ(firstTickAtOrAfter("0.5", 60), 30);
    EXPECT_EQ(firstTickAtOrAfter("0.51", 60), 31);
    EXPECT_EQ(firstTickAtOrAfter("1", 60), 60);
    EXPECT_EQ(firstTickAtOrAfter("4", 60), 240);
    EXPECT_EQ(firstTickAtOrAfter("0.0001", 60), 1);
    // 0.1 and 0.7 have no exact binary form (0.1 is a little more, 0.7 a little less): the
    // decimal written decides, so both land on their tick.
    EXPECT_EQ(firstTickAtOrAfter("0.1", 60), 6);
    EXPECT_EQ(firstTickAtOrAfter("0.7", 60), 42);
    EXPECT_EQ(firstTickAtOrAfter("0.01666666666666666667", 60), 2); // a hair after tick 1
    EXPECT_EQ(firstTickAtOrAfter("0.01666666666666666666", 60), 1); // a hair before it
    EXPECT_EQ(firstTickAtOrAfter("0.1", 50), 5);
    EXPECT_EQ(firstTickAtOrAfter("+2.50", 30), 75);
    EXPECT_EQ(firstTickAtOrAfter(".5", 60), 30);
    EXPECT_EQ(firstTickAtOrAfter("7.", 60), 420);
    for (const char* bad : {"", "-1", "1e3", "abc", "1.2.3", ".", "inf", "nan", "10000001"})
        EXPECT_EQ(firstTickAtOrAfter(bad, 60), std::nullopt) << bad;
}

TEST(InputScript, EveryMillisecondLandsOnItsExactTickAtCommonRates) {
    // m milliseconds at R Hz is tick ceil(m·R / 1000), in whole numbers. A double product
    // (std::ceil(0.001 * m * R)) misses thousands of these.
    for (long long rate : {30, 50, 60, 120, 144})
        for (long long m = 0; m <= 200000; m += 7) {
            std::string text =
                std::to_string(m / 1000) + "." + std::to_string(1000 + m % 1000).substr(1);
            long long expected = (m * rate + 999) / 1000;
            ASSERT_EQ(gameplay::firstTickAtOrAfter(text, double(rate)), expected)
                << text << " at " << rate << " Hz";
        }
}

TEST(InputScript, TheIssuesExampleLoads) {
    core::Diagnostics d;
    auto script = load("<input>\n"
                       "    <look t=\"0\" yaw=\"90\"/>\n"
                       "    <action t=\"0\" name=\"MoveForward\" value=\"1\"/>\n"
                       "    <action t=\"0.5\" name=\"Sneak\" value=\"1\"/>\n"
                       "    <action t=\"4\" name=\"MoveForward\" value=\"0\"/>\n"
                       "</input>\n",
                       d);
    ASSERT_TRUE(script) << d.toString();
    ASSERT_EQ(script->events.size(), 4u);
    EXPECT_EQ(script->events[0].kind, gameplay::InputEvent::Kind::Look);
    EXPECT_EQ(script->events[0].yaw, 90.0f);
    EXPECT_EQ(script->events[0].pitch, std::nullopt);
    EXPECT_EQ(script->events[1].action, "MoveForward");
    EXPECT_EQ(script->events[1].value, 1.0f);
    EXPECT_EQ(script->events[2].tick, 30);
    EXPECT_EQ(script->events[3].tick, 240);
    EXPECT_EQ(script->events[3].value, 0.0f);
    EXPECT_EQ(script->events[2].where.toString(), "walk.kinput:4:13");
}

TEST(InputScript, AnActionValueDefaultsToOneAndTheTickFollowsTheRate) {
    core::Diagnostics d;
    auto script = load("<input><action t=\"0.5\" name=\"Sneak\"/></input>", d, 50);
    ASSERT_TRUE(script) << d.toString();
    EXPECT_EQ(script->events[0].value, 1.0f);
    EXPECT_EQ(script->events[0].tick, 25);
}

TEST(InputScript, AnUnknownActionIsLocatedWithTheClosestName) {
    core::Diagnostics d;
    EXPECT_FALSE(
        load("<input>\n    <action t=\"0\" name=\"MoveFroward\" value=\"1\"/>\n</input>\n", d));
    EXPECT_EQ(first(d), "walk.kinput:2:19: error: unknown action `MoveFroward` (not in the input "
                        "map test.kinputmap) — did you mean `MoveForward`?");
}

TEST(InputScript, TimesOutOfOrderAreRefusedAtTheLaterEvent) {
    core::Diagnostics d;
    EXPECT_FALSE(load("<input>\n"
                      "    <action t=\"1\" name=\"Sneak\"/>\n"
                      "    <action t=\"1\" name=\"Sneak\" value=\"0\"/>\n"
                      "    <action t=\"0.5\" name=\"Sneak\"/>\n"
                      "</input>\n",
                      d));
    ASSERT_EQ(d.errorCount(), 1) << d.toString(); // equal times are in order
    EXPECT_EQ(first(d), "walk.kinput:4:13: error: time 0.5 is before the 1 of the event at line "
                        "3: write events in time order");
}

TEST(InputScript, NegativeTimesAreLocated) {
    core::Diagnostics d;
    EXPECT_FALSE(load("<input>\n    <look t=\"-0.5\" yaw=\"10\"/>\n</input>\n", d));
    EXPECT_EQ(first(d), "walk.kinput:2:11: error: time `-0.5` is negative: times count seconds "
                        "from the start of play");
}

TEST(InputScript, NonFiniteAndHugeTimesAreLocated) {
    core::Diagnostics inf;
    EXPECT_FALSE(load("<input>\n    <action t=\"INF\" name=\"Sneak\"/>\n</input>\n", inf));
    EXPECT_EQ(first(inf).rfind("walk.kinput:2:13: error: ", 0), 0u) << first(inf);
    core::Diagnostics huge;
    EXPECT_FALSE(load("<input>\n    <action t=\"" + std::string("100000000") +
                          "\" name=\"Sneak\"/>\n</input>\n",
                      huge));
    EXPECT_EQ(first(huge).rfind("walk.kinput:2:13: error: time `", 0), 0u) << first(huge);
}

TEST(InputScript, SchemaViolationsAreLocated) {
    core::Diagnostics value;
    EXPECT_FALSE(
        load("<input>\n    <action t=\"0\" name=\"Sneak\" value=\"2\"/>\n</input>\n", value));
    EXPECT_EQ(first(value).rfind("walk.kinput:2:32: error: ", 0), 0u) << first(value);
    core::Diagnostics missing;
    EXPECT_FALSE(load("<input>\n    <action name=\"Sneak\"/>\n</input>\n", missing));
    EXPECT_EQ(first(missing).rfind("walk.kinput:2:5: error: ", 0), 0u) << first(missing);
    core::Diagnostics element;
    EXPECT_FALSE(load("<input>\n    <press t=\"0\" name=\"Sneak\"/>\n</input>\n", element));
    EXPECT_EQ(first(element).rfind("walk.kinput:2:5: error: ", 0), 0u) << first(element);
}

TEST(InputScript, ALookNeedsADirection) {
    core::Diagnostics d;
    EXPECT_FALSE(load("<input>\n    <look t=\"0\"/>\n</input>\n", d));
    EXPECT_EQ(first(d), "walk.kinput:2:5: error: <look> needs yaw, pitch or both");
}

TEST(InputScript, MalformedXmlIsLocated) {
    core::Diagnostics d;
    EXPECT_FALSE(load("<input>\n    <action t=\"0\" name=\"Sneak\"\n</input>\n", d));
    EXPECT_NE(first(d).find("walk.kinput:"), std::string::npos) << first(d);
    EXPECT_EQ(d.items().front().location.line > 0 && d.items().front().location.column > 0, true);
}

TEST(InputScript, WithoutAMapNamesAreNotChecked) {
    core::Diagnostics d;
    auto script = gameplay::loadInputScriptText(
        "<input><action t=\"0\" name=\"Anything\"/></input>", "x.kinput", nullptr, 60, d);
    EXPECT_TRUE(script) << d.toString();
}
