#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace kage::scene {

class EntityManager;

/** The outcome of one line of the command language. `column` is 1-based, 0 when not applicable. */
struct ConsoleResult {
    bool ok = true;
    std::string output; // a read value, or a command's output
    std::string error;  // "unknown property `MaxHelth` — did you mean `MaxHealth`?"
    int column = 0;
};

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
 * did-you-mean.
 */
class Console {
public:
    explicit Console(EntityManager& entities) : m_entities(entities) {}

    ConsoleResult execute(std::string_view line);
    /** Runs lines in order; stops at the first error. */
    ConsoleResult executeScript(std::string_view text);

private:
    EntityManager& m_entities;
};

} // namespace kage::scene
