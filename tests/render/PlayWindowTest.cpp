// `kage play --frames N --screenshot PNG`: a real GLFW window (under xvfb-run) renders the demo
// and writes the frame; the window flags are checked like every other command's.

#include "runtime/render/Image.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace {

int runShell(const std::string& command) {
    int status = std::system((command + " >/dev/null 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string kage() { return std::string(KAGE_XVFB_RUN) + " -a " + KAGE_EXE + " play " + KAGE_SOURCE_DIR + "/projects/SilenceOfNight"; }

TEST(PlayWindow, ScreenshotOfTheDemoAfterNFrames) {
    std::string out = std::string(KAGE_BINARY_DIR) + "/play-window-test.png";
    std::filesystem::remove(out);
    ASSERT_EQ(runShell(kage() + " --size 320x180 --frames 3 --screenshot " + out), 0);
    kage::core::Diagnostics d;
    auto image = kage::render::loadImage(out, d);
    ASSERT_TRUE(image) << d.toString();
    EXPECT_EQ(image->width, 320);
    EXPECT_EQ(image->height, 180);
    // The ground fills the lower half (lit by the moon); the sky above it is the clear colour.
    const std::uint8_t* ground = image->at(160, 170);
    const std::uint8_t* sky = image->at(160, 3);
    EXPECT_GT(ground[0] + ground[1] + ground[2], sky[0] + sky[1] + sky[2] + 60);
    int distinct = 0;
    for (int x = 0; x < 320; x += 8) distinct += image->at(x, 80)[2] != image->at(0, 80)[2];
    EXPECT_GT(distinct, 3); // the house and guards break the row up
}

TEST(PlayWindow, WindowFlagsAreUsageErrorsWhereTheyMakeNoSense) {
    std::string headless = std::string(KAGE_EXE) + " play " + KAGE_SOURCE_DIR + "/projects/SilenceOfNight --headless";
    EXPECT_EQ(runShell(headless + " --screenshot x.png"), 2);
    EXPECT_EQ(runShell(headless + " --size 10x10"), 2);
    EXPECT_EQ(runShell(kage() + " --screenshot x.png"), 2); // needs --frames
    EXPECT_EQ(runShell(kage() + " --frames 2 --size 12"), 2);
    EXPECT_EQ(runShell(kage() + " --frames 0"), 2);
}

} // namespace
