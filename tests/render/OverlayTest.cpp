// Unlit 2D shaders (opaque, 1-bit alpha test, 8-bit alpha), the HUD and the skydome.

#include "runtime/render/Hud.h"
#include "runtime/render/HudText.h"
#include "tests/render/RenderTestSupport.h"

#include <fstream>

using namespace kage;
using namespace kage::render;

namespace {

constexpr int kWidth = 160, kHeight = 120;

class Overlay : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(test::sharedContext(kWidth, kHeight).ok())
            << test::sharedContext(kWidth, kHeight).error();
        m_renderer = std::make_unique<Renderer>(m_files);
        core::Diagnostics d;
        ASSERT_TRUE(m_renderer->initialize(d)) << d.toString();
        m_renderer->resize(kWidth, kHeight);
    }
    Image draw(const Camera& camera = test::LitScene::camera(), double time = 0) {
        core::Diagnostics d;
        m_renderer->render(camera, time, d);
        EXPECT_FALSE(d.hasErrors()) << d.toString();
        return m_renderer->readPixels();
    }
    io::PackageFileSystem m_files = test::treePackages();
    std::unique_ptr<Renderer> m_renderer;
};

TEST_F(Overlay, OpaqueAlphaTestedAndBlendedUnlitQuads) {
    m_renderer->setClearColour({0.8f, 0, 0, 1});
    m_renderer->beginFrame();
    // The fence texture has fully transparent gaps between its slats.
    for (int i = 0; i < 2; ++i) {
        OverlayQuad q;
        q.position = {10 + 50.f * float(i), 10};
        q.size = {40, 40};
        q.material =
            i == 0 ? "Base/materials/Unlit.kmaterial" : "Base/materials/UnlitAlphaTest.kmaterial";
        m_renderer->submit(q);
    }
    OverlayQuad panel;
    panel.position = {110, 10};
    panel.size = {40, 40};
    panel.material = "Base/materials/HudPanel.kmaterial";
    m_renderer->submit(panel);
    Image image = draw();
    test::expectMatchesBaseline(image, "unlit_2d");
    // Opaque: the white default texture fills the quad. Alpha test (white, alpha 1): drawn.
    EXPECT_GT(image.at(30, 30)[1], 200);
    EXPECT_GT(image.at(80, 30)[1], 200);
    // The 8-bit panel blends: darker than the red clear colour, but not black.
    const std::uint8_t* p = image.at(130, 30);
    EXPECT_LT(p[0], 150);
    EXPECT_GT(p[0], 30);
    EXPECT_GT(image.at(5, 5)[0], 190); // background
}

TEST_F(Overlay, AlphaTestDiscardsTheGapsOpaqueDrawsThem) {
    // Materials made on the fly in a temporary package: the fence texture, opaque vs 1-bit alpha.
    std::filesystem::path root =
        std::filesystem::temp_directory_path() / ("kage-overlay-" + std::to_string(::getpid()));
    std::filesystem::create_directories(root / "Test" / "materials");
    for (const char* parent : {"Unlit", "UnlitAlphaTest"})
        std::ofstream(root / "Test" / "materials" / (std::string(parent) + "Fence.kmaterial"))
            << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<material parent=\"Base/materials/"
            << parent
            << ".kmaterial\">\n    <texture alias=\"diffuse\" "
               "file=\"Base/textures/fence.png\"/>\n</material>\n";
    io::PackageFileSystem files = test::treePackages();
    files.addRoot(root.string());
    Renderer renderer(files);
    core::Diagnostics d;
    ASSERT_TRUE(renderer.initialize(d)) << d.toString();
    renderer.resize(kWidth, kHeight);
    renderer.setClearColour({0.8f, 0, 0, 1});
    renderer.beginFrame();
    for (int i = 0; i < 2; ++i) {
        OverlayQuad q;
        q.position = {float(i) * 80, 0};
        q.size = {64,
                  64}; // the 32x32 texture at 2x: slat x in 0..9 of every 16 pixels, gaps 10..15
        q.material = i == 0 ? "Test/materials/UnlitFence.kmaterial"
                            : "Test/materials/UnlitAlphaTestFence.kmaterial";
        renderer.submit(q);
    }
    renderer.render(test::LitScene::camera(), 0, d);
    ASSERT_FALSE(d.hasErrors()) << d.toString();
    Image image = renderer.readPixels();
    EXPECT_GT(image.at(13, 10)[1], 60); // opaque: the gap is drawn (the texture's brown, green > 0)
    EXPECT_LT(image.at(80 + 13, 10)[1], 10); // alpha test: the gap shows the red background
    EXPECT_GT(image.at(80 + 13, 10)[0], 190);
    EXPECT_GT(image.at(80 + 4, 10)[1], 60); // and the slat is drawn
    std::filesystem::remove_all(root);
}

