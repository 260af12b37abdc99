// LOD switching by distance with hysteresis.

#include "runtime/geometry/LevelOfDetail.h"

#include <gtest/gtest.h>

using kage::geometry::selectLevelOfDetail;

TEST(LevelOfDetail, SwitchesCoarserAtTheDistanceAndFinerOnlyPastTheHysteresis) {
    std::array<float, 3> d{20, 40, 60};
    EXPECT_EQ(selectLevelOfDetail(5, 0, d, 3, 0.1f), 0);
    EXPECT_EQ(selectLevelOfDetail(20, 0, d, 3, 0.1f), 1);
    EXPECT_EQ(selectLevelOfDetail(19, 1, d, 3, 0.1f), 1);    // inside the hysteresis band: stays
    EXPECT_EQ(selectLevelOfDetail(17.9f, 1, d, 3, 0.1f), 0); // below 20 * 0.9
    EXPECT_EQ(selectLevelOfDetail(70, 0, d, 3, 0.1f), 3);    // jumps several levels at once
    EXPECT_EQ(selectLevelOfDetail(10, 3, d, 3, 0.1f), 0);
    EXPECT_EQ(selectLevelOfDetail(70, 0, d, 1, 0.1f), 1); // only one coarser level exists
    EXPECT_EQ(selectLevelOfDetail(70, 0, d, 0, 0.1f), 0);
}

TEST(LevelOfDetail, HoveringAtASwitchDistanceDoesNotFlicker) {
    std::array<float, 3> d{20, 40, 60};
    int level = 0, switches = 0;
    for (int i = 0; i < 100; ++i) {
        float distance = 20 + ((i % 2) ? 0.5f : -0.5f);
        int next = selectLevelOfDetail(distance, level, d, 3, 0.1f);
        switches += next != level;
        level = next;
    }
    EXPECT_EQ(switches, 1);
}
