#include "editor/model/LevelEdits.h"

#include "editor/model/Document.h"
#include "editor/model/Text.h"

#include "runtime/core/Property.h"
#include "runtime/core/Text.h"
#include "runtime/geometry/LevelOfDetail.h"

#include <algorithm>
#include <cmath>

namespace kage::studio::model {

namespace {

template <class T> std::optional<T> parsed(const QString& text, core::PropertyKind kind) {
    auto value = core::parseValue(kind, toStd(text));
    if (!value || !std::holds_alternative<T>(*value)) return std::nullopt;
    return std::get<T>(*value);
}

/**
 * Float tolerance of "unchanged" (relative, at least absolute for small values): a file's `2.50`
 * and the tool's 2.5f are the same, and float noise of a round trip is no edit.
 */
constexpr float kSameTolerance = 1e-5f;

bool same(float a, float b) {
    return std::abs(a - b) <= kSameTolerance * std::max({1.0f, std::abs(a), std::abs(b)});
}
bool same(const glm::vec3& a, const glm::vec3& b) {
    return same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z);
}
/** The same rotation: a stored quaternion need not be of unit length nor the shortest sign. */
bool same(glm::quat a, glm::quat b) {
    if (glm::length(a) < 1e-6f || glm::length(b) < 1e-6f) return a == b;
    a = glm::normalize(a);
    b = glm::normalize(b);
    if (glm::dot(a, b) < 0) b = -b;
    return same(a.w, b.w) && same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z);
}

/**
 * Sets `component.property` of `entity` to `value` when the effective value differs from it.
 * The comparison is of parsed values, not texts: the file keeps its own spelling of a value the
 * tool did not change (`0.9962 -0.0872 0 0` stays, though the canonical text differs).
 */
template <class T>
void setIfChanged(const Document& document, const QString& name, scene::SceneEntity& entity,
                  const QString& component, const char* property, const T& value,
                  core::PropertyKind kind) {
    auto current = parsed<T>(document.valueText(name, component, property), kind);
    if (current && same(*current, value)) return;
    entity.setOverride(toStd(component), property, core::formatValue(value));
}

bool posesInto(const Document& document, const QString& name, const Pose& p,
               scene::SceneEntity& after) {
    QString transform = componentOfType(document, name, "Transform");
    if (transform.isEmpty()) return false;
    setIfChanged(document, name, after, transform, "position", p.position,
                 core::PropertyKind::Vec3);
    setIfChanged(document, name, after, transform, "rotation", glm::normalize(p.rotation),
                 core::PropertyKind::Quat);
    setIfChanged(document, name, after, transform, "scale", p.scale, core::PropertyKind::Vec3);
    return true;
}

std::optional<glm::vec3> vec3Attribute(const io::XmlElement& element, const char* name) {
    auto text = element.get(name);
    if (!text) return std::nullopt;
    auto value = core::parseValue(core::PropertyKind::Vec3, *text);
    if (!value) return std::nullopt;
    return std::get<glm::vec3>(*value);
}

} // namespace

QString componentOfType(const Document& document, const QString& entity, const QString& typeName) {
    for (const ComponentInfo& c : document.components(entity))
        if (c.typeName == typeName) return c.name;
    return {};
}

std::optional<Pose> pose(const Document& document, const QString& entity) {
    QString transform = componentOfType(document, entity, "Transform");
    if (transform.isEmpty()) return std::nullopt;
    Pose p;
    p.position = parsed<glm::vec3>(document.valueText(entity, transform, "position"),
                                   core::PropertyKind::Vec3)
                     .value_or(glm::vec3(0.0f));
    p.rotation = parsed<glm::quat>(document.valueText(entity, transform, "rotation"),
                                   core::PropertyKind::Quat)
                     .value_or(glm::quat(1, 0, 0, 0));
    p.scale =
        parsed<glm::vec3>(document.valueText(entity, transform, "scale"), core::PropertyKind::Vec3)
            .value_or(glm::vec3(1.0f));
    return p;
}

/** True when an edit would store exactly the overrides the entity has (a click, not a drag). */
static bool sameOverrides(const scene::SceneEntity& before, const scene::SceneEntity& after) {
    return after.overrides.size() == before.overrides.size() &&
           std::equal(after.overrides.begin(), after.overrides.end(), before.overrides.begin(),
                      [](const scene::ValueDecl& a, const scene::ValueDecl& b) {
                          return a.key() == b.key() && a.text == b.text;
                      });
}

