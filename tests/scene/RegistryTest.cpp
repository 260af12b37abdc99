#include "TestWorld.h"

#include "runtime/ai/Agent.h"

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

namespace {

enum class Mode { Walk, Run };

struct Tunables {
    float speed = 0;
};

/** A component class whose properties are bound to members: what typed code reads. */
struct Mover : scene::Component {
    Mode mode = Mode::Walk;
    glm::vec3 target{0.0f};
    int laps = 0;
    std::string label;
    Tunables tunables;
    int changes = 0;
    float speedSeenByOnChange = -1;
    void onPropertyChanged(int) override {
        ++changes;
        speedSeenByOnChange = tunables.speed;
    }
};

void registerMover(scene::Registries& registries) {
    registries.component("Mover", "Moves.")
        .instances<Mover>()
        .property("mode", "enum", "run", "Gait.")
        .values({"walk", "run"})
        .bind(&Mover::mode)
        .property("target", "vec3", "1 2 3", "Goal.")
        .bind(&Mover::target)
        .property("laps", "int", "4", "Laps.")
        .bind(&Mover::laps)
        .property("label", "string", "go", "Label.")
        .bind(&Mover::label)
        .property("speed", "float", "1.5", "Speed.")
        .bind(&Mover::tunables, &Tunables::speed)
        .done();
}

} // namespace

TEST(Registry, BoundPropertiesKeepTheirMembersEqualToTheValues) {
    test::TestWorld world;
    registerMover(world.registries);
    world.addTemplate("P", R"(<template name="Runner"><component name="Move" type="Mover">
        <property name="laps" value="9"/></component></template>)");
    scene::EntityManager entities(world.registries, world.templates);
    scene::Entity& runner = entities.create("P/Runner", "R");
    auto* mover = runner.find<Mover>();
    ASSERT_TRUE(mover);
    EXPECT_EQ(runner.find<ai::Agent>(), nullptr);
    // Defaults and the template's values are in the members from the start.
    EXPECT_EQ(mover->mode, Mode::Run);
    EXPECT_EQ(mover->target, glm::vec3(1, 2, 3));
    EXPECT_EQ(mover->laps, 9);
    EXPECT_EQ(mover->label, "go");
    EXPECT_FLOAT_EQ(mover->tunables.speed, 1.5f);
    // Every later set() writes the member before onPropertyChanged sees it.
    mover->set("speed", 4.0);
    EXPECT_FLOAT_EQ(mover->tunables.speed, 4.0f);
    EXPECT_FLOAT_EQ(mover->speedSeenByOnChange, 4.0f);
    mover->set("mode", core::EnumValue{"walk"});
    EXPECT_EQ(mover->mode, Mode::Walk);
    mover->set("label", std::string("stop"));
    EXPECT_EQ(mover->label, "stop");
}

TEST(Registry, BindingToAClassTheTypeDoesNotMakeIsRefused) {
    scene::Registries registries;
    EXPECT_THROW(registries.component("Wrong", "Plain components have no members.")
                     .property("laps", "int", "1", "Laps.")
                     .bind(&Mover::laps)
                     .done(),
                 core::Error);
}
