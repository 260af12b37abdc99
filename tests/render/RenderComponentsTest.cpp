// The Render module's component types as classes: every property the renderer, the play view
// and the particles read is bound to a member, with the registered names, types, defaults and
// ranges unchanged; the light level is read from the Light components below the renderer.

#include "runtime/engine/Engine.h"
#include "runtime/lighting/LightComponents.h"
#include "runtime/render/Components.h"
#include "runtime/scene/EntityManager.h"
#include "tests/scene/TestWorld.h"

#include <gtest/gtest.h>

using namespace kage;

namespace {

TEST(RenderComponents, KeepTheirPropertiesAsRegisteredBefore) {
    test::TestWorld world;
    const scene::ComponentType* mesh = world.registries.componentTypes.find("Mesh");
    ASSERT_TRUE(mesh);
    EXPECT_EQ(mesh->propertyNames(),
              (std::vector<std::string>{"mesh", "material", "castShadows", "visible", "lod1Mesh",
                                        "lod1Distance", "lod2Mesh", "lod2Distance", "lod3Mesh",
                                        "lod3Distance", "lodHysteresis"}));
    EXPECT_EQ(mesh->property("lod2Distance")->defaultValue, core::PropertyValue(40.0));
    EXPECT_EQ(mesh->property("lod3Distance")->max, 100000.0);
    EXPECT_EQ(mesh->property("lod1Mesh")->type, "asset");
    const scene::ComponentType* light = world.registries.componentTypes.find("Light");
    ASSERT_TRUE(light);
    EXPECT_EQ(light->property("type")->enumValues,
              (std::vector<std::string>{"point", "box", "directional"}));
    EXPECT_EQ(light->property("range")->defaultValue, core::PropertyValue(10.0));
    const scene::ComponentType* particles = world.registries.componentTypes.find("ParticleSystem");
    ASSERT_TRUE(particles);
    EXPECT_EQ(particles->property("preset")->enumValues,
              (std::vector<std::string>{"waterfall", "waterfallMist", "clouds", "lakeMist", "torch",
                                        "blood", "woodChips", "sawdust"}));
    EXPECT_EQ(world.registries.componentTypes.find("Camera")->property("near")->min, 0.001);
}

TEST(RenderComponents, MembersFollowTheTemplateAndEveryEdit) {
    test::TestWorld world;
    world.addTemplate("P", R"(<template name="Lamp">
        <component name="Transform" type="Transform"><property name="position" value="0 3 0"/></component>
        <component name="Mesh" type="Mesh">
            <property name="mesh" value="Base/meshes/a.obj"/>
            <property name="lod2Mesh" value="Base/meshes/c.obj"/>
            <property name="lod2Distance" value="55"/>
        </component>
        <component name="Light" type="Light">
            <property name="type" value="box"/><property name="extents" value="2 1 2"/>
            <property name="colour" value="1 0 0 1"/>
        </component>
        <component name="Sound" type="SoundHalo"><property name="end" value="4"/></component>
        <component name="Fire" type="ParticleSystem"><property name="preset" value="blood"/></component>
        <component name="Eye" type="Camera"><property name="follow" value="@Player.Transform"/></component>
    </template>)");
    scene::EntityManager entities(world.registries, world.templates);
    scene::Entity& lamp = entities.create("P/Lamp", "L");
    auto* mesh = lamp.find<render::MeshComponent>();
    ASSERT_TRUE(mesh);
    EXPECT_EQ(mesh->mesh, "Base/meshes/a.obj");
    EXPECT_EQ(mesh->lods[0].mesh, "");
    EXPECT_FLOAT_EQ(mesh->lods[0].distance, 20.0f);
    EXPECT_EQ(mesh->lods[1].mesh, "Base/meshes/c.obj");
    EXPECT_FLOAT_EQ(mesh->lods[1].distance, 55.0f);
    EXPECT_FLOAT_EQ(mesh->lods[2].distance, 60.0f);
    EXPECT_FLOAT_EQ(mesh->lodHysteresis, 0.1f);
    mesh->set("lod3Mesh", core::AssetPath{"Base/meshes/d.obj"});
    mesh->set("visible", false);
    EXPECT_EQ(mesh->lods[2].mesh, "Base/meshes/d.obj");
    EXPECT_FALSE(mesh->visible);

    auto* light = lamp.find<render::LightComponent>();
    ASSERT_TRUE(light);
    EXPECT_EQ(light->type, geometry::LightType::Box);
    EXPECT_EQ(light->extents, glm::vec3(2, 1, 2));
    EXPECT_EQ(light->colour, (core::Colour{1, 0, 0, 1}));
    light->set("type", core::EnumValue{"directional"});
    EXPECT_EQ(light->type, geometry::LightType::Directional);
    auto* halo = lamp.find<render::SoundHaloComponent>();
    ASSERT_TRUE(halo);
    EXPECT_DOUBLE_EQ(halo->halo.end, 4.0);
    EXPECT_EQ(halo->halo.endExtents, glm::vec3(6, 2, 6)); // the registered default
    auto* fire = lamp.find<render::ParticleSystemComponent>();
    ASSERT_TRUE(fire);
    EXPECT_EQ(fire->preset, "blood");
    EXPECT_FLOAT_EQ(fire->rate, -1.0f);
    auto* eye = lamp.find<render::CameraComponent>();
    ASSERT_TRUE(eye);
    EXPECT_EQ(eye->follow.entity, "Player");
    EXPECT_FLOAT_EQ(eye->nearPlane, 0.1f);
}

TEST(RenderComponents, TheLightLevelComesFromLightComponentsWithoutTheRenderer) {
    test::TestWorld world;
    world.addTemplate("P", R"(<template name="Lamp">
        <component name="Transform" type="Transform"><property name="position" value="0 0 3"/></component>
        <component name="Light" type="Light"><property name="range" value="6"/></component>
    </template>)");
    world.addTemplate("P", R"(<template name="Halo">
        <component name="Transform" type="Transform"/>
        <component name="Light" type="Light"><property name="intensity" value="5"/></component>
        <component name="Sound" type="SoundHalo"><property name="end" value="10"/></component>
    </template>)");
    scene::EntityManager entities(world.registries, world.templates);
    scene::Entity& lamp = entities.create("P/Lamp", "L");
    entities.create("P/Halo", "H"); // a sound halo is not light
    const glm::vec3 none(0);
    EXPECT_NEAR(lighting::lightLevelAt(entities, {0, 0, 0}, 1.0, none), 0.25f, 1e-5f);
    ASSERT_EQ(lighting::collectLights(entities, 1.0).size(), 2u);  // the halo is drawn...
    EXPECT_TRUE(lighting::collectLights(entities, 1.0)[1].halo);   // ...as a halo
    EXPECT_EQ(lighting::collectLights(entities, 11.0).size(), 1u); // and is off after its end
    lamp.component("Light")->set("range", 3.0);
    EXPECT_NEAR(lighting::lightLevelAt(entities, {0, 0, 0}, 1.0, none), 0.0f, 1e-5f);
    lamp.component("Light")->set("intensity", 0.0);
    lamp.component("Light")->set("range", 6.0);
    EXPECT_NEAR(lighting::lightLevelAt(entities, {0, 0, 0}, 1.0, glm::vec3(0.2f)), 0.2f, 1e-5f);
}

} // namespace