bool setPose(Document& document, const QString& entity, const Pose& p, const QString& text,
             const QString& mergeKey) {
    const scene::SceneEntity* e = document.entity(entity);
    if (!e) return false;
    scene::SceneEntity after = *e;
    if (!posesInto(document, entity, p, after)) return false;
    if (sameOverrides(*e, after)) return true; // nothing moved
    return document.editEntity(entity, after, text, mergeKey);
}

bool setPoses(Document& document, const std::vector<std::pair<QString, Pose>>& poses,
              const QString& text) {
    if (poses.size() == 1)
        return setPose(document, poses.front().first, poses.front().second, text);
    document.undoStack().beginMacro(text);
    bool ok = true;
    for (const auto& [name, p] : poses)
        ok = setPose(document, name, p, text) && ok;
    document.undoStack().endMacro();
    return ok;
}

std::optional<TriggerBox> triggerBox(const Document& document, const QString& entity) {
    QString trigger = componentOfType(document, entity, "TriggerVolume");
    auto p = pose(document, entity);
    if (trigger.isEmpty() || !p) return std::nullopt;
    TriggerBox box;
    box.position = p->position;
    box.rotation = p->rotation;
    box.extents =
        parsed<glm::vec3>(document.valueText(entity, trigger, "extents"), core::PropertyKind::Vec3)
            .value_or(glm::vec3(1.0f));
    return box;
}

bool setTriggerBox(Document& document, const QString& entity, const TriggerBox& box,
                   const QString& mergeKey) {
    const scene::SceneEntity* e = document.entity(entity);
    QString trigger = componentOfType(document, entity, "TriggerVolume");
    auto current = pose(document, entity);
    if (!e || trigger.isEmpty() || !current) return false;
    scene::SceneEntity after = *e;
    Pose p = *current;
    p.position = box.position;
    p.rotation = box.rotation;
    posesInto(document, entity, p, after);
    glm::vec3 extents = glm::max(box.extents, glm::vec3(0.0f));
    setIfChanged(document, entity, after, trigger, "extents", extents, core::PropertyKind::Vec3);
    if (sameOverrides(*e, after)) return true; // the widget was clicked, nothing changed
    return document.editEntity(entity, after, QStringLiteral("Edit trigger volume %1").arg(entity),
                               mergeKey);
}

std::vector<ai::Waypoint> waypoints(const Document& document, const QString& entity,
                                    const QString& component) {
    std::vector<ai::Waypoint> result;
    const scene::SceneEntity* e = document.entity(entity);
    if (!e) return result;
    std::string name = toStd(component);
    for (const scene::SceneComponent& c : e->components) {
        if (c.name != name) continue;
        for (const io::XmlElement* child : c.custom.childrenNamed("waypoint")) {
            ai::Waypoint w;
            w.position = vec3Attribute(*child, "position").value_or(glm::vec3(0.0f));
            w.facing = vec3Attribute(*child, "facing").value_or(glm::vec3(0.0f));
            if (auto wait = child->get("wait"))
                if (auto seconds = core::parseDouble(*wait)) w.wait = float(*seconds);
            result.push_back(w);
        }
    }
    return result;
}

bool setWaypoints(Document& document, const QString& entity, const QString& component,
                  const std::vector<ai::Waypoint>& list, const QString& text,
                  const QString& mergeKey) {
    const scene::SceneEntity* e = document.entity(entity);
    bool isRoute = false;
    for (const ComponentInfo& c : document.components(entity))
        isRoute = isRoute || (c.name == component && c.typeName == "PatrolRoute");
    if (!e || !isRoute) return false;
    scene::SceneEntity after = *e;
    std::string name = toStd(component);
    auto it = std::find_if(after.components.begin(), after.components.end(),
                           [&](const scene::SceneComponent& c) { return c.name == name; });
    if (it == after.components.end()) { // a template's component gets a section for its content
        scene::SceneComponent section;
        section.name = name;
        section.custom.name = "component";
        after.components.push_back(std::move(section));
        it = after.components.end() - 1;
    }
    // Other custom children stay; the waypoints are rewritten in place of the old ones.
    auto& children = it->custom.children;
    auto firstWaypoint =
        std::find_if(children.begin(), children.end(),
                     [](const io::XmlElement& c) { return !c.isComment && c.name == "waypoint"; });
    std::size_t at = std::size_t(firstWaypoint - children.begin());
    std::erase_if(children,
                  [](const io::XmlElement& c) { return !c.isComment && c.name == "waypoint"; });
    at = std::min(at, children.size());
    std::vector<io::XmlElement> written;
    for (const ai::Waypoint& w : list) {
        io::XmlElement child;
        child.name = "waypoint";
        child.set("position", core::formatValue(w.position));
        child.set("wait", core::formatFloat(w.wait));
        if (w.facing != glm::vec3(0.0f)) child.set("facing", core::formatValue(w.facing));
        written.push_back(std::move(child));
    }
    children.insert(children.begin() + std::ptrdiff_t(at), written.begin(), written.end());
    // An emptied section of a template's component with no overrides is dropped again.
    if (it->type.empty() && children.empty() &&
        std::none_of(after.overrides.begin(), after.overrides.end(),
                     [&](const scene::ValueDecl& v) { return v.component == name; }))
        after.components.erase(it);
    return document.editEntity(entity, after, text, mergeKey);
}