TEST_F(Overlay, HudBarsFollowTheGameValues) {
    Hud hud;
    hud.setValues({.health = 0.5f, .light = 1.0f, .sound = 0.0f});
    auto quads = hud.build(0, kWidth, kHeight);
    // panel, health back + fill, light back + fill, sound back (no fill at 0)
    ASSERT_EQ(quads.size(), 6u);
    EXPECT_FLOAT_EQ(quads[2].size.x, quads[1].size.x * 0.5f);
    EXPECT_FLOAT_EQ(quads[4].size.x, quads[3].size.x);
    hud.setValues({.health = 0.25f, .light = 0, .sound = 0.75f});
    quads = hud.build(0, kWidth, kHeight);
    ASSERT_EQ(quads.size(), 6u);
    EXPECT_FLOAT_EQ(quads[2].size.x, quads[1].size.x * 0.25f);
    EXPECT_FLOAT_EQ(quads[5].size.x, quads[4].size.x * 0.75f);

    test::LitScene scene;
    scene.upload(*m_renderer);
    m_renderer->beginFrame();
    scene.submit(*m_renderer);
    hud.setValues({.health = 0.7f, .light = 0.4f, .sound = 0.9f});
    hud.submit(*m_renderer, 0);
    test::expectMatchesBaseline(draw(), "hud");
}

TEST_F(Overlay, PickupNotificationStartsOnItsFirstFrame) {
    Hud hud;
    hud.notifyPickup(); // queued at t = 0, but first drawn at t = 7.3
    auto notice = [&](double t) {
        auto quads = hud.build(t, kWidth, kHeight);
        return quads.back().material == "Base/materials/PickupNotice.kmaterial" ? quads.back().uv
                                                                                : glm::vec4(-1);
    };
    glm::vec4 first = notice(7.3);
    EXPECT_FLOAT_EQ(first.w, 1.0f); // frame 0: the top quarter of the image
    EXPECT_FLOAT_EQ(first.y, 0.75f);
    glm::vec4 later = notice(7.3 + 2.5 / Hud::kNotificationFps);
    EXPECT_FLOAT_EQ(later.w, 0.5f);                                 // frame 2
    EXPECT_FLOAT_EQ(notice(7.3 + 1.9).y, 0.0f);                     // holds the last frame
    EXPECT_EQ(notice(7.3 + Hud::kNotificationSeconds + 0.1).x, -1); // gone
    EXPECT_EQ(hud.pendingNotifications(), 0);
}

TEST_F(Overlay, LoadingScreenCoversTheWindow) {
    Hud hud;
    hud.showScreen(HudScreen::Loading);
    m_renderer->beginFrame();
    hud.submit(*m_renderer, 0);
    Image image = draw();
    test::expectMatchesBaseline(image, "loading_screen");
    EXPECT_NE(std::vector<std::uint8_t>(image.at(0, 0), image.at(0, 0) + 3),
              std::vector<std::uint8_t>(image.at(kWidth - 1, kHeight - 1),
                                        image.at(kWidth - 1, kHeight - 1) + 3));
}

