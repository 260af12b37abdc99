// Reading sense traces: the tester's input format.
#include "AiTestSupport.h"

#include <gtest/gtest.h>

using namespace kage::ai;
using namespace kage::ai::test;

namespace {

std::optional<SenseTrace> read(const std::string& text, kage::core::Diagnostics& diagnostics) {
    return readSenseTrace(text, "trace.csv", Library::builtin(), diagnostics);
}

int slot(const std::string& sense) {
    return Library::builtin().senseIndex(sense) + 1;
}

} // namespace

TEST(SenseTrace, RowsAreTicksAndAbsentSensesAreFalse) {
    kage::core::Diagnostics diagnostics;
    auto trace = read("SenseSeePlayer,SenseHearPlayer\n1,0\n0,1\n", diagnostics);
    ASSERT_TRUE(trace) << diagnostics.toString();
    ASSERT_EQ(trace->ticks.size(), 2u);
    EXPECT_EQ(trace->ticks[0][std::size_t(slot("SenseSeePlayer"))], 1);
    EXPECT_EQ(trace->ticks[0][std::size_t(slot("SenseHearPlayer"))], 0);
    EXPECT_EQ(trace->ticks[1][std::size_t(slot("SenseHearPlayer"))], 1);
    EXPECT_EQ(trace->ticks[1][std::size_t(slot("SensePlayerDead"))], 0);
    EXPECT_EQ(trace->ticks[1][0], 1); // Default
}

TEST(SenseTrace, CrlfAndBlankLinesAreAccepted) {
    kage::core::Diagnostics diagnostics;
    auto trace = read("\r\nSenseSeePlayer,SenseHearPlayer\r\n1,0\r\n\r\n0,1\r\n\n", diagnostics);
    ASSERT_TRUE(trace) << diagnostics.toString();
    EXPECT_EQ(trace->ticks.size(), 2u);
    EXPECT_EQ(trace->ticks[1][std::size_t(slot("SenseHearPlayer"))], 1);
}

TEST(SenseTrace, UnknownSenseIsAnErrorWithDidYouMean) {
    kage::core::Diagnostics diagnostics;
    EXPECT_FALSE(read("SenseSeePlayer,SenseHearPlyer\n1,0\n", diagnostics));
    ASSERT_EQ(diagnostics.errorCount(), 1);
    const auto& d = diagnostics.items()[0];
    EXPECT_EQ(
        d.toString(),
        "trace.csv:1:16: error: unknown sense `SenseHearPlyer` — did you mean `SenseHearPlayer`?");
}

TEST(SenseTrace, OtherValuesAreLocatedErrors) {
    for (const char* bad : {"2", "yes", "", "1.0", "-1"}) {
        kage::core::Diagnostics diagnostics;
        EXPECT_FALSE(
            read(std::string("SenseSeePlayer,SenseHearPlayer\n0,0\n1,") + bad + "\n", diagnostics))
            << bad;
        ASSERT_TRUE(diagnostics.hasErrors());
        EXPECT_EQ(diagnostics.items()[0].location.line, 3) << bad;
        EXPECT_EQ(diagnostics.items()[0].location.column, 3) << bad;
    }
}

TEST(SenseTrace, WrongNumberOfValuesAndDuplicateColumnsAreErrors) {
    kage::core::Diagnostics d1, d2, d3, d4;
    EXPECT_FALSE(read("SenseSeePlayer,SenseHearPlayer\n1\n", d1));
    EXPECT_FALSE(read("SenseSeePlayer\n1,0\n", d2));
    EXPECT_FALSE(read("SenseSeePlayer,SenseSeePlayer\n1,1\n", d3));
    EXPECT_FALSE(read("", d4));
    EXPECT_EQ(d2.items().at(0).location.column, 3);
}

TEST(SenseTrace, HeaderOnlyIsZeroTicks) {
    kage::core::Diagnostics diagnostics;
    auto trace = read("SenseSeePlayer\n", diagnostics);
    ASSERT_TRUE(trace);
    EXPECT_TRUE(trace->ticks.empty());
}
