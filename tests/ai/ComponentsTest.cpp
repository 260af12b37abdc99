// The AI module's component types: registered with their properties, ranges and serialization.
#include "runtime/ai/Library.h"
#include "runtime/ai/Module.h"
#include "runtime/ai/PatrolRoute.h"
#include "runtime/io/Xml.h"
#include "runtime/scene/Registry.h"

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
