#pragma once

#include "runtime/scene/Entity.h"

#include <glm/vec3.hpp>

#include <vector>

namespace kage::ai {

/** One stop of a patrol route. */
struct Waypoint {
    glm::vec3 position{0.0f};
    float wait = 0.0f;      // seconds to stand here
    glm::vec3 facing{0.0f}; // direction to face while waiting; zero keeps the walking direction
};

enum class RouteType { Static, Circular, Oscillating };

/**
 * The waypoint after `index` on a route of `count` waypoints walked in `direction` (+1 or -1;
 * oscillating routes flip it at the ends). Static routes and routes of fewer than two waypoints
 * stay where they are.
 */
int nextWaypoint(RouteType type, int count, int index, int& direction);

/**
 * The PatrolRoute component: the waypoints StatePatrol walks. `static` stands at the first
 * waypoint, `circular` goes round (last → first), `oscillating` walks back and forth. Scenes
 * store the waypoints as children of the component element:
 * \code
 * <component type="PatrolRoute" name="Route">
 *     <property name="routeType" value="circular"/>
 *     <waypoint position="0 0 0" wait="2" facing="1 0 0"/>
 *     <waypoint position="5 0 0" wait="0"/>
 * </component>
 * \endcode
 * Walking it (steering along navmesh paths) is the gameplay and navigation work's; this
 * component holds the route and says which waypoint comes next.
 */
class PatrolRoute : public scene::Component {
public:
    std::vector<Waypoint> waypoints;

    RouteType routeType() const;
    /**
     * The waypoint after `index` when walking in `direction` (+1 or -1, which oscillating
     * routes flip at the ends). Returns `index` itself for static routes or fewer than two
     * waypoints.
     */
    int next(int index, int& direction) const;

    static void load(scene::Component& component, const io::XmlElement& element,
                     core::Diagnostics& diagnostics);
    static void save(const scene::Component& component, io::XmlElement& element);
};

} // namespace kage::ai
