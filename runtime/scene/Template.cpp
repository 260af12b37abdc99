#include "runtime/scene/Template.h"

#include "runtime/core/Text.h"
#include "runtime/io/KageFile.h"
#include "runtime/io/PackageFileSystem.h"
#include "runtime/scene/Registry.h"

#include <algorithm>
#include <filesystem>

namespace kage::scene {

std::string ValueOrigin::describe() const {
    switch (kind) {
    case Kind::TypeDefault:
        return "component default";
    case Kind::Template:
        return "template " + templateName;
    case Kind::Override:
        return "override";
    }
    return "";
}

const ComponentDecl* ResolvedTemplate::component(std::string_view componentName) const {
    for (const ComponentDecl& c : components)
        if (c.name == componentName) return &c;
    return nullptr;
}

const ResolvedTemplate::Value* ResolvedTemplate::value(std::string_view componentName,
                                                       std::string_view property) const {
    auto it = values.find(std::string(componentName) + "." + std::string(property));
    return it == values.end() ? nullptr : &it->second;
}

namespace {

std::string qualify(const std::string& name, const std::string& package) {
    return name.find('/') == std::string::npos ? package + "/" + name : name;
}

void readValues(const io::XmlDocument& document, const io::XmlElement& section,
                const std::string& component, std::vector<ValueDecl>& values) {
    for (const io::XmlElement* property : section.childrenNamed("property")) {
        const io::XmlAttribute* value = property->attribute("value");
        values.push_back({component, property->get("name", ""), property->get("value", ""),
                          value ? document.locate(*value) : document.locate(*property)});
    }
}

void writeValues(io::XmlElement& section, const std::string& component,
                 const std::vector<ValueDecl>& values) {
    for (const ValueDecl& v : values) {
        if (v.component != component) continue;
        io::XmlElement& property = section.addChild("property");
        property.set("name", v.property);
        property.set("value", v.text);
    }
}

} // namespace

std::optional<EntityTemplate> templateFromXml(const io::XmlDocument& document,
                                              const std::string& package,
                                              core::Diagnostics& diagnostics) {
    const io::XmlElement& root = document.root;
    EntityTemplate t;
    t.name = package + "/" + root.get("name", "");
    t.where = document.locate(root);
    t.file = document.path;
    t.complete = root.get("complete", "true") == "true";
    int errors = diagnostics.errorCount();
    for (const io::XmlElement& child : root.children) {
        if (child.isComment) continue;
        if (child.name == "description") {
            t.description = child.text;
        } else if (child.name == "parent") {
            t.parents.push_back(child.get("name", ""));
            t.parentLocations.push_back(document.locate(*child.attribute("name")));
        } else if (child.name == "component") {
            std::string name = child.get("name", "");
            for (const ComponentDecl& existing : t.components) {
                if (existing.name == name)
                    diagnostics.error(document.locate(child), "component `" + name +
                                                                  "` appears twice in template `" +
                                                                  t.name + "`");
            }
            t.components.push_back({name, child.get("type", ""), document.locate(child)});
            readValues(document, child, name, t.values);
        }
    }
    if (diagnostics.errorCount() > errors) return std::nullopt;
    return t;
}

io::XmlDocument templateToXml(const EntityTemplate& t) {
    io::XmlDocument document;
    document.path = t.file;
    io::XmlElement& root = document.root;
    root.name = "template";
    root.set("name", t.shortName());
    if (!t.complete) root.set("complete", "false");
    if (!t.description.empty()) root.addChild("description").text = t.description;
    for (const std::string& parent : t.parents)
        root.addChild("parent").set("name", parent);
    std::vector<std::string> written;
    for (const ComponentDecl& c : t.components) {
        io::XmlElement& section = root.addChild("component");
        section.set("name", c.name);
        if (!c.type.empty()) section.set("type", c.type);
        writeValues(section, c.name, t.values);
        written.push_back(c.name);
    }
    for (const ValueDecl& v : t.values) {
        if (std::find(written.begin(), written.end(), v.component) != written.end()) continue;
        io::XmlElement& section = root.addChild("component");
        section.set("name", v.component);
        writeValues(section, v.component, t.values);
        written.push_back(v.component);
    }
    return document;
}

bool TemplateLibrary::loadFile(const std::string& file, const std::string& package,
                               core::Diagnostics& diagnostics) {
    auto document = io::loadKageFile(file, "template", diagnostics);
    if (!document) return false;
    auto t = templateFromXml(*document, package, diagnostics);
    if (!t) return false;
    if (const EntityTemplate* existing = find(t->name)) {
        diagnostics.error(t->where, "template `" + t->name + "` is defined twice (first in " +
                                        existing->where.toString() + ")");
        return false;
    }
    put(std::move(*t));
    return true;
}

void TemplateLibrary::loadPackages(const io::PackageFileSystem& files,
                                   const std::vector<std::string>& packages,
                                   core::Diagnostics& diagnostics) {
    for (const std::string& package : packages) {
        for (const std::string& path : files.list(package + "/templates", {".ktemplate"})) {
            std::string error;
            if (auto file = files.tryResolve(path, &error)) loadFile(*file, package, diagnostics);
        }
    }
}

void TemplateLibrary::put(EntityTemplate entityTemplate) {
    std::string name = entityTemplate.name;
    m_templates[name] = std::move(entityTemplate);
    m_resolved.clear();
}

bool TemplateLibrary::remove(std::string_view name) {
    auto it = m_templates.find(name);
    if (it == m_templates.end()) return false;
    m_templates.erase(it);
    m_resolved.clear();
    return true;
}

const EntityTemplate* TemplateLibrary::find(std::string_view name) const {
    auto it = m_templates.find(name);
    return it == m_templates.end() ? nullptr : &it->second;
}

std::vector<std::string> TemplateLibrary::names() const {
    std::vector<std::string> names;
    for (const auto& [name, t] : m_templates)
        names.push_back(name);
    return names;
}

std::vector<std::string> TemplateLibrary::children(std::string_view name) const {
    std::vector<std::string> result;
    for (const auto& [childName, t] : m_templates) {
        for (const std::string& parent : t.parents)
            if (qualify(parent, t.package()) == name) result.push_back(childName);
    }
    return result;
}

const ResolvedTemplate* TemplateLibrary::resolve(std::string_view name,
                                                 core::Diagnostics& diagnostics) const {
    std::vector<std::string> chain;
    return resolveChain(name, chain, diagnostics);
}

const ResolvedTemplate* TemplateLibrary::resolveChain(std::string_view name,
                                                      std::vector<std::string>& chain,
                                                      core::Diagnostics& diagnostics) const {
    if (auto it = m_resolved.find(name); it != m_resolved.end()) return it->second.get();
    const EntityTemplate* t = find(name);
    if (!t) return nullptr;
    if (std::find(chain.begin(), chain.end(), name) != chain.end()) {
        std::string cycle;
        auto start = std::find(chain.begin(), chain.end(), name);
        for (auto it = start; it != chain.end(); ++it)
            cycle += *it + " → ";
        cycle += std::string(name);
        diagnostics.error(t->where, "template inheritance cycle: " + cycle);
        return nullptr;
    }
    chain.emplace_back(name);
    auto resolved = std::make_unique<ResolvedTemplate>();
    resolved->name = t->name;
    bool ok = true;
    // Linearization: each parent's linearization in order, keeping the first occurrence of a
    // template, then the template itself. Applying values in this order makes later parents
    // override earlier ones, and a template shared by two parents (a diamond) apply once, first.
    for (std::size_t i = 0; i < t->parents.size(); ++i) {
        std::string parentName = qualify(t->parents[i], t->package());
        const ResolvedTemplate* parent = resolveChain(parentName, chain, diagnostics);
        if (!parent) {
            if (!find(parentName))
                diagnostics.error(t->parentLocations[i], "unknown parent template `" + parentName +
                                                             "`" +
                                                             core::didYouMean(parentName, names()));
            ok = false;
            continue;
        }
        for (const std::string& ancestor : parent->linearization)
            if (std::find(resolved->linearization.begin(), resolved->linearization.end(),
                          ancestor) == resolved->linearization.end())
                resolved->linearization.push_back(ancestor);
    }
    chain.pop_back();
    if (!ok) return nullptr;
    resolved->linearization.push_back(t->name);
    for (const std::string& ancestorName : resolved->linearization) {
        const EntityTemplate* ancestor = find(ancestorName);
        for (const ComponentDecl& c : ancestor->components) {
            if (c.type.empty()) continue;
            const ComponentDecl* existing = resolved->component(c.name);
            if (existing && existing->type != c.type) {
                diagnostics.error(c.where, "component `" + c.name + "` is a " + c.type +
                                               " here but a " + existing->type +
                                               " in an ancestor of `" + t->name + "`");
                ok = false;
            } else if (!existing) {
                resolved->components.push_back(c);
            }
        }
        for (const ValueDecl& v : ancestor->values)
            resolved->values[v.key()] = {v, ancestor->name};
    }
    if (!ok) return nullptr;
    const ResolvedTemplate* result = resolved.get();
    m_resolved.emplace(std::string(name), std::move(resolved));
    return result;
}

void TemplateLibrary::check(core::Diagnostics& diagnostics,
                            const io::PackageFileSystem* files) const {
    const Registries& registries = *m_registries;
    for (const auto& [name, t] : m_templates) {
        if (files)
            for (std::size_t i = 0; i < t.parents.size(); ++i)
                if (auto forbidden =
                        files->checkUse(t.package(), qualify(t.parents[i], t.package())))
                    diagnostics.error(t.parentLocations[i], "parent " + *forbidden);
        core::Diagnostics local;
        const ResolvedTemplate* resolved = resolve(name, local);
        diagnostics.append(local);
        for (const ComponentDecl& c : t.components) {
            if (!c.type.empty() && !registries.componentTypes.find(c.type))
                diagnostics.error(c.where,
                                  "unknown component type `" + c.type + "`" +
                                      core::didYouMean(c.type, registries.componentTypes.names()));
        }
        if (!resolved) continue;
        for (const ComponentDecl& c : t.components) {
            if (c.type.empty() && !resolved->component(c.name))
                diagnostics.error(c.where, "`" + c.name +
                                               "` is not a component of any parent of `" + name +
                                               "` (give it a type to add it)");
        }
        for (const ValueDecl& v : t.values) {
            const ComponentDecl* c = resolved->component(v.component);
            if (!c) continue;
            const ComponentType* type = registries.componentTypes.find(c->type);
            if (!type) continue;
            const PropertyDesc* desc = type->property(v.property);
            if (!desc) {
                diagnostics.error(v.where, "component type `" + type->name + "` has no property `" +
                                               v.property + "`" +
                                               core::didYouMean(v.property, type->propertyNames()));
                continue;
            }
            std::string error;
            auto value = registries.propertyTypes.parse(desc->type, v.text, &error, desc);
            if (!value) {
                diagnostics.error(v.where, "`" + v.key() + "`: " + error);
                continue;
            }
            if (auto* asset = std::get_if<core::AssetPath>(&*value);
                asset && files && !asset->path.empty())
                if (auto forbidden = files->checkUse(t.package(), asset->path))
                    diagnostics.error(v.where, *forbidden);
        }
    }
}

} // namespace kage::scene
