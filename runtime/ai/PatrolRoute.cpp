#include "runtime/ai/PatrolRoute.h"

#include "runtime/core/Text.h"
#include "runtime/io/Xml.h"

#include <algorithm>

namespace kage::ai {

namespace {

std::optional<glm::vec3> parseVec3(const std::string& text) {
    auto value = core::parseValue(core::PropertyKind::Vec3, text);
    if (!value) return std::nullopt;
    return std::get<glm::vec3>(*value);
}

} // namespace

RouteType PatrolRoute::routeType() const {
    if (type().propertyIndex("routeType") < 0) return RouteType::Circular;
    const auto* value = std::get_if<core::EnumValue>(&get("routeType"));
    if (!value) return RouteType::Circular;
    if (value->name == "static") return RouteType::Static;
    if (value->name == "oscillating") return RouteType::Oscillating;
    return RouteType::Circular;
}

int PatrolRoute::next(int index, int& direction) const {
    return nextWaypoint(routeType(), int(waypoints.size()), index, direction);
}

int nextWaypoint(RouteType type, int count, int index, int& direction) {
    if (count < 2 || type == RouteType::Static)
        return count == 0 ? 0 : std::clamp(index, 0, count - 1);
    index = std::clamp(index, 0, count - 1);
    if (direction != 1 && direction != -1) direction = 1;
    if (type == RouteType::Circular) return (index + 1) % count;
    int following = index + direction;
    if (following < 0 || following >= count) {
        direction = -direction;
        following = index + direction;
    }
    return std::clamp(following, 0, count - 1);
}

void PatrolRoute::load(scene::Component& component, const io::XmlElement& element,
                       core::Diagnostics& diagnostics) {
    auto* route = dynamic_cast<PatrolRoute*>(&component);
    if (!route) return;
    route->waypoints.clear();
    for (const io::XmlElement* child : element.childrenNamed("waypoint")) {
        Waypoint waypoint;
        core::SourceLocation where{"", child->line, child->column};
        if (const io::XmlAttribute* position = child->attribute("position")) {
            if (auto v = parseVec3(position->value))
                waypoint.position = *v;
            else
                diagnostics.error({"", position->line, position->column},
                                  "waypoint position `" + position->value +
                                      "` is not three numbers");
        } else {
            diagnostics.error(where, "<waypoint> needs a `position`");
        }
        if (const io::XmlAttribute* wait = child->attribute("wait")) {
            auto seconds = core::parseDouble(wait->value);
            if (seconds && *seconds >= 0.0 && *seconds <= 3600.0)
                waypoint.wait = float(*seconds);
            else
                diagnostics.error({"", wait->line, wait->column},
                                  "waypoint wait `" + wait->value +
                                      "` is not a number of seconds (0..3600)");
        }
        if (const io::XmlAttribute* facing = child->attribute("facing")) {
            if (auto v = parseVec3(facing->value))
                waypoint.facing = *v;
            else
                diagnostics.error({"", facing->line, facing->column},
                                  "waypoint facing `" + facing->value + "` is not three numbers");
        }
        route->waypoints.push_back(waypoint);
    }
}

void PatrolRoute::save(const scene::Component& component, io::XmlElement& element) {
    const auto* route = dynamic_cast<const PatrolRoute*>(&component);
    if (!route) return;
    for (const Waypoint& waypoint : route->waypoints) {
        io::XmlElement& child = element.addChild("waypoint");
        child.set("position", core::formatValue(waypoint.position));
        child.set("wait", core::formatFloat(waypoint.wait));
        if (waypoint.facing != glm::vec3(0.0f))
            child.set("facing", core::formatValue(waypoint.facing));
    }
}

} // namespace kage::ai
