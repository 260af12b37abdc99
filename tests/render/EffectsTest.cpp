// Particles (simulation and billboards), water and LOD counters in the renderer.

#include "runtime/render/Particles.h"
#include "tests/render/RenderTestSupport.h"

#include <glm/gtc/matrix_transform.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace kage;
using namespace kage::render;

namespace {

TEST(Particles, EveryPresetExistsAndEmits) {
    for (const std::string& name : particlePresetNames()) {
        auto settings = particlePreset(name);
        ASSERT_TRUE(settings) << name;
        ParticleSystem system(*settings, {0, 1, 0});
        for (int i = 0; i < 30; ++i)
            system.update(1.0f / 60);
        EXPECT_GT(system.particles().size(), 0u) << name;
    }
    EXPECT_FALSE(particlePreset("fireworks"));
}

TEST(Particles, GravityLifetimeAndColourOverLife) {
    ParticleSettings s;
    s.rate = 0;
    s.burst = 10;
    s.lifetime = 1;
    s.lifetimeJitter = 0;
    s.velocity = {0, 0, 0};
    s.velocityJitter = {0, 0, 0};
    s.gravity = {0, -10, 0};
    s.startColour = {1, 0, 0, 1};
    s.endColour = {0, 0, 1, 0};
    s.startSize = 0.1f;
    s.endSize = 0.3f;
    ParticleSystem system(s, {0, 5, 0});
    for (int i = 0; i < 50; ++i)
        system.update(0.01f); // 0.5 s
    ASSERT_EQ(system.particles().size(), 10u);
    const Particle& p = system.particles()[0];
    EXPECT_NEAR(p.position.y, 5 - 0.5f * 10 * 0.25f, 0.06f); // s = g t^2 / 2
    EXPECT_NEAR(p.colour.r, 0.5f, 0.02f);
    EXPECT_NEAR(p.colour.b, 0.5f, 0.02f);
    EXPECT_NEAR(p.size, 0.2f, 0.005f);
    for (int i = 0; i < 51; ++i)
        system.update(0.01f);
    EXPECT_TRUE(system.particles().empty()); // all died at 1 s
}

TEST(Particles, ParticlesOutliveTheirEmitter) {
    ParticleWorld world;
    auto blood = *particlePreset("blood");
    world.system("Guard1", blood, {0, 1, 0});
    world.update(1.0f / 60);
    std::size_t spurt = world.particleCount();
    EXPECT_GT(spurt, 40u);
    world.retireAllBut({}); // the guard's entity is destroyed
    world.update(1.0f / 60);
    EXPECT_EQ(world.particleCount(), spurt); // the blood is still in the air
    EXPECT_EQ(world.size(), 1u);
    for (int i = 0; i < 120; ++i)
        world.update(1.0f / 60);
    EXPECT_EQ(world.particleCount(), 0u);
    EXPECT_EQ(world.size(), 0u); // dropped once the last particle died
}

class Effects : public ::testing::Test {
protected:
    static constexpr int kWidth = 160, kHeight = 120;
    void SetUp() override {
        ASSERT_TRUE(test::sharedContext(kWidth, kHeight).ok())
            << test::sharedContext(kWidth, kHeight).error();
        m_renderer = std::make_unique<Renderer>(m_files);
        core::Diagnostics d;
        ASSERT_TRUE(m_renderer->initialize(d)) << d.toString();
        m_renderer->resize(kWidth, kHeight);
        m_scene.upload(*m_renderer);
    }
    Image draw(const Camera& camera, double time = 0) {
        core::Diagnostics d;
        m_renderer->render(camera, time, d);
        EXPECT_FALSE(d.hasErrors()) << d.toString();
        return m_renderer->readPixels();
    }
    io::PackageFileSystem m_files = test::treePackages();
    std::unique_ptr<Renderer> m_renderer;
    test::LitScene m_scene;
};

TEST_F(Effects, TorchAndMistBillboards) {
    ParticleSystem torch(*particlePreset("torch"), {-1.5f, 0.8f, 0}, 3);
    ParticleSystem mist(*particlePreset("lakeMist"), {2, 0.3f, 0}, 4);
    for (int i = 0; i < 60; ++i) {
        torch.update(1.0f / 60);
        mist.update(1.0f / 60);
    }
    m_renderer->beginFrame();
    m_scene.submit(*m_renderer);
    Image without = draw(test::LitScene::camera());
    m_renderer->submit(torch);
    m_renderer->submit(mist);
    Image with = draw(test::LitScene::camera());
    test::expectMatchesBaseline(with, "particles");
    EXPECT_GE(m_renderer->statistics().drawCalls, 5);
    // The additive torch brightens the pixels above the torus.
    ImageDifference diff = compareImages(with, without, 10);
    EXPECT_GT(diff.fractionOverThreshold, 0.01);
}

TEST_F(Effects, WaterReflectsTheSkyAtGrazingAnglesAndShowsItsBedFromAbove) {
    MeshId water = m_renderer->planeMesh(40, 40);
    auto frame = [&](const Camera& camera, double time) {
        m_renderer->beginFrame();
        m_renderer->submit(DrawItem{water, "Base/materials/Water.kmaterial", glm::mat4(1)});
        Light moon;
        moon.type = LightType::Directional;
        moon.direction = {-0.3f, -1, -0.2f};
        moon.colour = {0.9f, 0.9f, 1.0f};
        m_renderer->submit(moon);
        return draw(camera, time);
    };
    Camera camera = Camera::lookAt({0, 3, 8}, {0, 0, -6});
    Image image = frame(camera, 0);
    test::expectMatchesBaseline(image, "water");
    Image later = frame(camera, 3);
    EXPECT_GT(compareImages(image, later, 2).fractionOverThreshold, 0.05); // the ripples scroll
    // Far (grazing) water is bluer, like the sky; near water shows the brownish bed.
    const std::uint8_t* far = image.at(80, 56);
    const std::uint8_t* near = image.at(80, 115);
    EXPECT_GT(int(far[2]) - int(far[0]), int(near[2]) - int(near[0]))
        << "far " << int(far[0]) << " " << int(far[1]) << " " << int(far[2]) << ", near "
        << int(near[0]) << " " << int(near[1]) << " " << int(near[2]);
}

TEST_F(Effects, LodCountersAndTrianglesFollowTheCameraDistance) {
    // Entities are not needed for this: the scene path is exercised through submitScene in
    // PlayWindowTest; here the renderer's counters must reflect what was drawn.
    m_renderer->beginFrame();
    m_renderer->submit(DrawItem{m_scene.torus, "", glm::mat4(1)});
    draw(test::LitScene::camera());
    EXPECT_EQ(m_renderer->statistics().trianglesDrawn, 48 * 24 * 2);
    m_renderer->beginFrame();
    m_renderer->submit(DrawItem{m_scene.box, "", glm::mat4(1)});
    draw(test::LitScene::camera());
    EXPECT_EQ(m_renderer->statistics().trianglesDrawn, 12);
}

} // namespace

