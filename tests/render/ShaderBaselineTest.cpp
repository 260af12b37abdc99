// Each shader drawn on a small fixed scene and compared with its baseline image.

#include "tests/render/RenderTestSupport.h"

#include <glm/gtc/matrix_transform.hpp>

using namespace kage;
using namespace kage::render;

namespace {

constexpr int kWidth = 160, kHeight = 120;

class ShaderBaseline : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(test::sharedContext(kWidth, kHeight).ok())
            << test::sharedContext(kWidth, kHeight).error();
        m_renderer = std::make_unique<Renderer>(m_files);
        core::Diagnostics d;
        ASSERT_TRUE(m_renderer->initialize(d)) << d.toString();
        m_renderer->resize(kWidth, kHeight);
        m_scene.upload(*m_renderer);
    }
    Image draw(double time = 0) {
        core::Diagnostics d;
        m_renderer->render(test::LitScene::camera(), time, d);
        EXPECT_FALSE(d.hasErrors()) << d.toString();
        return m_renderer->readPixels();
    }
    io::PackageFileSystem m_files = test::treePackages();
    std::unique_ptr<Renderer> m_renderer;
    test::LitScene m_scene;
};

TEST_F(ShaderBaseline, LitPointAndDirectionalLightsWithNormalAndSpecularMaps) {
    m_renderer->beginFrame();
    m_scene.submit(*m_renderer);
    Image image = draw();
    test::expectMatchesBaseline(image, "lit");
    const FrameStatistics& stats = m_renderer->statistics();
    EXPECT_EQ(stats.drawCalls, 3);
    EXPECT_EQ(stats.lights, 3);
    EXPECT_EQ(stats.trianglesDrawn, 12 + 12 + 48 * 24 * 2);
    // The red light is on the left, the blue one on the right: the floor shows both.
    auto pixel = [&](int x, int y) { return image.at(x, y); };
    EXPECT_GT(int(pixel(20, 100)[0]), int(pixel(20, 100)[2]));
    EXPECT_GT(int(pixel(140, 100)[2]), int(pixel(140, 100)[0]));
}

TEST_F(ShaderBaseline, LightsAreWhatLightsTheScene) {
    m_renderer->beginFrame();
    m_renderer->submit(DrawItem{m_scene.floor, "Base/materials/Stone.kmaterial",
                                glm::translate(glm::mat4(1), glm::vec3(0, -0.1f, 0))});
    Image dark = draw();
    m_scene.submit(*m_renderer);
    Image lit = draw();
    double darkSum = 0, litSum = 0;
    for (std::size_t i = 0; i < dark.pixels.size(); i += 4) {
        darkSum += dark.pixels[i] + dark.pixels[i + 1] + dark.pixels[i + 2];
        litSum += lit.pixels[i] + lit.pixels[i + 1] + lit.pixels[i + 2];
    }
    EXPECT_GT(litSum, darkSum * 3);
}

TEST_F(ShaderBaseline, SoundHaloBoxLightGrowsAndFadesWithTheSoundsAge) {
    SoundHalo halo;
    halo.start = 1;
    halo.end = 3;
    halo.startExtents = {0.5f, 1, 0.5f};
    halo.endExtents = {4.5f, 1, 4.5f};
    halo.startIntensity = 3;
    halo.endIntensity = 0;
    Light light;
    light.colour = {0.5f, 0.8f, 1};
    EXPECT_FALSE(halo.at(0.5, light));
    ASSERT_TRUE(halo.at(2, light));
    EXPECT_EQ(light.type, LightType::Box);
    EXPECT_TRUE(light.halo);
    EXPECT_FLOAT_EQ(light.extents.x, 2.5f);
    EXPECT_FLOAT_EQ(light.intensity, 1.5f);
    EXPECT_FALSE(halo.at(3.5, light));

    auto frame = [&](double time) {
        m_renderer->beginFrame();
        m_renderer->submit(DrawItem{m_scene.floor, "Base/materials/Stone.kmaterial",
                                    glm::translate(glm::mat4(1), glm::vec3(0, -0.1f, 0))});
        Light l;
        l.colour = {0.5f, 0.8f, 1};
        if (halo.at(time, l)) m_renderer->submit(l);
        return draw(time);
    };
    auto litPixels = [](const Image& image) {
        int count = 0;
        for (std::size_t i = 0; i < image.pixels.size(); i += 4)
            count += image.pixels[i + 2] > 40;
        return count;
    };
    Image early = frame(1.3), middle = frame(2.0), late = frame(2.9);
    test::expectMatchesBaseline(middle, "sound_halo");
    EXPECT_LT(litPixels(early), litPixels(middle)); // the box grows
    EXPECT_LT(litPixels(late), litPixels(middle));  // and fades out
}

} // namespace
