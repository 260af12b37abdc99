#include "TestWorld.h"

using namespace kage;

TEST(Registry, ComponentTypesDescribeTheirProperties) {
    test::TestWorld world;
    const scene::ComponentType* light = world.registries.componentTypes.find("Light");
    ASSERT_TRUE(light);
    const scene::PropertyDesc* type = light->property("type");
    ASSERT_TRUE(type);
    EXPECT_EQ(type->type, "enum");
    EXPECT_EQ(type->enumValues, (std::vector<std::string>{"point", "box", "directional"}));
    EXPECT_EQ(std::get<core::EnumValue>(type->defaultValue).name, "point");
    EXPECT_FALSE(type->doc.empty());
    for (const char* name : {"Transform", "Mesh", "Light", "SoundSource", "Camera", "PlayerStart",
                             "TriggerVolume", "RigidBody", "PhysicsWorld", "Health", "Score"})
        EXPECT_TRUE(world.registries.componentTypes.find(name)) << name;
    const scene::ComponentType* mesh = world.registries.componentTypes.find("Mesh");
    EXPECT_TRUE(mesh->property("lod1Mesh"));
    EXPECT_TRUE(mesh->property("lod3Distance"));
}

TEST(Registry, ParsingChecksRangesAndEnumValues) {
    test::TestWorld world;
    const scene::ComponentType* light = world.registries.componentTypes.find("Light");
    std::string error;
    EXPECT_FALSE(
        world.registries.propertyTypes.parse("enum", "bxo", &error, light->property("type")));
    EXPECT_NE(error.find("did you mean `box`"), std::string::npos);
    EXPECT_FALSE(
        world.registries.propertyTypes.parse("float", "-1", &error, light->property("intensity")));
    EXPECT_NE(error.find("outside the range"), std::string::npos);
    EXPECT_TRUE(
        world.registries.propertyTypes.parse("float", "3", &error, light->property("intensity")));
}

TEST(Registry, ProgrammersAddPropertyTypesAndComponentTypes) {
    scene::Registries registries;
    scene::PropertyType percent;
    percent.name = "percent";
    percent.kind = core::PropertyKind::Float;
    percent.parse = [](std::string_view text,
                       std::string* error) -> std::optional<core::PropertyValue> {
        if (text.empty() || text.back() != '%') {
            if (error) *error = "write a percentage like 50%";
            return std::nullopt;
        }
        auto v = core::parseDouble(text.substr(0, text.size() - 1));
        if (!v) return std::nullopt;
        return core::PropertyValue(*v / 100.0);
    };
    percent.format = [](const core::PropertyValue& v) {
        return core::formatNumber(std::get<double>(v) * 100) + "%";
    };
    registries.propertyTypes.add(percent);
    registries.component("Stealth", "How hidden a character is.")
        .property("visibility", "percent", "25%", "How visible.")
        .done();
    const scene::ComponentType* stealth = registries.componentTypes.find("Stealth");
    ASSERT_TRUE(stealth);
    EXPECT_DOUBLE_EQ(std::get<double>(stealth->property("visibility")->defaultValue), 0.25);
    EXPECT_THROW(registries.component("Stealth", "again").done(), core::Error);
    EXPECT_THROW(registries.component("Bad", "").property("x", "percent", "25", "").done(),
                 core::Error);
    EXPECT_THROW(registries.component("Bad2", "").property("x", "nosuchtype", "1", "").done(),
                 core::Error);
}

TEST(Events, TypedEntityAndGlobalBuses) {
    struct Spotted {
        int guard;
    };
    scene::EventBus bus;
    int sum = 0;
    {
        auto subscription = bus.subscribe<Spotted>([&](const Spotted& e) { sum += e.guard; });
        bus.emit(Spotted{2});
        bus.emit(3); // another type: nobody listens
        EXPECT_EQ(bus.subscriberCount<Spotted>(), 1u);
    }
    bus.emit(Spotted{5});
    EXPECT_EQ(sum, 2);
    EXPECT_EQ(bus.subscriberCount<Spotted>(), 0u);
}
