#pragma once

#include "runtime/core/Error.h"
#include "runtime/io/Xml.h"
#include "runtime/scene/Template.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kage::scene {

/** A component an entity adds beyond its template, or one whose stored content is custom. */
struct SceneComponent {
    std::string name;
    std::string type; // set when the entity adds this component; empty for a template's
    core::SourceLocation where;
    io::XmlElement custom; // children other than <property>, for types with their own load/save
    std::vector<std::string>
        comments; // XML comments inside the section (written first, so an edit keeps them)
};

/** An entity as a scene file stores it: a template and only what differs from it. */
struct SceneEntity {
    std::string name;
    std::string templateName;
    core::SourceLocation where;
    std::vector<SceneComponent>
        components;                   // added components, and template ones with custom content
    std::vector<ValueDecl> overrides; // in file order
    std::vector<std::string>
        leadingComments;               // XML comments written right before the <entity> element
    std::vector<std::string> comments; // XML comments directly inside it (written first)

    const ValueDecl* override(std::string_view component, std::string_view property) const;
    /** Sets (or adds) an override; returns true when something changed. */
    bool setOverride(std::string_view component, std::string_view property, std::string text);
    bool clearOverride(std::string_view component, std::string_view property);
};

/**
 * A level: primary entities (the scaffolding: physics world, AI manager, score, music) and
 * standard entities (the bricks and mortar), the thesis's 1.4. This is the document form the
 * studio edits and saves; an EntityManager instantiates it to play.
 * \code
 * <scene name="Village">
 *     <primary>
 *         <entity name="priPhysics" template="Base/PhysicsWorld"/>
 *     </primary>
 *     <entities>
 *         <entity name="Guard1" template="SilenceOfNight/Guard">
 *             <component name="Transform">
 *                 <property name="position" value="4 0 2"/>
 *             </component>
 *         </entity>
 *     </entities>
 * </scene>
 * \endcode
 */
struct SceneDescription {
    std::string name;
    std::string path; // file it came from
    std::string description;
    std::vector<SceneEntity> primary;
    std::vector<SceneEntity> entities;
    /**
     * XML comments the data model keeps so that saving does not drop what a designer wrote: the
     * ones before the root, the ones directly inside <scene> before its sections, and the ones at
     * the end of <primary> and <entities> (comments before an entity belong to the entity).
     */
    std::vector<std::string> prologComments;
    std::vector<std::string> headerComments;
    std::vector<std::string> primaryTailComments;
    std::vector<std::string> entitiesTailComments;

    SceneEntity* find(std::string_view entityName);
    const SceneEntity* find(std::string_view entityName) const;
    std::size_t size() const { return primary.size() + entities.size(); }
    std::vector<std::string> entityNames() const;
};

/** Reads a scene document already checked against its schema; structural problems are located. */
std::optional<SceneDescription> sceneFromXml(const io::XmlDocument& document,
                                             core::Diagnostics& diagnostics);
io::XmlDocument sceneToXml(const SceneDescription& scene);

/** Loads a .kscene file (schema included). */
std::optional<SceneDescription> loadScene(const std::string& file, core::Diagnostics& diagnostics);

/**
 * The semantic checks of a scene against its templates and registries: unknown template or
 * incomplete template placed, unknown component or property, values of the wrong type, bad
 * references, duplicate names, missing assets, and command lines stored in properties that hold
 * them (checkSceneCommands: unknown entity, component, property or command, bad arguments).
 */
void checkScene(const SceneDescription& scene, const TemplateLibrary& templates,
                const io::PackageFileSystem* files, core::Diagnostics& diagnostics);

/**
 * Where the value of `component.property` of an entity comes from: an override in the scene,
 * a template (which one), or the component type's default.
 */
ValueOrigin valueOrigin(const SceneEntity& entity, std::string_view component,
                        std::string_view property, const TemplateLibrary& templates);

/** The effective value text of a property (override, else template, else type default). */
std::optional<std::string> effectiveValueText(const SceneEntity& entity, std::string_view component,
                                              std::string_view property,
                                              const TemplateLibrary& templates);

} // namespace kage::scene
