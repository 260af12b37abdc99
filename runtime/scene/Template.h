#pragma once

#include "runtime/core/Error.h"
#include "runtime/core/Property.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kage::io {
class PackageFileSystem;
struct XmlDocument;
} // namespace kage::io

namespace kage::scene {

class Registries;

/**
 * A component section of a template: `Name:Type` declares a component; an empty type means the
 * section only sets defaults of a component inherited from a parent.
 */
struct ComponentDecl {
    std::string name;
    std::string type;
    core::SourceLocation where;
};

/** A property value written in a template or a scene entity, as text plus where it was written. */
struct ValueDecl {
    std::string component;
    std::string property;
    std::string text;
    core::SourceLocation where;
    std::string key() const { return component + "." + property; }
};

/**
 * A blueprint for entities (the thesis's 1.4.3): a package-qualified name (`Base/SimpleObject`),
 * ordered parents, the components it adds, default values, a description, and whether it is
 * complete (placeable) or only a parent for others. Stored one per `.ktemplate` file:
 * \code
 * <template name="Lampshade" complete="true">
 *     <description>A lamp that hums.</description>
 *     <parent name="Base/SimpleObject"/>
 *     <component name="Light" type="Light">
 *         <property name="type" value="box"/>
 *     </component>
 * </template>
 * \endcode
 * A <component> without `type` sets defaults of a component inherited from a parent.
 */
struct EntityTemplate {
    std::string name; // qualified
    std::string description;
    bool complete = true;
    std::vector<std::string> parents; // qualified, in order: later parents override earlier ones
    std::vector<core::SourceLocation> parentLocations;
    std::vector<ComponentDecl> components; // sections in file order
    std::vector<ValueDecl> values;         // in file order
    core::SourceLocation where;
    std::string file;

    std::string shortName() const { return name.substr(name.rfind('/') + 1); }
    std::string package() const { return name.substr(0, name.find('/')); }
};

/** Where a property's value comes from. */
struct ValueOrigin {
    enum class Kind { TypeDefault, Template, Override };
    Kind kind = Kind::TypeDefault;
    std::string templateName; // for Template: the template that wrote the value
    core::SourceLocation where;
    std::string describe() const;
};

/** A template with its inheritance applied. */
struct ResolvedTemplate {
    std::string name;
    std::vector<std::string> linearization; // lowest priority first, the template itself last
    std::vector<ComponentDecl> components;  // inherited and own, in first-declared order
    struct Value {
        ValueDecl decl;
        std::string fromTemplate;
    };
    std::map<std::string, Value> values; // key "Component.property"

    const ComponentDecl* component(std::string_view name) const;
    const Value* value(std::string_view component, std::string_view property) const;
};

/**
 * All templates of a project, keyed by qualified name, with inheritance resolved on demand and
 * cached. Problems (unknown parent, cycle, component type clash, unknown property, bad value)
 * are reported located.
 */
class TemplateLibrary {
public:
    explicit TemplateLibrary(const Registries& registries) : m_registries(&registries) {}

    /** Reads one .ktemplate file; its template is named `package/name`. */
    bool loadFile(const std::string& file, const std::string& package,
                  core::Diagnostics& diagnostics);
    /** Reads every .ktemplate under `Package/templates` for each package. */
    void loadPackages(const io::PackageFileSystem& files, const std::vector<std::string>& packages,
                      core::Diagnostics& diagnostics);
    /** Adds or replaces a template (the studio's template editor). Clears the cache. */
    void put(EntityTemplate entityTemplate);
    bool remove(std::string_view name);

    const EntityTemplate* find(std::string_view name) const;
    std::vector<std::string> names() const;
    /** Templates that list `name` as a direct parent. */
    std::vector<std::string> children(std::string_view name) const;

    /** The template with inheritance applied, or null (with the reasons in `diagnostics`). */
    const ResolvedTemplate* resolve(std::string_view name, core::Diagnostics& diagnostics) const;
    /**
     * Resolves and checks every template: cycles, parents, components, values; with `files`,
     * also that each parent and asset value comes from the template's own package or one it
     * declares (io::PackageFileSystem::mayUse).
     */
    void check(core::Diagnostics& diagnostics, const io::PackageFileSystem* files = nullptr) const;

    const Registries& registries() const { return *m_registries; }

private:
    const ResolvedTemplate* resolveChain(std::string_view name, std::vector<std::string>& chain,
                                         core::Diagnostics& diagnostics) const;
    const Registries* m_registries;
    std::map<std::string, EntityTemplate, std::less<>> m_templates;
    mutable std::map<std::string, std::unique_ptr<ResolvedTemplate>, std::less<>> m_resolved;
};

/** Parses a template document already checked against its schema. */
std::optional<EntityTemplate> templateFromXml(const io::XmlDocument& document,
                                              const std::string& package,
                                              core::Diagnostics& diagnostics);
/** The canonical document of a template. */
io::XmlDocument templateToXml(const EntityTemplate& entityTemplate);

} // namespace kage::scene
