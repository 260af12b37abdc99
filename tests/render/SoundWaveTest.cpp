// The wavefront sound visualisation: the culled grid never drops a ring that reaches a
// point, and the fast image equals the plain per-fragment loop's.

#include "tests/render/RenderTestSupport.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace kage;
using namespace kage::render;

namespace {

float wave(const SoundWaveSource& s, glm::vec3 p, double time) {
    float d = glm::distance(p, s.position);
    float u = (s.front(time) - d) / (s.speed * s.duration);
    return (u >= 0 && u <= 1 && d <= s.range) ? 1.f : 0.f;
}

TEST(SoundWaveGrid, EverySourceThatReachesAPointIsInItsCell) {
    auto sources = test::randomSources(64, 40, 1.25, 7);
    glm::vec3 lo(-20, 0, -20), hi(20, 0.2f, 20);
    std::mt19937 random(3);
    std::uniform_real_distribution<float> coordinate(-20, 20), height(0, 0.2f);
    for (double time : {0.1, 0.6, 1.3, 2.0}) {
        SoundWaveGrid grid;
        grid.build(sources, time, lo, hi);
        ASSERT_GT(grid.width, 0);
        std::size_t totalActive = 0;
        for (const auto& s : sources)
            totalActive += s.active(time);
        // Culling must actually cull: far fewer entries than active sources in every cell.
        if (time > 0.5) {
            EXPECT_LT(grid.entries.size(), totalActive * grid.cells.size() / 4);
        }
        for (int i = 0; i < 20000; ++i) {
            glm::vec3 p(coordinate(random), height(random), coordinate(random));
            int cx = int(std::floor((p.x - grid.origin.x) / grid.cellSize));
            int cz = int(std::floor((p.z - grid.origin.z) / grid.cellSize));
            std::vector<int> listed;
            if (cx >= 0 && cz >= 0 && cx < grid.width && cz < grid.height) {
                std::uint32_t packed =
                    grid.cells[std::size_t(cz) * std::size_t(grid.width) + std::size_t(cx)];
                for (std::uint32_t e = packed >> 8; e < (packed >> 8) + (packed & 255); ++e)
                    listed.push_back(int(grid.entries[e]));
            }
            for (std::size_t s = 0; s < sources.size(); ++s) {
                if (sources[s].active(time) && wave(sources[s], p, time) > 0) {
                    ASSERT_NE(std::find(listed.begin(), listed.end(), int(s)), listed.end())
                        << "source " << s << " reaches (" << p.x << ", " << p.z
                        << ") at t=" << time;
                }
            }
        }
    }
}

TEST(SoundWaveGrid, NoActiveSourceGivesAnEmptyGrid) {
    auto sources = test::randomSources(8, 40, 1.25, 1);
    SoundWaveGrid grid;
    grid.build(sources, 100.0, {-20, 0, -20}, {20, 1, 20});
    EXPECT_EQ(grid.width, 0);
    EXPECT_TRUE(grid.entries.empty());
}

class SoundWaveImage : public ::testing::Test {
protected:
    static constexpr int kWidth = 192, kHeight = 108;
    void SetUp() override {
        ASSERT_TRUE(test::sharedContext(kWidth, kHeight).ok())
            << test::sharedContext(kWidth, kHeight).error();
        m_renderer = std::make_unique<Renderer>(m_files);
        core::Diagnostics d;
        ASSERT_TRUE(m_renderer->initialize(d)) << d.toString();
        m_renderer->resize(kWidth, kHeight);
        m_floor = m_renderer->uploadMesh(geometry::makeBox({40, 0.1f, 40}));
        m_sources = test::randomSources(64, 40, 1.25, 42);
    }
    Image draw(SoundWaveMode mode, double time) {
        m_renderer->setSoundWaveMode(mode);
        m_renderer->beginFrame();
        m_renderer->submit(DrawItem{m_floor, "Base/materials/Stone.kmaterial",
                                    glm::translate(glm::mat4(1), glm::vec3(0, -0.05f, 0))});
        Light moon;
        moon.type = LightType::Directional;
        moon.colour = {0.1f, 0.1f, 0.15f};
        m_renderer->submit(moon);
        for (const auto& s : m_sources)
            m_renderer->submit(s);
        core::Diagnostics d;
        m_renderer->render(Camera::lookAt({0, 30, 0.01f}, {0, 0, 0}), time, d);
        EXPECT_FALSE(d.hasErrors()) << d.toString();
        return m_renderer->readPixels();
    }
    io::PackageFileSystem m_files = test::treePackages();
    std::unique_ptr<Renderer> m_renderer;
    MeshId m_floor = -1;
    std::vector<SoundWaveSource> m_sources;
};

TEST_F(SoundWaveImage, CulledImageEqualsThePlainLoopOverEverySource) {
    for (double time : {0.4, 1.0, 1.6}) {
        Image fast = draw(SoundWaveMode::Culled, time);
        EXPECT_GT(m_renderer->statistics().soundSources, 10);
        Image reference = draw(SoundWaveMode::Reference, time);
        ImageDifference diff = compareImages(fast, reference, 1);
        EXPECT_TRUE(diff.sizeMatches);
        EXPECT_LE(diff.maxChannelDifference, 1) << "t=" << time;
        EXPECT_EQ(diff.fractionOverThreshold, 0) << "t=" << time;
        if (time == 1.0) test::expectMatchesBaseline(fast, "sound_wavefront");
    }
}

TEST_F(SoundWaveImage, RingsAreVisibleOnlyWhileSoundsPlay) {
    Image during = draw(SoundWaveMode::Culled, 1.0);
    Image after = draw(SoundWaveMode::Culled, 10.0);
    EXPECT_EQ(m_renderer->statistics().soundSources, 0);
    int brighter = 0;
    for (std::size_t i = 0; i < during.pixels.size(); i += 4)
        brighter += during.pixels[i + 2] > after.pixels[i + 2] + 20;
    EXPECT_GT(brighter, kWidth * kHeight / 20);
}

} // namespace

namespace {

// Each source may have its own waveform (a layer of a 1D texture array): a silent (black)
// waveform draws no ring, and mixed waveforms still give the plain loop's picture.
TEST_F(SoundWaveImage, EachSourceUsesItsOwnWaveform) {
    Image quiet = draw(SoundWaveMode::Culled, 10.0); // no sound active
    Image rings = draw(SoundWaveMode::Culled, 1.0);
    for (auto& s : m_sources)
        s.waveform = "Base/textures/black.png";
    Image silent = draw(SoundWaveMode::Culled, 1.0);
    EXPECT_GT(m_renderer->statistics().soundSources, 10);
    EXPECT_LE(compareImages(silent, quiet, 1).maxChannelDifference, 1)
        << "black waveforms light nothing";
    for (std::size_t i = 0; i < m_sources.size(); i += 2)
        m_sources[i].waveform.clear(); // half the default again
    Image half = draw(SoundWaveMode::Culled, 1.0);
    Image reference = draw(SoundWaveMode::Reference, 1.0);
    EXPECT_LE(compareImages(half, reference, 1).maxChannelDifference, 1);
    EXPECT_GT(compareImages(half, silent, 10).fractionOverThreshold, 0.01);
    EXPECT_GT(compareImages(rings, half, 10).fractionOverThreshold, 0.01);
}

} // namespace
