#pragma once

#include "runtime/core/Property.h"

#include <string>
#include <string_view>
#include <vector>

namespace kage::scene {

class EntityManager;
struct ComponentType;
struct CommandDesc;
class PropertyTypeRegistry;

/** The outcome of one line of the command language. `column` is 1-based, 0 when not applicable. */
struct ConsoleResult {
    bool ok = true;
    std::string output; // a read value, or a command's output
    std::string error;  // "unknown property `MaxHelth` — did you mean `MaxHealth`?"
    int column = 0;
};

/**
 * What the names of a line (`Entity.Component.Member`) resolve against: the live entities of an
 * EntityManager when a line runs, or the entities a scene will contain when it is checked before
 * play (scene::SceneCommandTargets). Both go through the one resolver, resolveCommand, so a line
 * that checks is a line that runs, and the errors are the same words.
 */
class CommandTargets {
public:
    virtual ~CommandTargets() = default;
    virtual bool hasEntity(std::string_view entity) const = 0;
    /** For did-you-mean, in a stable order. */
    virtual std::vector<std::string> entityNames() const = 0;
    /** The type of the entity's component of that name, or null when it has none. */
    virtual const ComponentType* componentType(std::string_view entity,
                                               std::string_view component) const = 0;
    virtual std::vector<std::string> componentNames(std::string_view entity) const = 0;
};

/**
 * A line parsed and resolved but not run: which component it addresses, what it does there, and
 * every value it carries already parsed by its property type (ranges and enum names of a
 * property write checked). What is left to run time is only the action itself.
 */
struct ResolvedCommand {
    enum class Action { Nothing, Read, Write, Call };
    Action action = Action::Nothing; // Nothing: a blank or comment-only line
    std::string entity;
    std::string component;
    const ComponentType* type = nullptr;
    int property = -1;                       // for Read and Write: the index in type->properties
    const CommandDesc* command = nullptr;    // for Call
    std::vector<core::PropertyValue> values; // Write: the one value; Call: the arguments
    int column = 0;                          // of the line's first word
};

/**
 * Parses and resolves one line of the command language against `targets`: the words (quotes,
 * parentheses, `#` comments), the `Entity.Component.Member` target, the member (a property or a
 * command of the component's type), and each value by its property type. Fills `out` and returns
 * an ok result, or returns the first error with its column and a did-you-mean. Console::execute
 * runs exactly what this resolves.
 */
ConsoleResult resolveCommand(std::string_view line, const CommandTargets& targets,
                             const PropertyTypeRegistry& types, ResolvedCommand& out);

/** The lines of a command text (one command per line, split at `\n`), as scripts run them. */
std::vector<std::string_view> commandLines(std::string_view text);

/**
 * The object-oriented command language of the thesis's listing 1, shared by the studio
 * console, scripts and triggers:
 * \code
 * Player.Health.MaxHealth 100     // set a property
 * Player.Health.MaxHealth         // read it
 * Enemy12.Health.TakeDamage 2 10  // call a command
 * \endcode
 * Values use the property type's text form; a string with spaces is written in double quotes;
 * a vector is `1 2 3` or `(1,2,3)`. `#` starts a comment. Errors give the column and a
 * did-you-mean. docs/commands.md describes the language and what is checked before play.
 */
class Console {
public:
    explicit Console(EntityManager& entities) : m_entities(entities) {}

    ConsoleResult execute(std::string_view line);
    /** Runs lines in order; stops at the first error. */
    ConsoleResult executeScript(std::string_view text);
    /** Resolves a line against the live entities without running it: the error execute would
     *  give before acting, or ok. */
    ConsoleResult check(std::string_view line) const;

private:
    EntityManager& m_entities;
};

} // namespace kage::scene
