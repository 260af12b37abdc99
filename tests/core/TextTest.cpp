#include "runtime/core/Text.h"
#include "runtime/core/Error.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

using namespace kage::core;

TEST(Text, NumbersAreShortestAndRoundTrip) {
    EXPECT_EQ(formatNumber(0.1), "0.1");
    EXPECT_EQ(formatNumber(3.0), "3");
    EXPECT_EQ(formatNumber(-2.5), "-2.5");
    EXPECT_EQ(formatFloat(0.1f), "0.1");
    std::mt19937_64 random(7);
    for (int i = 0; i < 20000; ++i) {
        std::uint64_t bits = random();
        double value;
        std::memcpy(&value, &bits, sizeof value);
        if (!std::isfinite(value)) continue;
        auto back = parseDouble(formatNumber(value));
        ASSERT_TRUE(back.has_value()) << formatNumber(value);
        EXPECT_EQ(*back, value);
    }
}

TEST(Text, ParsesWholeStringsOnly) {
    EXPECT_EQ(parseDouble("1.5"), 1.5);
    EXPECT_EQ(parseDouble(" +2 "), 2.0);
    EXPECT_FALSE(parseDouble("1.5x"));
    EXPECT_FALSE(parseDouble(""));
    EXPECT_EQ(parseInteger("-42"), -42);
    EXPECT_FALSE(parseInteger("4.2"));
    EXPECT_FALSE(parseInteger("99999999999999999999999"));
}

TEST(Text, DidYouMeanFindsCloseNames) {
    std::vector<std::string> senses = {"SenseSeePlayer", "SenseHearPlayer", "SensePlayerNear"};
    EXPECT_EQ(closestMatch("SenseSeePlayr", senses), "SenseSeePlayer");
    EXPECT_EQ(didYouMean("SenseSeePlayr", senses), " — did you mean `SenseSeePlayer`?");
    EXPECT_FALSE(closestMatch("Walk", senses));
    EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
    EXPECT_EQ(editDistance("Bsae", "Base"), 1u);
}

TEST(Text, JsonQuoteEscapes) {
    EXPECT_EQ(jsonQuote("a\"b\\\n\x01"), "\"a\\\"b\\\\\\n\\u0001\"");
}

TEST(Diagnostics, FormatsLocatedLines) {
    Diagnostics d;
    d.error({"scene.kscene", 3, 7}, "unknown template `X`");
    d.warning({"a.ssmap", 2, 0}, "never fires");
    d.note({"", 0, 0}, "n");
    EXPECT_EQ(d.errorCount(), 1);
    EXPECT_EQ(d.warningCount(), 1);
    EXPECT_EQ(d.items()[0].toString(), "scene.kscene:3:7: error: unknown template `X`");
    EXPECT_EQ(d.items()[1].toString(), "a.ssmap:2: warning: never fires");
    Error e({"f", 1, 2}, "bad");
    EXPECT_STREQ(e.what(), "f:1:2: error: bad");
}
