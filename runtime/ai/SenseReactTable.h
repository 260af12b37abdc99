#pragma once

#include "runtime/core/Error.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kage::io {
struct XmlDocument;
}

namespace kage::ai {

/** One `<pair sense="SenseSeePlayer" react="StateAlert"/>`, as written, with where. */
struct SenseReactPair {
    std::string sense; // "SenseSeePlayer", "not_SenseSeePlayer" or "Default"
    std::string react; // a state, a table switch, "StatePrevious", "StateDefault" or "DoNothing"
    std::string doc;
    core::SourceLocation where;
    core::SourceLocation senseWhere;
    core::SourceLocation reactWhere;
};

/**
 * One `<state>` element: the logic followed while an agent is in that state (the thesis's
 * StateLogic), or, when it has a `table` attribute, a table switch: a name that reactions may
 * use to move the agent into another table (`<state name="StateDesperateSM"
 * table="GuardDesperate"/>`).
 */
struct TableEntry {
    std::string state;
    std::string switchTable; // non-empty for a table switch
    std::string doc;
    std::vector<SenseReactPair> pairs;
    core::SourceLocation where;
    core::SourceLocation switchWhere;

    bool isSwitch() const { return !switchTable.empty(); }
};

/**
 * A sense-react table (an SSMap file) as written: entries in file order, names not yet
 * checked. validateTable() says what is wrong with it; TableSet compiles it for agents.
 * \code
 * core::Diagnostics diagnostics;
 * auto table = loadTableFile("packages/Base/behaviours/Guard.ssmap", diagnostics);
 * \endcode
 */
struct SenseReactTable {
    std::string path;
    std::string name; // the `name` attribute, else the file's stem
    std::vector<std::string> defaults;
    std::string doc;
    std::vector<TableEntry> entries;
    core::SourceLocation where;
    core::SourceLocation defaultsWhere;

    /** The first declared default: the state an agent starts in when it switches to this table. */
    std::optional<std::string> startState() const;
    /** Entries named `state` that are not switches (the first one), or null. */
    const TableEntry* entry(std::string_view state) const;
    const TableEntry* switchEntry(std::string_view state) const;
};

/** The table name a file gets when it has no `name` attribute: the file name without folder or
 * extension. */
std::string tableNameFromPath(std::string_view path);

/**
 * Reads a parsed <SSMap> document. Structural problems (elements or attributes the format
 * does not have, missing names) are reported located; nullopt when there are errors.
 */
std::optional<SenseReactTable> readTable(const io::XmlDocument& document,
                                         core::Diagnostics& diagnostics);

/** Loads an .ssmap file: size cap, well-formedness, schemas/ssmap.xsd, then readTable(). */
std::optional<SenseReactTable> loadTableFile(const std::string& path,
                                             core::Diagnostics& diagnostics);
/** The same from text (tests, the fuzz target, the studio's unsaved buffer). */
std::optional<SenseReactTable> loadTableText(std::string_view text, const std::string& path,
                                             core::Diagnostics& diagnostics);

} // namespace kage::ai