namespace {

TEST_F(Effects, GlowMapsBloomAroundTheLantern) {
    MeshId lantern = m_renderer->uploadMesh(geometry::makeBox({0.6f, 0.9f, 0.6f}));
    auto frame = [&](bool glow) {
        m_renderer->setGlow(glow);
        m_renderer->beginFrame();
        m_renderer->submit(DrawItem{m_scene.floor, "Base/materials/Stone.kmaterial",
                                    glm::translate(glm::mat4(1), glm::vec3(0, -0.1f, 0))});
        m_renderer->submit(DrawItem{lantern, "Base/materials/RedLantern.kmaterial",
                                    glm::translate(glm::mat4(1), glm::vec3(0, 1.2f, 0))});
        return draw(Camera::lookAt({0, 1.5f, 5}, {0, 1.2f, 0}));
    };
    Image plain = frame(false);
    Image glowing = frame(true);
    test::expectMatchesBaseline(glowing, "glow");
    // Find the lantern's right edge on its middle row; just outside it the glow spills over.
    int row = kHeight / 2 - 2, edge = -1;
    for (int x = kWidth / 2; x < kWidth; ++x)
        if (plain.at(x, row)[0] > 100) edge = x;
    ASSERT_GT(edge, kWidth / 2);
    const std::uint8_t* outsidePlain = plain.at(edge + 3, row);
    const std::uint8_t* outsideGlow = glowing.at(edge + 3, row);
    EXPECT_GT(int(outsideGlow[0]), int(outsidePlain[0]) + 15);
    EXPECT_LT(compareImages(plain, glowing, 3).fractionOverThreshold,
              0.5); // the rest of the picture is unchanged
}

} // namespace

