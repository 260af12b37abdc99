#include "TestWorld.h"

#include "runtime/scene/Scene.h"

using namespace kage;

namespace {

void addFamily(test::TestWorld& world) {
    world.addTemplate("P", R"(<template name="Root" complete="false">
        <component name="Transform" type="Transform"/>
        <component name="Light" type="Light"><property name="intensity" value="1"/><property name="range" value="5"/></component>
    </template>)");
    world.addTemplate("P", R"(<template name="Left"><parent name="P/Root"/>
        <component name="Light"><property name="intensity" value="2"/></component></template>)");
    world.addTemplate("P", R"(<template name="Right"><parent name="Root"/>
        <component name="Light"><property name="range" value="9"/></component>
        <component name="Sound" type="SoundSource"/></template>)");
    world.addTemplate(
        "P", R"(<template name="Both"><parent name="P/Left"/><parent name="P/Right"/></template>)");
}

} // namespace

TEST(Templates, DiamondInheritanceKeepsEachParentsOverrides) {
    test::TestWorld world;
    addFamily(world);
    core::Diagnostics d;
    const scene::ResolvedTemplate* both = world.templates.resolve("P/Both", d);
    ASSERT_TRUE(both) << d.toString();
    EXPECT_EQ(both->linearization,
              (std::vector<std::string>{"P/Root", "P/Left", "P/Right", "P/Both"}));
    ASSERT_EQ(both->components.size(), 3u);
    EXPECT_EQ(both->value("Light", "intensity")->decl.text,
              "2"); // Left's, not overwritten by Root via Right
    EXPECT_EQ(both->value("Light", "intensity")->fromTemplate, "P/Left");
    EXPECT_EQ(both->value("Light", "range")->decl.text, "9");
    EXPECT_TRUE(both->component("Sound"));
}

TEST(Templates, LaterParentsOverrideEarlierOnes) {
    test::TestWorld world;
    addFamily(world);
    world.addTemplate("P", R"(<template name="Bright"><parent name="P/Root"/>
        <component name="Light"><property name="range" value="50"/></component></template>)");
    world.addTemplate(
        "P",
        R"(<template name="Order1"><parent name="P/Bright"/><parent name="P/Right"/></template>)");
    world.addTemplate(
        "P",
        R"(<template name="Order2"><parent name="P/Right"/><parent name="P/Bright"/></template>)");
    core::Diagnostics d;
    EXPECT_EQ(world.templates.resolve("P/Order1", d)->value("Light", "range")->decl.text, "9");
    EXPECT_EQ(world.templates.resolve("P/Order2", d)->value("Light", "range")->decl.text, "50");
}

TEST(Templates, CyclesAreErrorsThatNameTheChain) {
    test::TestWorld world;
    world.addTemplate("P", R"(<template name="A"><parent name="P/B"/></template>)");
    world.addTemplate("P", R"(<template name="B"><parent name="P/C"/></template>)");
    world.addTemplate("P", R"(<template name="C"><parent name="P/A"/></template>)");
    core::Diagnostics d;
    EXPECT_FALSE(world.templates.resolve("P/A", d));
    EXPECT_NE(d.toString().find("template inheritance cycle: P/A → P/B → P/C → P/A"),
              std::string::npos)
        << d.toString();
}

TEST(Templates, CheckFindsUnknownParentsTypesPropertiesAndValues) {
    test::TestWorld world;
    world.addTemplate("P", R"(<template name="Bad">
        <parent name="P/Nope"/>
    </template>)");
    world.addTemplate("P", R"(<template name="Worse">
        <component name="L" type="Ligth"/>
        <component name="T" type="Transform"><property name="positon" value="1 2 3"/><property name="scale" value="1 2"/></component>
    </template>)");
    core::Diagnostics d;
    world.templates.check(d);
    std::string text = d.toString();
    EXPECT_NE(text.find("unknown parent template `P/Nope`"), std::string::npos) << text;
    EXPECT_NE(text.find("unknown component type `Ligth` — did you mean `Light`?"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("no property `positon` — did you mean `position`?"), std::string::npos)
        << text;
    EXPECT_NE(text.find("expected 3 numbers"), std::string::npos) << text;
}

TEST(Templates, OriginOfEveryValue) {
    test::TestWorld world;
    addFamily(world);
    scene::SceneEntity entity;
    entity.name = "E";
    entity.templateName = "P/Both";
    entity.setOverride("Light", "colour", "1 0 0 1");
    EXPECT_EQ(scene::valueOrigin(entity, "Light", "colour", world.templates).kind,
              scene::ValueOrigin::Kind::Override);
    scene::ValueOrigin intensity =
        scene::valueOrigin(entity, "Light", "intensity", world.templates);
    EXPECT_EQ(intensity.kind, scene::ValueOrigin::Kind::Template);
    EXPECT_EQ(intensity.templateName, "P/Left");
    EXPECT_EQ(scene::valueOrigin(entity, "Transform", "scale", world.templates).kind,
              scene::ValueOrigin::Kind::TypeDefault);
    EXPECT_EQ(scene::effectiveValueText(entity, "Transform", "scale", world.templates).value(),
              "1 1 1");
    EXPECT_EQ(scene::effectiveValueText(entity, "Light", "range", world.templates).value(), "9");
}

TEST(Templates, EditingATemplateReachesInstancesThatDidNotOverride) {
    test::TestWorld world;
    addFamily(world);
    scene::SceneEntity a, b;
    a.name = "A";
    a.templateName = b.templateName = "P/Left";
    b.name = "B";
    b.setOverride("Light", "intensity", "7");
    scene::EntityTemplate left = *world.templates.find("P/Left");
    left.values.front().text = "3";
    world.templates.put(left);
    EXPECT_EQ(scene::effectiveValueText(a, "Light", "intensity", world.templates).value(), "3");
    EXPECT_EQ(scene::effectiveValueText(b, "Light", "intensity", world.templates).value(), "7");
}

TEST(Templates, XmlRoundTrip) {
    std::string text = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                       "<template name=\"Lampshade\" complete=\"false\">\n"
                       "    <description>A lamp.</description>\n"
                       "    <parent name=\"Base/SimpleObject\"/>\n"
                       "    <component name=\"Light\" type=\"Light\">\n"
                       "        <property name=\"type\" value=\"box\"/>\n"
                       "    </component>\n"
                       "    <component name=\"Transform\">\n"
                       "        <property name=\"scale\" value=\"2 2 2\"/>\n"
                       "    </component>\n"
                       "</template>\n";
    core::Diagnostics d;
    auto doc = io::parseXml(text, "t.ktemplate", d);
    auto t = scene::templateFromXml(*doc, "Reference", d);
    ASSERT_TRUE(t);
    EXPECT_EQ(t->name, "Reference/Lampshade");
    EXPECT_FALSE(t->complete);
    EXPECT_EQ(io::writeXml(scene::templateToXml(*t)), text);
}