TEST_F(Overlay, TheEndScreenDimsTheFrameAndWritesItsSummary) {
    Hud hud;
    hud.showEnd({"Mission complete", {"Pickups 3", "Kills 0"}});
    EXPECT_EQ(hud.screen(), HudScreen::End);
    auto quads = hud.build(0, kWidth, kHeight);
    ASSERT_GT(quads.size(), 30u);
    // First the dimming veil over the whole frame, then the letters; no bars.
    EXPECT_EQ(quads[0].size, glm::vec2(kWidth, kHeight));
    EXPECT_LT(quads[0].colour.a, 1.0f);
    EXPECT_GT(quads[0].colour.a, 0.3f);
    EXPECT_EQ(quads[0].material, "Base/materials/UnlitAlpha.kmaterial");
    for (std::size_t i = 1; i < quads.size(); ++i)
        EXPECT_NE(quads[i].material, "Base/materials/HudPanel.kmaterial");

    test::LitScene scene;
    scene.upload(*m_renderer);
    auto frame = [&](bool ended) {
        m_renderer->beginFrame();
        scene.submit(*m_renderer);
        if (ended) {
            Hud h;
            h.showEnd({"Mission complete", {}});
            h.submit(*m_renderer, 0);
        }
        return draw();
    };
    Image playing = frame(false), ended = frame(true);
    // Away from the letters every pixel is darker than in the game's frame (or black in both).
    for (int y = kHeight * 3 / 4; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x)
            for (int c = 0; c < 3; ++c)
                EXPECT_LE(ended.at(x, y)[c], playing.at(x, y)[c]) << x << "," << y;
    long long before = 0, after = 0;
    for (int y = kHeight * 3 / 4; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x)
            for (int c = 0; c < 3; ++c) {
                before += playing.at(x, y)[c];
                after += ended.at(x, y)[c];
            }
    EXPECT_LT(after * 2, before);
}

TEST(HudText, GlyphRowsBecomeQuadsOfTheirRuns) {
    // I: ".###." then five "..#.." then ".###.": one run per row.
    auto quads = textQuads("I", {10, 20}, 2, {1, 1, 1, 1});
    ASSERT_EQ(quads.size(), 7u);
    EXPECT_EQ(quads[0].position, glm::vec2(12, 20));
    EXPECT_EQ(quads[0].size, glm::vec2(6, 2));
    EXPECT_EQ(quads[1].position, glm::vec2(14, 22));
    EXPECT_EQ(quads[1].size, glm::vec2(2, 2));
    // Lower case draws as capitals; a space draws nothing but advances.
    EXPECT_EQ(textQuads("k", {0, 0}, 1, {}).size(), textQuads("K", {0, 0}, 1, {}).size());
    EXPECT_TRUE(textQuads(" ", {0, 0}, 1, {}).empty());
    auto spaced = textQuads(" I", {0, 0}, 1, {});
    ASSERT_FALSE(spaced.empty());
    EXPECT_FLOAT_EQ(spaced[0].position.x, 7); // 6 for the space, 1 into the I
    EXPECT_FLOAT_EQ(textWidth("AB", 2), 22);
    // Unknown characters are drawn as `?`.
    EXPECT_EQ(textQuads("~", {0, 0}, 1, {}).size(), textQuads("?", {0, 0}, 1, {}).size());
}

TEST(HudText, ANotificationCaptionIsWrittenUnderItsAnimation) {
    Hud hud;
    hud.notify("Scroll");
    auto quads = hud.build(0, kWidth, kHeight);
    EXPECT_EQ(quads.back().material, "Base/materials/PickupNotice.kmaterial");
    std::size_t letters = 0;
    for (const OverlayQuad& q : quads)
        if (q.position.y > quads.back().position.y + quads.back().size.y) ++letters;
    EXPECT_GT(letters, 20u);
}

TEST_F(Overlay, SkydomeFollowsTheViewDirectionNotThePosition) {
    m_renderer->setSkydome("Base/materials/Sky.kmaterial");
    m_renderer->beginFrame();
    Camera horizon = Camera::lookAt({0, 1, 0}, {0, 1.3f, -1});
    Image a = draw(horizon);
    test::expectMatchesBaseline(a, "skydome");
    horizon.position = {50, 20, -30};
    Image b = draw(horizon);
    EXPECT_LE(compareImages(a, b, 1).maxChannelDifference, 1); // moving does not move the sky
    // Below the horizon is the dark ground colour, above it the lighter night sky.
    EXPECT_GT(int(a.at(80, 5)[2]), int(a.at(80, 115)[2]) + 20);
}

} // namespace