namespace {

// lighting.glsl is compiled per light budget (a few sizes, padded with black lights): the
// padding, the variant chosen and the order of light types must never change the picture.
TEST_F(Effects, LightBudgetsAndPaddingNeverChangeThePicture) {
    MeshId floor = m_renderer->uploadMesh(geometry::makeBox({12, 0.1f, 12}));
    Camera camera = Camera::lookAt({0, 9, 6}, {0, 0, 0});
    auto frame = [&](int extraBlackPoints, bool boxFirst) {
        m_renderer->beginFrame();
        m_renderer->submit(DrawItem{floor, "Base/materials/Stone.kmaterial"});
        Light box;
        box.type = LightType::Box;
        box.position = {2, 0.5f, 0};
        box.extents = {2, 1, 2};
        box.colour = {0.3f, 0.6f, 1};
        Light moon;
        moon.type = LightType::Directional;
        moon.direction = {0.3f, -1, 0.2f};
        moon.colour = {0.15f, 0.15f, 0.2f};
        if (boxFirst) m_renderer->submit(box);
        for (int i = 0; i < 5; ++i) {
            Light p;
            p.position = {-4 + 2.0f * float(i), 1.5f, float(i % 2) * 2 - 1};
            p.colour = {1, 0.8f - 0.1f * float(i), 0.5f};
            p.range = 5;
            m_renderer->submit(p);
        }
        for (int i = 0; i < extraBlackPoints; ++i) {
            Light p;
            p.position = {0, 1, 0};
            p.intensity = 0;
            m_renderer->submit(p);
        }
        m_renderer->submit(moon);
        if (!boxFirst) m_renderer->submit(box);
        Image image = draw(camera);
        EXPECT_EQ(m_renderer->statistics().lights, 7 + extraBlackPoints);
        return image;
    };
    Image five = frame(0, false); // 5 points: budget 6, one padded slot
    Image seven = frame(2, true); // 7 points: budget 8, another program variant
    Image twelve = frame(7, false);
    for (const Image* other : {&seven, &twelve}) {
        ImageDifference diff = compareImages(five, *other, 1);
        EXPECT_LE(diff.maxChannelDifference, 1);
        EXPECT_EQ(diff.fractionOverThreshold, 0);
    }
    // The lights are there at all: the lit floor is far brighter than ambient only.
    m_renderer->beginFrame();
    m_renderer->submit(DrawItem{floor, "Base/materials/Stone.kmaterial"});
    Image dark = draw(camera);
    EXPECT_GT(compareImages(five, dark, 10).fractionOverThreshold, 0.3);
}

} // namespace

namespace {

// Flip-book textures on lit materials (frames stacked vertically) start on their first frame
// when the item appears, whatever the clock says (the thesis's animated-texture problem).
TEST_F(Effects, LitFlipbookStartsOnItsFirstFrameAndAdvancesAtItsRate) {
    std::filesystem::path root =
        std::filesystem::temp_directory_path() / ("kage-flipbook-" + std::to_string(::getpid()));
    std::filesystem::create_directories(root / "Flip" / "materials");
    std::filesystem::create_directories(root / "Flip" / "textures");
    Image book;
    book.width = 8;
    book.height = 16;
    book.pixels.resize(8 * 16 * 4);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 8; ++x) {
            std::uint8_t* p = book.at(x, y);
            p[0] = y < 8 ? 230 : 20; // frame 0 (top): red; frame 1 (bottom): blue
            p[1] = 20;
            p[2] = y < 8 ? 20 : 230;
            p[3] = 255;
        }
    ASSERT_TRUE(savePng(book, (root / "Flip" / "textures" / "book.png").string()));
    std::ofstream(root / "Flip" / "materials" / "Book.kmaterial")
        << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
           "<material parent=\"Base/materials/Lit.kmaterial\">\n"
           "    <texture alias=\"diffuse\" file=\"Flip/textures/book.png\" frames=\"2\" "
           "fps=\"2\"/>\n"
           "</material>\n";
    m_files.addRoot(root.string());
    m_renderer->setAmbient({1, 1, 1});
    MeshId plane = m_renderer->planeMesh(3.5f, 3.5f);
    Camera camera = Camera::lookAt({0, 3, 0.01f}, {0, 0, 0});
    auto centre = [&](double start, double time) {
        m_renderer->beginFrame();
        m_renderer->submit(DrawItem{plane, "Flip/materials/Book.kmaterial", glm::mat4(1), start});
        Image image = draw(camera, time);
        const std::uint8_t* p = image.at(kWidth / 2, kHeight / 2);
        return glm::ivec3(p[0], p[1], p[2]);
    };
    auto red = [](glm::ivec3 c) { return c.r > 150 && c.b < 60; };
    auto blue = [](glm::ivec3 c) { return c.b > 150 && c.r < 60; };
    EXPECT_TRUE(red(centre(10.0, 10.0))) << "frame 0 when it appears, at any clock time";
    EXPECT_TRUE(red(centre(10.0, 10.4)));
    EXPECT_TRUE(blue(centre(10.0, 10.6))) << "frame 1 after 1 / fps";
    EXPECT_TRUE(red(centre(10.0, 11.1))) << "loops";
    EXPECT_TRUE(red(centre(10.6, 10.6))) << "a later item starts on its own first frame";
    MaterialTexture once;
    once.frames = 4;
    once.fps = 10;
    once.loop = false;
    EXPECT_EQ(flipbookFrame(once, 1.0, 0.5), 0);
    EXPECT_EQ(flipbookFrame(once, 1.0, 1.25), 2);
    EXPECT_EQ(flipbookFrame(once, 1.0, 9.0), 3); // holds its last frame
    std::filesystem::remove_all(root);
}

} // namespace
