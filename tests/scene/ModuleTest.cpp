#include "TestWorld.h"

#include "runtime/scene/Console.h"
#include "runtime/scene/Module.h"

#include <cstdlib>

using namespace kage;

TEST(Modules, AProjectModuleAddsTypesWithoutRebuilding) {
    setenv("KAGE_MODULE_PATH", (std::string(KAGE_BINARY_DIR) + "/modules").c_str(), 1);
    test::TestWorld world;
    EXPECT_FALSE(world.registries.componentTypes.find("Lantern"));
    core::Diagnostics d;
    ASSERT_TRUE(scene::loadModule(world.registries, "ReferenceExample", d)) << d.toString();
    EXPECT_TRUE(scene::loadModule(world.registries, "ReferenceExample", d)); // once only
    const scene::ComponentType* lantern = world.registries.componentTypes.find("Lantern");
    ASSERT_TRUE(lantern);
    EXPECT_EQ(lantern->module, "ReferenceExample");
    ASSERT_TRUE(world.registries.propertyTypes.find("angle"));
    world.addTemplate("P", R"(<template name="L"><component name="Lantern" type="Lantern">
        <property name="swing" value="370deg"/></component></template>)");
    scene::EntityManager entities(world.registries, world.templates);
    entities.create("P/L", "L1");
    scene::Console console(entities);
    EXPECT_EQ(console.execute("L1.Lantern.swing").output, "10");
    EXPECT_EQ(console.execute("L1.Lantern.Gust 0.5").output, "15");
}

TEST(Modules, MissingOrBrokenModulesAreReported) {
    test::TestWorld world;
    core::Diagnostics d;
    EXPECT_FALSE(scene::loadModule(world.registries, "NoSuchModule", d, {"p.kproject", 4, 5}));
    EXPECT_FALSE(scene::loadModule(world.registries, "../evil", d));
    EXPECT_EQ(d.errorCount(), 2);
    EXPECT_EQ(d.items()[0].location.line, 4);
}
