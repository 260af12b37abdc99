#pragma once

#include "runtime/core/Error.h"
#include "runtime/scene/Console.h"

#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace kage::scene {

class ComponentTypeRegistry;
class TemplateLibrary;
struct SceneDescription;

/**
 * The entities a scene places (primary ones included), each with the names and types of the
 * components it will have when it is made: its template's, resolved with inheritance, and the
 * ones the scene entity adds. What a command line stored in the scene may name. An entity that
 * only a script spawns while playing is not here, so a line naming it is an error: command lines
 * in a scene address the scene's own entities.
 * \code
 * scene::SceneCommandTargets targets(scene, templates);
 * for (const scene::CommandProblem& p :
 *      scene::checkCommands("Nobody.Health.Heel 10", targets, registries))
 *     std::cout << p.line << ":" << p.column << " " << p.message << "\n";
 *     // 1:1 unknown entity `Nobody`
 *     // 1:15 component type `Health` has no property or command `Heel` — did you mean `Heal`?
 * \endcode
 */
class SceneCommandTargets : public CommandTargets {
public:
    SceneCommandTargets(const SceneDescription& scene, const TemplateLibrary& templates);

    bool hasEntity(std::string_view entity) const override;
    std::vector<std::string> entityNames() const override { return m_names; }
    const ComponentType* componentType(std::string_view entity,
                                       std::string_view component) const override;
    std::vector<std::string> componentNames(std::string_view entity) const override;
    /** False for an entity whose template does not resolve (checkScene reports that): its
     *  components are unknown, so lines naming them are not judged. */
    bool knowsComponents(std::string_view entity) const;

private:
    struct Entry {
        bool known = true;
        std::vector<std::pair<std::string, const ComponentType*>> components; // in entity order
    };
    std::vector<std::string> m_names; // scene order
    std::map<std::string, Entry, std::less<>> m_entities;
};

/** One problem of a command text: `line` (1-based) of the text, `column` (1-based) in it,
 *  `offset`, the byte of the whole text it points at, and the entity the line names (when it
 *  got as far as naming one). */
struct CommandProblem {
    int line = 0;
    int column = 0;
    std::size_t offset = 0;
    std::string entity;
    std::string message;
};

/**
 * Checks every line of a command text (one command per line, as a TriggerVolume's onEnter holds
 * it) without running it. The first problem of a line is the error Console::execute would give
 * (the same resolver, resolveCommand). When the entity of a line is unknown and its component is
 * named after a registered component type (`Nobody.Health.Heel`), the rest of the line is also
 * checked against that type, so a misspelt command beside the unknown entity is reported too.
 */
std::vector<CommandProblem> checkCommands(std::string_view text, const CommandTargets& targets,
                                          const PropertyTypeRegistry& types,
                                          const ComponentTypeRegistry* componentTypes = nullptr);

/**
 * Checks each command-valued property (PropertyDesc::holdsCommands) of each entity of a scene:
 * the scene's override of the value, else its template's, else the type's default. Each problem
 * is an error at the value's file:line:col (the `value` attribute in the scene, or in the template
 * file when the value comes from one) moved to the word that is wrong, and says which entity's
 * property and, for a value of several lines, which line. Called by checkScene.
 */
void checkSceneCommands(const SceneDescription& scene, const TemplateLibrary& templates,
                        core::Diagnostics& diagnostics);

/**
 * Where byte `offset` of an attribute's value is in its file. `attribute` locates the
 * attribute's name (io::XmlAttribute); `source`, when not null, is the file's text, in which the
 * value is read as written (entity references, line breaks written as they are) so the position
 * is exact. Without it, or when the text there does not read as `value` (an edit not saved yet),
 * the canonical form is assumed: `name="` then the value escaped as io::writeXml writes it (line
 * breaks as `&#10;`, so the whole value is on the attribute's line).
 */
core::SourceLocation locateInAttribute(const core::SourceLocation& attribute, std::string_view name,
                                       std::string_view value, std::size_t offset,
                                       const std::string* source);

} // namespace kage::scene