ai::RouteType routeType(const Document& document, const QString& entity, const QString& component) {
    QString type = document.valueText(entity, component, "routeType");
    if (type == "static") return ai::RouteType::Static;
    if (type == "oscillating") return ai::RouteType::Oscillating;
    return ai::RouteType::Circular;
}

QStringList routesOfGuard(const Document& document, const QString& guard) {
    QStringList routes;
    auto components = document.components(guard);
    for (const ComponentInfo& c : components)
        if (c.typeName == "PatrolRoute") routes << guard;
    for (const ComponentInfo& c : components) {
        if (c.typeName != "Agent" || !c.type) continue;
        for (const scene::PropertyDesc& property : c.type->properties) {
            QString text = document.valueText(guard, c.name, toQt(property.name)).trimmed();
            if (text.startsWith('@')) text = text.mid(1).section('.', 0, 0);
            if (text.isEmpty() || text == guard || routes.contains(text) ||
                !document.contains(text))
                continue;
            if (!componentOfType(document, text, "PatrolRoute").isEmpty()) routes << text;
        }
    }
    return routes;
}

float hearingRadius(float hearingThreshold) {
    return kNoiseRange * std::clamp(1.0f - hearingThreshold, 0.0f, 1.0f);
}

LodSwitching lodSwitching(const std::function<std::string(const std::string& property)>& text) {
    LodSwitching lod;
    for (int level = 1; level <= 3; ++level) {
        std::string n = std::to_string(level);
        auto from = core::parseDouble(text("lod" + n + "Distance"));
        lod.distances[std::size_t(level - 1)] = float(from.value_or(20.0 * level));
        if (!text("lod" + n + "Mesh").empty() && lod.levels == level - 1) lod.levels = level;
    }
    return lod;
}

int lodLevel(const LodSwitching& lod, double distance) {
    // From level 0 the hysteresis never applies: it only holds a coarser level on the way back.
    return geometry::selectLevelOfDetail(float(distance), 0, lod.distances, lod.levels, 0.0f);
}

int lodLevel(const Document& document, const QString& entity, double distance) {
    QString mesh = componentOfType(document, entity, "Mesh");
    if (mesh.isEmpty()) return -1;
    return lodLevel(lodSwitching([&](const std::string& property) {
                        return toStd(document.valueText(entity, mesh, toQt(property)));
                    }),
                    distance);
}

QString placeTemplate(Document& document, const QString& templateName, const glm::vec3& position,
                      QString* error) {
    const scene::EntityTemplate* t = document.templates().find(toStd(templateName));
    if (!t || !t->complete) {
        if (error)
            *error = t ? QStringLiteral("template `%1` is only a parent and cannot be placed")
                             .arg(templateName)
                       : QStringLiteral("unknown template `%1`").arg(templateName);
        return {};
    }
    document.undoStack().beginMacro(QStringLiteral("Place %1").arg(templateName));
    QString name = document.createEntity(templateName, error);
    if (!name.isEmpty()) {
        if (auto p = pose(document, name)) {
            Pose placed = *p;
            placed.position = position;
            setPose(document, name, placed, QStringLiteral("Move %1").arg(name));
        }
    }
    document.undoStack().endMacro();
    if (!name.isEmpty()) document.setSelection({name});
    return name;
}

double snapped(double value, double step) {
    return step > 0 ? std::round(value / step) * step : value;
}

} // namespace kage::studio::model
