// The AI module's component types: registered with their properties, ranges and serialization.
#include "runtime/ai/Agent.h"
#include "runtime/ai/Library.h"
#include "runtime/ai/Module.h"
#include "runtime/ai/PatrolRoute.h"
#include "runtime/io/Xml.h"
#include "runtime/scene/EntityManager.h"
#include "runtime/scene/Registry.h"
#include "runtime/scene/Template.h"
#include "tests/ai/AiTestSupport.h"

#include <gtest/gtest.h>

using namespace kage;

TEST(AiModule, RegistersAgentAIManagerPatrolRouteAndTheLibrary) {
    scene::Registries registries;
    ai::registerModule(registries);
    const scene::ComponentType* agent = registries.componentTypes.find("Agent");
    ASSERT_TRUE(agent);
    for (const char* property :
         {"table", "defaultState", "globalState", "thinkInterval", "sightRadius", "loseSightRadius",
          "peripheralHalfAngle", "lightThreshold", "hearingThreshold", "nearDistance",
          "farDistance", "astrayThreshold", "timedAlertDuration", "health", "lowHealthLevel",
          "faintDuration"}) {
        const scene::PropertyDesc* desc = agent->property(property);
        ASSERT_TRUE(desc) << property;
        EXPECT_FALSE(desc->doc.empty()) << property;
    }
    EXPECT_EQ(agent->property("peripheralHalfAngle")->max, 180.0);
    EXPECT_TRUE(registries.componentTypes.find("AIManager"));
    const scene::ComponentType* route = registries.componentTypes.find("PatrolRoute");
    ASSERT_TRUE(route);
    EXPECT_TRUE(route->load);
    EXPECT_TRUE(route->save);
    EXPECT_GE(registries.extension<ai::Library>().senseIndex("SenseSeePlayer"), 0);
}

TEST(AiModule, PatrolRouteWaypointsRoundTrip) {
    io::XmlElement element;
    element.name = "component";
    io::XmlElement& first = element.addChild("waypoint");
    first.set("position", "1 2 3");
    first.set("wait", "2");
    first.set("facing", "1 0 0");
    element.addChild("waypoint").set("position", "4 5 6");
    ai::PatrolRoute route;
    core::Diagnostics diagnostics;
    ai::PatrolRoute::load(route, element, diagnostics);
    ASSERT_FALSE(diagnostics.hasErrors()) << diagnostics.toString();
    ASSERT_EQ(route.waypoints.size(), 2u);
    EXPECT_EQ(route.waypoints[0].wait, 2.0f);
    EXPECT_EQ(route.waypoints[1].position, glm::vec3(4, 5, 6));
    io::XmlElement saved;
    ai::PatrolRoute::save(route, saved);
    ASSERT_EQ(saved.children.size(), 2u);
    EXPECT_EQ(saved.children[0].get("position", ""), "1 2 3");
    EXPECT_EQ(saved.children[0].get("facing", ""), "1 0 0");
    io::XmlElement bad;
    bad.addChild("waypoint").set("position", "1 2");
    ai::PatrolRoute::load(route, bad, diagnostics);
    EXPECT_TRUE(diagnostics.hasErrors());
}

TEST(AiModule, RouteTypesGiveTheNextWaypoint) {
    int direction = 1;
    EXPECT_EQ(ai::nextWaypoint(ai::RouteType::Circular, 3, 2, direction), 0);
    EXPECT_EQ(ai::nextWaypoint(ai::RouteType::Static, 3, 0, direction), 0);
    direction = 1;
    EXPECT_EQ(ai::nextWaypoint(ai::RouteType::Oscillating, 3, 1, direction), 2);
    EXPECT_EQ(ai::nextWaypoint(ai::RouteType::Oscillating, 3, 2, direction), 1);
    EXPECT_EQ(direction, -1);
    EXPECT_EQ(ai::nextWaypoint(ai::RouteType::Oscillating, 3, 0, direction), 1);
    EXPECT_EQ(direction, 1);
}

TEST(AiModule, AgentPropertiesAreBoundToTheAgentsMembersAndReachTheBrain) {
    scene::Registries registries;
    ai::registerModule(registries);
    scene::TemplateLibrary templates(registries);
    core::Diagnostics d;
    auto document = io::parseXml(R"(<template name="Guard"><component name="Agent" type="Agent">
        <property name="sightRadius" value="30"/><property name="thinkInterval" value="0.5"/>
        <property name="defaultState" value="StatePatrol"/></component></template>)",
                                 "P.ktemplate", d);
    ASSERT_TRUE(document) << d.toString();
    auto guard = scene::templateFromXml(*document, "P", d);
    ASSERT_TRUE(guard) << d.toString();
    templates.put(std::move(*guard));
    scene::EntityManager entities(registries, templates);
    auto* agent = entities.create("P/Guard", "G").find<ai::Agent>();
    ASSERT_TRUE(agent);
    // The registered defaults are the struct's initialisers; the template's values are members.
    const ai::AgentProperties defaults;
    const scene::ComponentType& type = agent->type();
    auto registered = [&](const char* name) {
        return float(std::get<double>(type.property(name)->defaultValue));
    };
    EXPECT_FLOAT_EQ(registered("hearingThreshold"), defaults.hearingThreshold);
    EXPECT_FLOAT_EQ(registered("fellowRadius"), defaults.fellowRadius);
    EXPECT_FLOAT_EQ(registered("thinkInterval"), 0.1f);
    EXPECT_EQ(type.property("globalState")->defaultValue,
              core::PropertyValue(std::string("StateGlobal")));
    EXPECT_FLOAT_EQ(agent->tunables().sightRadius, 30.0f);
    EXPECT_FLOAT_EQ(agent->tunables().farDistance, defaults.farDistance);
    EXPECT_FLOAT_EQ(agent->thinkInterval(), 0.5f);

    ai::test::TableFolder folder;
    std::string table = folder.write(
        "t.ssmap", ai::test::ssmap("defaults=\"StatePatrol\"",
                                   "<state name=\"StatePatrol\"><pair sense=\"SenseSeePlayer\" "
                                   "react=\"StateAlert\"/></state>"));
    ai::TableCatalog catalog;
    auto tables = ai::TableSet::compile(table, catalog, registries.extension<ai::Library>(), d);
    ASSERT_TRUE(tables) << d.toString();
    ASSERT_TRUE(agent->setTables(std::make_shared<const ai::TableSet>(std::move(*tables)), d))
        << d.toString();
    EXPECT_EQ(agent->currentState(), "StatePatrol"); // the bound defaultState
    EXPECT_FLOAT_EQ(agent->brain()->properties().sightRadius, 30.0f);
    // An edit through the component reaches the member and the brain's properties.
    agent->set("sightRadius", 42.0);
    EXPECT_FLOAT_EQ(agent->tunables().sightRadius, 42.0f);
    EXPECT_FLOAT_EQ(agent->brain()->properties().sightRadius, 42.0f);
    agent->set("lightThreshold", 0.75);
    EXPECT_FLOAT_EQ(agent->brain()->properties().lightThreshold, 0.75f);
    agent->set("thinkInterval", 2.0);
    EXPECT_FLOAT_EQ(agent->thinkInterval(), 2.0f);
}
