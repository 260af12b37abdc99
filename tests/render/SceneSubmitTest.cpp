// Scene -> draw lists: Mesh (with LOD by distance and hysteresis), Light, SoundHalo,
// SoundWave and Water components read from real entities, and the frame's counters.

#include "runtime/io/Xml.h"
#include "runtime/render/Module.h"
#include "runtime/scene/CoreTypes.h"
#include "runtime/scene/Entity.h"
#include "runtime/scene/EntityManager.h"
#include "runtime/scene/Registry.h"
#include "runtime/scene/Template.h"
#include "tests/render/RenderTestSupport.h"

using namespace kage;
using namespace kage::render;

namespace {

class SceneSubmit : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(test::sharedContext(96, 64).ok());
        scene::registerCoreTypes(m_registries);
        render::registerModule(m_registries);
        addTemplate(R"(<template name="Prop">
    <component name="Transform" type="Transform"/>
    <component name="Mesh" type="Mesh">
        <property name="mesh" value="Base/meshes/unit_box.obj"/>
        <property name="lod1Mesh" value="Reference/meshes/tetra.ply"/>
        <property name="lod1Distance" value="20"/>
        <property name="lodHysteresis" value="0.1"/>
    </component>
</template>)");
        addTemplate(R"(<template name="Lamp">
    <component name="Transform" type="Transform"/>
    <component name="Light" type="Light"/>
</template>)");
        addTemplate(R"(<template name="Footstep">
    <component name="Transform" type="Transform"/>
    <component name="Light" type="Light">
        <property name="type" value="box"/>
    </component>
    <component name="SoundHalo" type="SoundHalo">
        <property name="start" value="1"/>
        <property name="end" value="2"/>
    </component>
    <component name="SoundWave" type="SoundWave">
        <property name="startTime" value="1"/>
    </component>
</template>)");
        addTemplate(R"(<template name="Pond">
    <component name="Transform" type="Transform"/>
    <component name="Water" type="Water"/>
</template>)");
        m_entities = std::make_unique<scene::EntityManager>(m_registries, m_templates);
        m_renderer = std::make_unique<Renderer>(m_files);
        core::Diagnostics d;
        ASSERT_TRUE(m_renderer->initialize(d)) << d.toString();
        m_renderer->resize(96, 64);
    }
    void addTemplate(const std::string& xml) {
        core::Diagnostics d;
        auto document = io::parseXml(xml, "T.ktemplate", d);
        ASSERT_TRUE(document) << d.toString();
        auto t = scene::templateFromXml(*document, "T", d);
        ASSERT_TRUE(t) << d.toString();
        m_templates.put(std::move(*t));
    }
    const FrameStatistics& frame(glm::vec3 eye, double time = 0) {
        Camera camera = Camera::lookAt(eye, {0, 0, 0});
        core::Diagnostics d;
        m_renderer->beginFrame();
        m_renderer->submitScene(*m_entities, camera, time, d);
        m_renderer->render(camera, time, d);
        EXPECT_FALSE(d.hasErrors()) << d.toString();
        return m_renderer->statistics();
    }
    io::PackageFileSystem m_files = test::treePackages();
    scene::Registries m_registries;
    scene::TemplateLibrary m_templates{m_registries};
    std::unique_ptr<scene::EntityManager> m_entities;
    std::unique_ptr<Renderer> m_renderer;
};

TEST_F(SceneSubmit, MeshLodSwitchesWithHysteresisAndCountsTriangles) {
    m_entities->create("T/Prop", "Crate");
    EXPECT_EQ(frame({0, 0, 5}).trianglesDrawn, 12); // the box
    EXPECT_EQ(m_renderer->statistics().meshesPerLod[0], 1);
    EXPECT_EQ(frame({0, 0, 5}).meshesPerLod[0], 1) << "the last frame's count, not a running sum";
    EXPECT_EQ(frame({0, 0, 25}).trianglesDrawn, 4); // LOD 1: the tetrahedron
    EXPECT_EQ(m_renderer->statistics().meshesPerLod[1], 1);
    EXPECT_EQ(frame({0, 0, 19}).trianglesDrawn, 4);  // within the hysteresis band (needs < 18)
    EXPECT_EQ(frame({0, 0, 17}).trianglesDrawn, 12); // back to full detail
    m_entities->find("Crate")->component("Mesh")->set("visible", false);
    EXPECT_EQ(frame({0, 0, 5}).trianglesDrawn, 0);
}

TEST_F(SceneSubmit, AnEntityTakingADestroyedOnesNameStartsAfresh) {
    m_entities->create("T/Prop", "Crate");
    EXPECT_EQ(frame({0, 0, 25}).trianglesDrawn, 4);
    EXPECT_EQ(frame({0, 0, 19}).trianglesDrawn, 4); // the hysteresis keeps LOD 1
    const std::uint64_t first = m_entities->find("Crate")->serial();
    m_entities->destroy("Crate");
    m_entities->create("T/Prop", "Crate"); // the name again, another entity, no frame between
    EXPECT_NE(m_entities->find("Crate")->serial(), first);
    EXPECT_EQ(frame({0, 0, 19}).trianglesDrawn, 12) << "the new crate has no LOD history";
}

TEST_F(SceneSubmit, LightsHalosAndWavesComeFromTheirComponents) {
    m_entities->create("T/Lamp", "Lamp");
    m_entities->create("T/Footstep", "Step");
    EXPECT_EQ(frame({0, 5, 5}, 0.5).lights, 1); // the halo is off before it starts
    EXPECT_EQ(m_renderer->statistics().soundSources, 0);
    EXPECT_EQ(frame({0, 5, 5}, 1.5).lights, 2);
    EXPECT_EQ(m_renderer->statistics().soundSources, 1);
    EXPECT_EQ(frame({0, 5, 5}, 2.5).lights, 1);
}

TEST_F(SceneSubmit, WaterComponentDrawsAPlaneWithTheWaterMaterial) {
    m_entities->create("T/Pond", "Pond");
    const FrameStatistics& stats = frame({0, 3, 6});
    EXPECT_EQ(stats.drawCalls, 1);
    EXPECT_EQ(stats.trianglesDrawn, 2);
}

} // namespace

#include "runtime/render/Particles.h"

namespace {

TEST_F(SceneSubmit, ParticleSystemsFollowTheirEntitiesAndOutliveThem) {
    addTemplate(R"(<template name="Torch">
    <component name="Transform" type="Transform"/>
    <component name="ParticleSystem" type="ParticleSystem">
        <property name="preset" value="torch"/>
    </component>
</template>)");
    m_entities->create("T/Torch", "Torch1");
    ParticleWorld world;
    for (int i = 0; i < 30; ++i) {
        syncParticles(*m_entities, world);
        world.update(1.0f / 60);
    }
    EXPECT_EQ(world.size(), 1u);
    std::size_t burning = world.particleCount();
    EXPECT_GT(burning, 10u);
    m_entities->destroy("Torch1");
    syncParticles(*m_entities, world);
    world.update(1.0f / 60);
    EXPECT_GT(world.particleCount(), 0u); // the flames finish their lives
    for (int i = 0; i < 120; ++i) {
        syncParticles(*m_entities, world);
        world.update(1.0f / 60);
    }
    EXPECT_EQ(world.particleCount(), 0u);
    EXPECT_EQ(world.size(), 0u);
}

} // namespace
