// `kage play --frames N --screenshot PNG`: a real GLFW window (under xvfb-run) renders the demo
// and writes the frame; the window flags are checked like every other command's.

#include "runtime/render/Image.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace {

int runShell(const std::string& command) {
    int status = std::system((command + " >/dev/null 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string kage() {
    return std::string(KAGE_XVFB_RUN) + " -a " + KAGE_EXE + " play " + KAGE_SOURCE_DIR +
           "/projects/SilenceOfNight";
}

TEST(PlayWindow, ScreenshotOfTheDemoAfterNFrames) {
    std::string out = std::string(KAGE_BINARY_DIR) + "/play-window-test.png";
    std::filesystem::remove(out);
    // The spectator (--fly) starts above and behind the player start, looking at the level.
    ASSERT_EQ(runShell(kage() + " --fly --size 320x180 --frames 3 --screenshot " + out), 0);
    kage::core::Diagnostics d;
    auto image = kage::render::loadImage(out, d);
    ASSERT_TRUE(image) << d.toString();
    EXPECT_EQ(image->width, 320);
    EXPECT_EQ(image->height, 180);
    // The skydome's night blue fills the top; the moonlit stone ground below it is grey, not blue.
    const std::uint8_t* ground = image->at(160, 170);
    const std::uint8_t* sky = image->at(160, 3);
    EXPECT_GT(sky[2], sky[0] + 30);
    EXPECT_GT(ground[0] + ground[1] + ground[2], 60);
    EXPECT_LT(ground[2] - ground[0], sky[2] - sky[0] - 20);
    // The two lanterns by the house cast warm light: pixels where red clearly exceeds blue.
    int warm = 0;
    for (int y = 0; y < 180; ++y)
        for (int x = 0; x < 320; ++x) {
            const std::uint8_t* c = image->at(x, y);
            warm += c[0] > 80 && c[0] > c[2] + 30;
        }
    EXPECT_GT(warm, 100);
    int distinct = 0;
    for (int x = 0; x < 320; x += 8)
        distinct += image->at(x, 80)[2] != image->at(0, 80)[2];
    EXPECT_GT(distinct, 3); // the house and guards break the row up
}

std::optional<kage::render::Image> screenshot(const std::string& scene, int frames,
                                              const std::string& name) {
    std::string out = std::string(KAGE_BINARY_DIR) + "/" + name;
    std::filesystem::remove(out);
    if (runShell(kage() + " --scene " + scene + " --size 320x180 --frames " +
                 std::to_string(frames) + " --screenshot " + out) != 0)
        return std::nullopt;
    kage::core::Diagnostics d;
    return kage::render::loadImage(out, d);
}

int brightness(const kage::render::Image& image, int x0, int y0, int x1, int y1) {
    int sum = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            sum += image.at(x, y)[0] + image.at(x, y)[1] + image.at(x, y)[2];
    return sum / ((x1 - x0) * (y1 - y0));
}

// The render demo scenes (packages/Reference/scenes/Render*.kscene) show their effects in `kage
// play`.
TEST(PlayWindow, RenderDemoScenesShowSkyWaterAndParticles) {
    auto early = screenshot("Reference/scenes/RenderWater.kscene", 1, "render-water-1.png");
    auto water = screenshot("Reference/scenes/RenderWater.kscene", 90, "render-water.png");
    ASSERT_TRUE(early && water);
    const std::uint8_t* sky = water->at(160, 10);
    EXPECT_GT(sky[2], sky[0] + 20) << "the skydome's night blue fills the top";
    // The mist over the lake has built up after 1.5 s: the lake's middle is brighter than at the
    // first frame.
    EXPECT_GT(brightness(*water, 120, 60, 200, 80), brightness(*early, 120, 60, 200, 80) + 15);
    // Bed seen from above (near, dark stones) against the sky mirrored at grazing angles (far).
    EXPECT_NE(brightness(*water, 100, 88, 220, 95), brightness(*water, 100, 62, 220, 66));

    auto start = screenshot("Reference/scenes/RenderParticles.kscene", 1, "render-particles-1.png");
    auto particles =
        screenshot("Reference/scenes/RenderParticles.kscene", 120, "render-particles.png");
    ASSERT_TRUE(start && particles);
    // The waterfall's mist at the foot of the cliff.
    EXPECT_GT(brightness(*particles, 60, 80, 100, 95), brightness(*start, 60, 80, 100, 95) + 30);
    // Blood (right of the sawdust) is still spurting after 2 s: the scene gives the one-shot
    // preset a rate, which keeps its emitter running. Blood-red pixels in that part.
    int red = 0;
    for (int y = 40; y < 140; ++y)
        for (int x = 220; x < 300; ++x) {
            const std::uint8_t* p = particles->at(x, y);
            red += p[0] > p[1] + 50 && p[0] > p[2] + 50;
        }
    EXPECT_GE(red, 8) << "blood-red pixels where the Blood entity spurts";
}

// Without --fly the game's follow camera stands behind the player (the Ninja, a dark figure)
// looking over its shoulder: its body fills the lower middle of the frame, darker than the lit
// ground on either side, and the frame is not the spectator's.
TEST(PlayWindow, TheFollowCameraLooksOverThePlayersShoulder) {
    std::string follow = std::string(KAGE_BINARY_DIR) + "/play-window-follow.png";
    std::string fly = std::string(KAGE_BINARY_DIR) + "/play-window-fly.png";
    ASSERT_EQ(runShell(kage() + " --size 320x180 --frames 3 --screenshot " + follow), 0);
    ASSERT_EQ(runShell(kage() + " --fly --size 320x180 --frames 3 --screenshot " + fly), 0);
    kage::core::Diagnostics d;
    auto image = kage::render::loadImage(follow, d);
    auto spectator = kage::render::loadImage(fly, d);
    ASSERT_TRUE(image && spectator) << d.toString();
    int body = brightness(*image, 150, 120, 170, 170);
    int groundLeft = brightness(*image, 40, 150, 100, 170);
    int groundRight = brightness(*image, 220, 150, 280, 170);
    EXPECT_LT(body + 15, groundLeft);
    EXPECT_LT(body + 15, groundRight);
    EXPECT_GT(std::abs(brightness(*image, 150, 120, 170, 170) -
                       brightness(*spectator, 150, 120, 170, 170)),
              10);
}

TEST(PlayWindow, WindowFlagsAreUsageErrorsWhereTheyMakeNoSense) {
    std::string headless =
        std::string(KAGE_EXE) + " play " + KAGE_SOURCE_DIR + "/projects/SilenceOfNight --headless";
    EXPECT_EQ(runShell(headless + " --screenshot x.png"), 2);
    EXPECT_EQ(runShell(headless + " --size 10x10"), 2);
    EXPECT_EQ(runShell(kage() + " --screenshot x.png"), 2); // needs --frames
    EXPECT_EQ(runShell(kage() + " --frames 2 --size 12"), 2);
    EXPECT_EQ(runShell(kage() + " --frames 0"), 2);
}

} // namespace
