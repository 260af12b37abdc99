#include "runtime/scene/Scene.h"

#include "runtime/core/Text.h"
#include "runtime/io/KageFile.h"
#include "runtime/io/PackageFileSystem.h"
#include "runtime/scene/CommandCheck.h"
#include "runtime/scene/Registry.h"

#include <algorithm>
#include <set>

namespace kage::scene {

const ValueDecl* SceneEntity::override(std::string_view component,
                                       std::string_view property) const {
    for (const ValueDecl& v : overrides)
        if (v.component == component && v.property == property) return &v;
    return nullptr;
}

bool SceneEntity::setOverride(std::string_view component, std::string_view property,
                              std::string text) {
    for (ValueDecl& v : overrides) {
        if (v.component == component && v.property == property) {
            if (v.text == text) return false;
            v.text = std::move(text);
            return true;
        }
    }
    overrides.push_back({std::string(component), std::string(property), std::move(text), {}});
    return true;
}

bool SceneEntity::clearOverride(std::string_view component, std::string_view property) {
    auto it = std::find_if(overrides.begin(), overrides.end(), [&](const ValueDecl& v) {
        return v.component == component && v.property == property;
    });
    if (it == overrides.end()) return false;
    overrides.erase(it);
    return true;
}

SceneEntity* SceneDescription::find(std::string_view entityName) {
    for (auto* list : {&primary, &entities})
        for (SceneEntity& e : *list)
            if (e.name == entityName) return &e;
    return nullptr;
}

const SceneEntity* SceneDescription::find(std::string_view entityName) const {
    return const_cast<SceneDescription*>(this)->find(entityName);
}

std::vector<std::string> SceneDescription::entityNames() const {
    std::vector<std::string> names;
    for (const auto* list : {&primary, &entities})
        for (const SceneEntity& e : *list)
            names.push_back(e.name);
    return names;
}

namespace {

SceneEntity entityFromXml(const io::XmlDocument& document, const io::XmlElement& element) {
    SceneEntity entity;
    entity.name = element.get("name", "");
    entity.templateName = element.get("template", "");
    entity.where = document.locate(element);
    for (const io::XmlElement& child : element.children)
        if (child.isComment) entity.comments.push_back(child.text);
    for (const io::XmlElement* section : element.childrenNamed("component")) {
        std::string component = section->get("name", "");
        SceneComponent stored;
        stored.name = component;
        stored.type = section->get("type", "");
        stored.where = document.locate(*section);
        stored.custom.name = "component";
        for (const io::XmlElement& child : section->children) {
            if (!child.isComment && child.name == "property") {
                const io::XmlAttribute* value = child.attribute("value");
                entity.overrides.push_back(
                    {component, child.get("name", ""), child.get("value", ""),
                     value ? document.locate(*value) : document.locate(child)});
            } else if (!child.isComment) {
                stored.custom.children.push_back(child);
            } else {
                stored.comments.push_back(child.text);
            }
        }
        entity.components.push_back(std::move(stored));
    }
    return entity;
}

void addComments(io::XmlElement& parent, const std::vector<std::string>& comments) {
    for (const std::string& text : comments) {
        io::XmlElement& comment = parent.children.emplace_back();
        comment.isComment = true;
        comment.text = text;
    }
}

void entityToXml(const SceneEntity& entity, io::XmlElement& parent) {
    addComments(parent, entity.leadingComments);
    io::XmlElement& element = parent.addChild("entity");
    element.set("name", entity.name);
    if (!entity.templateName.empty()) element.set("template", entity.templateName);
    addComments(element, entity.comments);
    std::vector<std::string> written;
    auto writeSection = [&](const std::string& name, const std::string& type,
                            const SceneComponent* stored) {
        const io::XmlElement* custom = stored ? &stored->custom : nullptr;
        io::XmlElement& section = element.addChild("component");
        section.set("name", name);
        if (!type.empty()) section.set("type", type);
        if (stored) addComments(section, stored->comments);
        for (const ValueDecl& v : entity.overrides) {
            if (v.component != name) continue;
            io::XmlElement& property = section.addChild("property");
            property.set("name", v.property);
            property.set("value", v.text);
        }
        if (custom)
            for (const io::XmlElement& child : custom->children)
                section.children.push_back(child);
        written.push_back(name);
    };
    for (const SceneComponent& c : entity.components)
        writeSection(c.name, c.type, &c);
    for (const ValueDecl& v : entity.overrides)
        if (std::find(written.begin(), written.end(), v.component) == written.end())
            writeSection(v.component, "", nullptr);
}

} // namespace

std::optional<SceneDescription> sceneFromXml(const io::XmlDocument& document,
                                             core::Diagnostics& diagnostics) {
    const io::XmlElement& root = document.root;
    SceneDescription scene;
    scene.name = root.get("name", "");
    scene.path = document.path;
    int errors = diagnostics.errorCount();
    std::set<std::string> names;
    for (const io::XmlElement& comment : document.prolog)
        if (comment.isComment) scene.prologComments.push_back(comment.text);
    for (const io::XmlElement& child : root.children)
        if (child.isComment) scene.headerComments.push_back(child.text);
    auto readList = [&](const io::XmlElement* list, std::vector<SceneEntity>& into,
                        std::vector<std::string>& tail) {
        if (!list) return;
        std::vector<std::string> pending; // comments before the next entity
        for (const io::XmlElement& child : list->children) {
            if (child.isComment) {
                pending.push_back(child.text);
                continue;
            }
            if (child.name != "entity") continue;
            const io::XmlElement* element = &child;
            SceneEntity entity = entityFromXml(document, *element);
            entity.leadingComments = std::move(pending);
            pending.clear();
            if (!names.insert(entity.name).second)
                diagnostics.error(document.locate(*element->attribute("name")),
                                  "duplicate entity name `" + entity.name + "`");
            into.push_back(std::move(entity));
        }
        tail = std::move(pending);
    };
    if (const io::XmlElement* description = root.firstChild("description"))
        scene.description = description->text;
    readList(root.firstChild("primary"), scene.primary, scene.primaryTailComments);
    readList(root.firstChild("entities"), scene.entities, scene.entitiesTailComments);
    if (diagnostics.errorCount() > errors) return std::nullopt;
    return scene;
}

io::XmlDocument sceneToXml(const SceneDescription& scene) {
    io::XmlDocument document;
    document.path = scene.path;
    io::XmlElement& root = document.root;
    root.name = "scene";
    root.set("name", scene.name);
    for (const std::string& text : scene.prologComments) {
        io::XmlElement& comment = document.prolog.emplace_back();
        comment.isComment = true;
        comment.text = text;
    }
    addComments(root, scene.headerComments);
    if (!scene.description.empty()) root.addChild("description").text = scene.description;
    // Empty sections are left out, so a scene without primary entities has no <primary/>.
    if (!scene.primary.empty() || !scene.primaryTailComments.empty()) {
        io::XmlElement& primary = root.addChild("primary");
        for (const SceneEntity& e : scene.primary)
            entityToXml(e, primary);
        addComments(primary, scene.primaryTailComments);
    }
    if (!scene.entities.empty() || !scene.entitiesTailComments.empty()) {
        io::XmlElement& entities = root.addChild("entities");
        for (const SceneEntity& e : scene.entities)
            entityToXml(e, entities);
        addComments(entities, scene.entitiesTailComments);
    }
    return document;
}

std::optional<SceneDescription> loadScene(const std::string& file, core::Diagnostics& diagnostics) {
    auto document = io::loadKageFile(file, "scene", diagnostics);
    if (!document) return std::nullopt;
    return sceneFromXml(*document, diagnostics);
}

namespace {

/** The component declaration an entity has under `name`: from its template or added by it. */
std::optional<ComponentDecl> componentOf(const SceneEntity& entity,
                                         const ResolvedTemplate* resolved, std::string_view name) {
    for (const SceneComponent& c : entity.components)
        if (c.name == name && !c.type.empty()) return ComponentDecl{c.name, c.type, c.where};
    if (resolved)
        if (const ComponentDecl* c = resolved->component(name)) return *c;
    return std::nullopt;
}

std::vector<std::string> componentNamesOf(const SceneEntity& entity,
                                          const ResolvedTemplate* resolved) {
    std::vector<std::string> names;
    if (resolved)
        for (const ComponentDecl& c : resolved->components)
            names.push_back(c.name);
    for (const SceneComponent& c : entity.components)
        if (!c.type.empty()) names.push_back(c.name);
    return names;
}

} // namespace

void checkScene(const SceneDescription& scene, const TemplateLibrary& templates,
                const io::PackageFileSystem* files, core::Diagnostics& diagnostics) {
    const Registries& registries = templates.registries();
    std::vector<std::string> entityNames = scene.entityNames();
    // The package the scene belongs to may name only itself and its declared dependencies.
    std::string user = files ? files->packageOfFile(scene.path) : "";
    for (const auto* list : {&scene.primary, &scene.entities}) {
        for (const SceneEntity& entity : *list) {
            const ResolvedTemplate* resolved = nullptr;
            std::optional<std::string> forbidden;
            if (files && !entity.templateName.empty())
                forbidden = files->checkUse(user, entity.templateName);
            if (forbidden) {
                diagnostics.error(entity.where, "template " + *forbidden);
            } else if (!entity.templateName.empty()) {
                core::Diagnostics local;
                resolved = templates.resolve(entity.templateName, local);
                if (!templates.find(entity.templateName))
                    diagnostics.error(entity.where,
                                      "unknown template `" + entity.templateName + "`" +
                                          core::didYouMean(entity.templateName, templates.names()));
                else if (!resolved)
                    diagnostics.error(entity.where,
                                      "template `" + entity.templateName +
                                          "` cannot be resolved: " +
                                          (local.empty() ? "" : local.items().front().message));
                else if (!templates.find(entity.templateName)->complete)
                    diagnostics.error(
                        entity.where,
                        "template `" + entity.templateName +
                            "` is only a parent (complete=\"false\") and cannot be placed");
            }
            for (const SceneComponent& c : entity.components) {
                if (!c.type.empty()) {
                    if (!registries.componentTypes.find(c.type))
                        diagnostics.error(
                            c.where,
                            "unknown component type `" + c.type + "`" +
                                core::didYouMean(c.type, registries.componentTypes.names()));
                    else if (resolved && resolved->component(c.name))
                        diagnostics.error(c.where, "component `" + c.name +
                                                       "` already comes from template `" +
                                                       entity.templateName + "`");
                } else if (!componentOf(entity, resolved, c.name) &&
                           (resolved || entity.templateName.empty())) {
                    diagnostics.error(
                        c.where, "entity `" + entity.name + "` has no component `" + c.name + "`" +
                                     core::didYouMean(c.name, componentNamesOf(entity, resolved)));
                }
                if (!c.custom.children.empty()) {
                    auto decl = componentOf(entity, resolved, c.name);
                    const ComponentType* type =
                        decl ? registries.componentTypes.find(decl->type) : nullptr;
                    if (type && !type->load)
                        diagnostics.error({c.where.file, c.custom.children.front().line,
                                           c.custom.children.front().column},
                                          "<" + c.custom.children.front().name +
                                              "> is not part of component type `" + type->name +
                                              "` (only <property> elements are)");
                }
            }
            for (const ValueDecl& v : entity.overrides) {
                auto decl = componentOf(entity, resolved, v.component);
                if (!decl) continue; // reported above
                const ComponentType* type = registries.componentTypes.find(decl->type);
                if (!type) continue;
                const PropertyDesc* desc = type->property(v.property);
                if (!desc) {
                    diagnostics.error(v.where,
                                      "component type `" + type->name + "` has no property `" +
                                          v.property + "`" +
                                          core::didYouMean(v.property, type->propertyNames()));
                    continue;
                }
                std::string error;
                auto value = registries.propertyTypes.parse(desc->type, v.text, &error, desc);
                if (!value) {
                    diagnostics.error(v.where, "`" + entity.name + "." + v.key() + "`: " + error);
                    continue;
                }
                if (auto* ref = std::get_if<core::ComponentRef>(&*value);
                    ref && !ref->entity.empty()) {
                    if (ref->isSelf()) {
                        if (!componentOf(entity, resolved, ref->component))
                            diagnostics.error(
                                v.where, "`@this." + ref->component + "`: entity `" + entity.name +
                                             "` has no such component" +
                                             core::didYouMean(ref->component,
                                                              componentNamesOf(entity, resolved)));
                    } else if (!scene.find(ref->entity)) {
                        diagnostics.error(v.where, "`@" + ref->entity + "." + ref->component +
                                                       "`: no entity named `" + ref->entity +
                                                       "` in this scene" +
                                                       core::didYouMean(ref->entity, entityNames));
                    }
                }
                if (auto* asset = std::get_if<core::AssetPath>(&*value);
                    asset && files && !asset->path.empty()) {
                    std::string error;
                    auto file = files->tryResolve(asset->path, &error);
                    if (auto notDeclared = file ? files->checkUse(user, asset->path) : std::nullopt)
                        diagnostics.error(v.where, *notDeclared);
                    else if (!file)
                        diagnostics.error(v.where, error);
                    else if (!files->exists(asset->path))
                        diagnostics.error(v.where, "missing asset `" + asset->path + "`");
                }
            }
        }
    }
    // After every entity's own checks: a command line resolves against all of them.
    checkSceneCommands(scene, templates, diagnostics);
}

ValueOrigin valueOrigin(const SceneEntity& entity, std::string_view component,
                        std::string_view property, const TemplateLibrary& templates) {
    if (const ValueDecl* o = entity.override(component, property))
        return {ValueOrigin::Kind::Override, "", o->where};
    core::Diagnostics ignored;
    if (const ResolvedTemplate* resolved = templates.resolve(entity.templateName, ignored))
        if (const ResolvedTemplate::Value* v = resolved->value(component, property))
            return {ValueOrigin::Kind::Template, v->fromTemplate, v->decl.where};
    return {};
}

std::optional<std::string> effectiveValueText(const SceneEntity& entity, std::string_view component,
                                              std::string_view property,
                                              const TemplateLibrary& templates) {
    if (const ValueDecl* o = entity.override(component, property)) return o->text;
    core::Diagnostics ignored;
    const ResolvedTemplate* resolved = templates.resolve(entity.templateName, ignored);
    if (resolved)
        if (const ResolvedTemplate::Value* v = resolved->value(component, property))
            return v->decl.text;
    auto decl = componentOf(entity, resolved, component);
    if (!decl) return std::nullopt;
    const Registries& registries = templates.registries();
    const ComponentType* type = registries.componentTypes.find(decl->type);
    if (!type) return std::nullopt;
    const PropertyDesc* desc = type->property(property);
    if (!desc) return std::nullopt;
    return registries.propertyTypes.format(desc->type, desc->defaultValue);
}

} // namespace kage::scene
